#include "sim/world.h"
#include "sim/world_impl.h"

#include "geometry/assignment.h"
#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "geometry/shape_error.h"
#include "sim/curl_noise.h"
#include "sim/rng.h"
#include "sim/thread_pool.h"
#include "sim/weight.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace ks::sim {

namespace {

std::uint64_t sourceKey(const SourceDef& s, std::uint64_t j)
{
    return (static_cast<std::uint64_t>(s.id) << 32) ^ j;
}

// Particles of source s that exist once step k's emission is done.
std::uint64_t emittedBy(const SourceDef& s, std::int64_t k, double h)
{
    if (k < s.startStep)
        return 0;
    const std::uint64_t total = s.shape == SourceShape::Points ? s.points.size() : s.count;
    if (s.emission == EmissionMode::AllAtStart)
        return total;
    const double n = std::floor(s.rate * static_cast<double>(k - s.startStep + 1) * h);
    return std::min<std::uint64_t>(total, static_cast<std::uint64_t>(n));
}

float clamp01(double v)
{
    return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

std::uint64_t hashWords(std::uint64_t h, const void* data, std::size_t bytes)
{
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
        std::uint64_t w;
        std::memcpy(&w, p + i, 8);
        h = mix64(h ^ w);
    }
    if (i < bytes) {
        std::uint64_t w = 0;
        std::memcpy(&w, p + i, bytes - i);
        h = mix64(h ^ w ^ 0xa5a5a5a5ULL);
    }
    return mix64(h ^ bytes);
}

template <class T>
std::uint64_t hashVec(std::uint64_t h, const std::vector<T>& v)
{
    return hashWords(h, v.data(), v.size() * sizeof(T));
}

// Free particles: semi-implicit Euler, v += h a; x += h v (DESIGN §3).
[[gnu::always_inline]] inline void integrateFree(float* __restrict x, float* __restrict y, float* __restrict z, float* __restrict vx,
                   float* __restrict vy, float* __restrict vz, float* __restrict age, const float* __restrict ax,
                   const float* __restrict ay, const float* __restrict az, std::size_t n, float hf)
{
    for (std::size_t i = 0; i < n; ++i) {
        vx[i] += hf * ax[i];
        vy[i] += hf * ay[i];
        vz[i] += hf * az[i];
        x[i] += hf * vx[i];
        y[i] += hf * vy[i];
        z[i] += hf * vz[i];
        age[i] += hf;
    }
}

// The bin of |dv| / |v| in KeyframeStats::velocityHistogram, or -1 when |v| is below 1e-3 (a
// particle at rest has no meaningful ratio). The float's bit pattern is monotonic in its value,
// so its top bits are a log-spaced bin: no log() per particle.
inline std::int32_t velocityBin(float ovx, float ovy, float ovz, float vx, float vy, float vz)
{
    // Branch-free (selects only, 32-bit lanes throughout) so the chunk loop vectorises.
    const float speed2 = ovx * ovx + ovy * ovy + ovz * ovz;
    const bool moving = speed2 >= 1e-6f;
    const float dx = vx - ovx, dy = vy - ovy, dz = vz - ovz;
    const float ratio = std::sqrt((dx * dx + dy * dy + dz * dz) / (moving ? speed2 : 1.0f));
    const auto bits = static_cast<std::int32_t>(std::bit_cast<std::uint32_t>(ratio) >> KeyframeStats::kVelocityBinShift);
    const std::int32_t bin = std::clamp<std::int32_t>(bits - static_cast<std::int32_t>(KeyframeStats::kVelocityBinBase),
                                                      0, KeyframeStats::kVelocityBins - 1);
    return moving ? bin : -1;
}

} // namespace

std::size_t WorldState::bytes() const
{
    std::size_t b = particles.size() * ParticleBuffer::kBytesPerParticle;
    for (const auto& k : keyframes)
        b += k.particles.size() * 4 + (k.tx.size() + k.ty.size() + k.tz.size()) * 4
            + (k.tr.size() + k.tg.size() + k.tb.size() + k.ta.size()) * 4 + k.area.size() * 4;
    for (const auto& s : snapshots)
        b += (s.x.size() + s.y.size() + s.z.size()) * 4;
    for (const auto& s : stats)
        b += s.velocityHistogram.size() * 8;
    b += (pathR.size() + pathDx.size() + pathDy.size() + pathDz.size()) * 4;
    return b;
}

// ---------------------------------------------------------------------------------------------
// Setup, emission, snapshots

void World::Impl::init()
{
    h = def.grid.stepSeconds();
    step = 0;
    p.clear();
    kf.assign(def.keyframes.size(), {});
    for (std::size_t i = 0; i < kf.size(); ++i)
        kf[i].keyframeId = def.keyframes[i].id;
    snaps.clear();
    drive.clear();
    rs.clear();
    tx.clear();
    ty.clear();
    tz.clear();
    noise.clear();
    for (const auto& f : def.forces) {
        if (f.kind == ForceKind::Turbulence)
            noise.emplace_back(CurlNoise(f.frequency, f.octaves, f.speed, mix64(def.seed ^ mix64(f.seed ^ f.id))));
        else
            noise.emplace_back(std::nullopt);
    }
    slots.assign(def.keyframes.size() + 1, {});
    chunkSlot.clear();
    summaryValid = 0;
    for (auto* v : {&pathR, &pathDx, &pathDy, &pathDz})
        v->clear();
    resetStats();
    targetSize.assign(def.keyframes.size(), 1.0);
    morphs.clear();
    morphs.resize(def.keyframes.size());
    anchorOf.clear();
    obstacles.clear();
    obMinX = obMinY = std::numeric_limits<double>::infinity();
    obMaxX = obMaxY = -obMinX;
    for (const auto& o : def.obstacles) {
        if (!o.enabled)
            continue;
        obstacles.push_back(prepareObstacle(o));
        obMinX = std::min(obMinX, obstacles.back().minX);
        obMinY = std::min(obMinY, obstacles.back().minY);
        obMaxX = std::max(obMaxX, obstacles.back().maxX);
        obMaxY = std::max(obMaxY, obstacles.back().maxY);
    }
    std::uint64_t total = 0;
    for (const auto& s : def.sources)
        total += s.shape == SourceShape::Points ? s.points.size() : s.count;
    if (total > 0) {
        p.reserve(total);
        for (auto* v : {&rs, &tx, &ty, &tz, &pathR, &pathDx, &pathDy, &pathDz})
            v->reserve(total);
        drive.reserve(total);
    }
    emit(0);
    refreshDiagnostics();
}

void World::Impl::computeTargetSize(std::size_t index)
{
    // L of g(d) and hs (plausibility_def.h): the diagonal of the destinations' bounds, 1 for a
    // single point so a lone target still has a finite width.
    const KeyframeTargets& t = kf[index];
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t c = 0; c < t.tx.size(); ++c) {
        const double q[3] = {t.tx[c], t.ty[c], t.tz[c]};
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], q[a]);
            hi[a] = std::max(hi[a], q[a]);
        }
    }
    double d2 = 0.0;
    if (!t.tx.empty())
        for (int a = 0; a < 3; ++a)
            d2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    targetSize[index] = d2 > 1e-12 ? std::sqrt(d2) : 1.0;
}

void World::Impl::emit(std::int64_t k)
{
    // Grow every array once, then fill the new particles in parallel: each is a pure function of
    // (seed, source id, index within the source), so the order of filling does not matter.
    struct Batch { const SourceDef* source; std::uint64_t from, to; std::size_t at; };
    std::vector<Batch> batches;
    std::size_t n = p.size();
    for (const auto& s : def.sources) {
        const std::uint64_t from = k > 0 ? emittedBy(s, k - 1, h) : 0;
        const std::uint64_t to = emittedBy(s, k, h);
        if (to > from) {
            batches.push_back({&s, from, to, n});
            n += static_cast<std::size_t>(to - from);
        }
    }
    if (batches.empty())
        return;
    p.resize(n);
    drive.resize(n, 0);
    for (auto* v : {&rs, &tx, &ty, &tz, &pathR, &pathDx, &pathDy, &pathDz})
        v->resize(n, 0.0f);
    if (!anchorOf.empty())
        anchorOf.resize(n);
    for (const Batch& b : batches)
        pool->parallelFor(static_cast<std::size_t>(b.to - b.from), 4096, [&](std::size_t lo, std::size_t hi) {
            for (std::size_t j = lo; j < hi; ++j)
                spawn(*b.source, b.from + j, b.at + j);
        });
}

void World::Impl::spawn(const SourceDef& s, std::uint64_t j, std::size_t i)
{
    const std::uint64_t key = sourceKey(s, j);
    const std::uint64_t seed = def.seed;
    auto u = [&](RandomPurpose purpose, std::uint64_t c) { return uniformDouble(randomBits(seed, key, purpose, c)); };
    auto sym = [&](RandomPurpose purpose, std::uint64_t c) { return 2.0 * u(purpose, c) - 1.0; };

    Vec3 pos = s.center;
    switch (s.shape) {
    case SourceShape::Ball:
    case SourceShape::Disk: {
        // Rejection sampling in the cube: exact uniform density, a pure function of the counter.
        const bool ball = s.shape == SourceShape::Ball;
        for (std::uint64_t c = 0; c < 64; ++c) {
            const Vec3 q(sym(RandomPurpose::SourcePosition, 3 * c), sym(RandomPurpose::SourcePosition, 3 * c + 1),
                         ball ? sym(RandomPurpose::SourcePosition, 3 * c + 2) : 0.0);
            if (q.squaredNorm() <= 1.0) {
                pos = s.center + s.radius * q;
                break;
            }
        }
        break;
    }
    case SourceShape::Rectangle:
        for (int a = 0; a < 3; ++a)
            pos[a] = s.center[a] + sym(RandomPurpose::SourcePosition, static_cast<std::uint64_t>(a)) * s.halfExtents[a];
        break;
    case SourceShape::Points:
        pos = s.points[j];
        break;
    }
    if (s.positionJitter > 0.0)
        for (int a = 0; a < 3; ++a)
            pos[a] += s.positionJitter * sym(RandomPurpose::SourcePosition, 1000 + static_cast<std::uint64_t>(a));
    Vec3 vel = s.velocity;
    if (s.velocityJitter > 0.0)
        for (int a = 0; a < 3; ++a)
            vel[a] += s.velocityJitter * sym(RandomPurpose::SourceVelocity, static_cast<std::uint64_t>(a));
    Vec4 col = s.shape == SourceShape::Points && !s.pointColors.empty() ? s.pointColors[j] : s.color;
    if (s.colorJitter > 0.0)
        for (int a = 0; a < 4; ++a)
            col[a] += s.colorJitter * sym(RandomPurpose::SourceAttribute, static_cast<std::uint64_t>(a));
    double size = s.size;
    if (s.sizeJitter > 0.0)
        size *= 1.0 + s.sizeJitter * sym(RandomPurpose::SourceAttribute, 4);

    p.x[i] = static_cast<float>(pos.x());
    p.y[i] = static_cast<float>(pos.y());
    p.z[i] = static_cast<float>(pos.z());
    p.vx[i] = static_cast<float>(vel.x());
    p.vy[i] = static_cast<float>(vel.y());
    p.vz[i] = static_cast<float>(vel.z());
    p.r[i] = clamp01(col[0]);
    p.g[i] = clamp01(col[1]);
    p.b[i] = clamp01(col[2]);
    p.a[i] = clamp01(col[3]);
    p.sizes[i] = static_cast<float>(std::max(0.0, size));
    p.age[i] = 0.0f;
    p.id[i] = static_cast<std::uint32_t>(i);
    p.group[i] = s.id;
}

void World::Impl::recordSnapshots(std::int64_t k)
{
    for (const auto& d : def.keyframes) {
        if (!d.enabled || d.kind != KeyframeKind::Position || d.target.kind != TargetKind::Snapshot
            || d.target.snapshotStep != k)
            continue;
        const bool have = std::any_of(snaps.begin(), snaps.end(), [&](const Snapshot& s) { return s.keyframeId == d.id; });
        if (!have)
            snaps.push_back({d.id, p.x, p.y, p.z});
    }
}

// ---------------------------------------------------------------------------------------------
// Selection and activation

std::vector<std::uint32_t> World::Impl::select(const KeyframeDef& k) const
{
    const SelectionDef& s = k.selection;
    const std::size_t n = p.size();
    std::vector<std::uint32_t> cand;
    cand.reserve(s.mode == SelectionMode::All || s.mode == SelectionMode::Fraction || s.mode == SelectionMode::Count ? n : 0);
    for (std::size_t i = 0; i < n; ++i) {
        bool in = true;
        switch (s.mode) {
        case SelectionMode::All:
        case SelectionMode::Fraction:
        case SelectionMode::Count:
            break;
        case SelectionMode::IdRange:
            in = p.id[i] >= s.idFirst && p.id[i] <= s.idLast;
            break;
        case SelectionMode::Region:
            in = contains(s.region, p.x[i], p.y[i], p.z[i]);
            break;
        case SelectionMode::Group:
            in = p.group[i] == s.group;
            break;
        }
        if (in)
            cand.push_back(static_cast<std::uint32_t>(i));
    }
    std::size_t keep = cand.size();
    if (s.mode == SelectionMode::Count)
        keep = static_cast<std::size_t>(std::min<std::uint64_t>(s.count, cand.size()));
    else if (s.fraction < 1.0)
        keep = static_cast<std::size_t>(std::llround(s.fraction * static_cast<double>(cand.size())));
    if (keep < cand.size()) {
        // Seeded choice: the `keep` smallest hashes of (id, keyframe, selection seed).
        const std::uint64_t counter = (static_cast<std::uint64_t>(k.id) << 32) ^ s.seed;
        std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(cand.size());
        for (std::size_t c = 0; c < cand.size(); ++c)
            keyed[c] = {randomBits(def.seed, p.id[cand[c]], RandomPurpose::Selection, counter), cand[c]};
        std::nth_element(keyed.begin(), keyed.begin() + static_cast<std::ptrdiff_t>(keep), keyed.end());
        cand.resize(keep);
        for (std::size_t c = 0; c < keep; ++c)
            cand[c] = keyed[c].second;
        std::sort(cand.begin(), cand.end());
    }
    return cand;
}

float World::Impl::rOf(std::size_t index, std::uint32_t particle) const
{
    // The paper's r_i in (rMin, 1], fixed per (particle, keyframe).
    const KeyframeDef& d = def.keyframes[index];
    const float u = uniformFloat(randomBits(def.seed, p.id[particle], RandomPurpose::KeyframeScale, d.id));
    return static_cast<float>(1.0 - (1.0 - d.rMin) * static_cast<double>(u));
}

// Overlap rule: the keyframe activating later takes the particle over; the earlier keyframe drops
// it from its runtime list, so active lists are always disjoint.
void World::Impl::claim(std::size_t index, const std::vector<std::uint32_t>& selected)
{
    const auto slot = static_cast<std::uint16_t>(index + 1);
    summaryValid = 0;
    std::vector<char> lost(kf.size(), 0);
    for (std::size_t c = 0; c < selected.size(); ++c) {
        const std::uint32_t i = selected[c];
        if (drive[i] != 0 && drive[i] != slot)
            lost[drive[i] - 1] = 1;
        drive[i] = slot;
        rs[i] = rOf(index, i);
        pathR[i] = pathDx[i] = pathDy[i] = pathDz[i] = 0.0f;
        tx[i] = kf[index].tx[c];
        ty[i] = kf[index].ty[c];
        tz[i] = kf[index].tz[c];
    }
    for (std::size_t o = 0; o < kf.size(); ++o) {
        if (!lost[o])
            continue;
        KeyframeTargets& t = kf[o];
        const auto oslot = static_cast<std::uint16_t>(o + 1);
        std::size_t w = 0;
        const bool col = !t.tr.empty();
        const bool area = !t.area.empty();
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            if (drive[t.particles[c]] != oslot)
                continue;
            t.particles[w] = t.particles[c];
            t.tx[w] = t.tx[c];
            t.ty[w] = t.ty[c];
            t.tz[w] = t.tz[c];
            if (col) {
                t.tr[w] = t.tr[c];
                t.tg[w] = t.tg[c];
                t.tb[w] = t.tb[c];
                t.ta[w] = t.ta[c];
            }
            if (area)
                t.area[w] = t.area[c];
            ++w;
        }
        t.particles.resize(w);
        for (auto* v : {&t.tx, &t.ty, &t.tz})
            v->resize(w);
        if (col)
            for (auto* v : {&t.tr, &t.tg, &t.tb, &t.ta})
                v->resize(w);
        if (area)
            t.area.resize(w);
    }
}

void World::Impl::activate(std::size_t index)
{
    const KeyframeDef& d = def.keyframes[index];
    KeyframeTargets& t = kf[index];
    const std::string field = at("keyframes", index);
    std::vector<std::uint32_t> sel = select(d);
    t.phase = KeyframePhase::Travel;
    t.tx.clear();
    t.ty.clear();
    t.tz.clear();
    t.tr.clear();
    t.tg.clear();
    t.tb.clear();
    t.ta.clear();
    t.area.clear();
    const std::uint64_t kseed = mix64(def.seed ^ mix64(d.id) ^ d.selection.seed);

    if (d.kind == KeyframeKind::Attribute) {
        t.particles = std::move(sel);
        const auto& a = d.attributes;
        const std::size_t m = t.particles.size();
        if (!a.particleColors.empty() || a.color || a.opacity) {
            t.tr.resize(m);
            t.tg.resize(m);
            t.tb.resize(m);
            t.ta.resize(m);
            for (std::size_t c = 0; c < m; ++c) {
                const std::uint32_t i = t.particles[c];
                Vec4 col(p.r[i], p.g[i], p.b[i], p.a[i]);
                if (!a.particleColors.empty())
                    col = a.particleColors[c % a.particleColors.size()];
                else if (a.color)
                    col = *a.color;
                if (a.opacity)
                    col[3] = *a.opacity;
                t.tr[c] = static_cast<float>(col[0]);
                t.tg[c] = static_cast<float>(col[1]);
                t.tb[c] = static_cast<float>(col[2]);
                t.ta[c] = static_cast<float>(col[3]);
            }
        }
        return;
    }

    if (d.kind == KeyframeKind::Density) {
        const auto& areas = d.density.areas;
        const std::size_t m = sel.size();
        std::vector<std::size_t> counts(areas.size());
        std::size_t need = 0;
        for (std::size_t a = 0; a < areas.size(); ++a) {
            counts[a] = areas[a].count > 0 ? static_cast<std::size_t>(areas[a].count)
                                           : static_cast<std::size_t>(std::llround(areas[a].fraction * double(m)));
            need += counts[a];
        }
        if (need > m)
            throw ValidationError(field + ".density.areas", "need " + std::to_string(need)
                                  + " particles but the selection has only " + std::to_string(m)
                                  + " at activation (step " + std::to_string(d.activation) + ")");
        // Random split (paper §4): order by a seeded hash, give consecutive blocks to the areas.
        std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(m);
        for (std::size_t c = 0; c < m; ++c)
            keyed[c] = {randomBits(def.seed, p.id[sel[c]], RandomPurpose::DensitySplit, d.id), sel[c]};
        std::sort(keyed.begin(), keyed.end());
        std::vector<std::pair<std::uint32_t, std::uint32_t>> chosen; // (particle, area)
        std::size_t pos = 0;
        for (std::size_t a = 0; a < areas.size(); ++a)
            for (std::size_t c = 0; c < counts[a]; ++c)
                chosen.push_back({keyed[pos++].second, static_cast<std::uint32_t>(a)});
        std::sort(chosen.begin(), chosen.end());
        t.particles.resize(chosen.size());
        t.area.resize(chosen.size());
        t.tx.resize(chosen.size());
        t.ty.resize(chosen.size());
        t.tz.resize(chosen.size());
        for (std::size_t a = 0; a < areas.size(); ++a) {
            std::vector<geometry::Point> pts;
            try {
                geometry::ShapeSampler sampler(areas[a].shape);
                pts = sampler.sample(counts[a], geometry::SamplingMethod::UniformRandom, mix64(kseed ^ a));
            } catch (const std::exception& e) {
                throw ValidationError(at((field + ".density.areas").c_str(), a) + ".shape", e.what());
            }
            std::size_t next = 0;
            for (std::size_t c = 0; c < chosen.size(); ++c) {
                if (chosen[c].second != a)
                    continue;
                t.particles[c] = chosen[c].first;
                t.area[c] = static_cast<std::uint32_t>(a);
                t.tx[c] = static_cast<float>(pts[next].x());
                t.ty[c] = static_cast<float>(pts[next].y());
                t.tz[c] = static_cast<float>(areas[a].z);
                ++next;
            }
        }
        claim(index, t.particles);
        computeTargetSize(index);
        return;
    }

    // Position keyframe: one destination per selected particle.
    const TargetDef& target = d.target;
    switch (target.kind) {
    case TargetKind::Points: {
        if (sel.size() > target.points.size())
            sel.resize(target.points.size());
        const std::size_t m = sel.size();
        std::vector<std::uint32_t> perm(m);
        std::iota(perm.begin(), perm.end(), 0u);
        if (target.pairing == PointPairing::Assign && m > 0) {
            std::vector<geometry::Point> src(m), dst(m);
            for (std::size_t c = 0; c < m; ++c) {
                src[c] = {p.x[sel[c]], p.y[sel[c]]};
                dst[c] = target.points[c].head<2>();
            }
            perm = geometry::assign(src, dst, target.assignment, kseed);
        }
        const bool colored = !target.colors.empty();
        for (std::size_t c = 0; c < m; ++c) {
            const Vec3& q = target.points[perm[c]];
            t.tx.push_back(static_cast<float>(q.x()));
            t.ty.push_back(static_cast<float>(q.y()));
            t.tz.push_back(static_cast<float>(q.z()));
            if (colored) {
                const Vec4& col = target.colors[perm[c]];
                t.tr.push_back(static_cast<float>(col[0]));
                t.tg.push_back(static_cast<float>(col[1]));
                t.tb.push_back(static_cast<float>(col[2]));
                t.ta.push_back(static_cast<float>(col[3]));
            }
        }
        break;
    }
    case TargetKind::Snapshot: {
        const auto it = std::find_if(snaps.begin(), snaps.end(), [&](const Snapshot& s) { return s.keyframeId == d.id; });
        const std::size_t known = it == snaps.end() ? 0 : it->x.size();
        // Particles born after the snapshot have nowhere to return to: they stay free.
        sel.erase(std::remove_if(sel.begin(), sel.end(), [&](std::uint32_t i) { return i >= known; }), sel.end());
        for (const std::uint32_t i : sel) {
            t.tx.push_back(it->x[i]);
            t.ty.push_back(it->y[i]);
            t.tz.push_back(it->z[i]);
        }
        break;
    }
    case TargetKind::Shape: {
        const std::size_t m = sel.size();
        std::vector<geometry::Point> pts;
        std::vector<std::uint32_t> perm;
        try {
            geometry::ShapeSampler sampler(target.shape);
            pts = sampler.sample(m, target.sampling, kseed);
            std::vector<geometry::Point> src(m);
            for (std::size_t c = 0; c < m; ++c)
                src[c] = {p.x[sel[c]], p.y[sel[c]]};
            perm = geometry::assign(src, pts, target.assignment, mix64(kseed + 1));
        } catch (const std::exception& e) {
            throw ValidationError(field + ".target.shape", e.what());
        }
        for (std::size_t c = 0; c < m; ++c) {
            t.tx.push_back(static_cast<float>(pts[perm[c]].x()));
            t.ty.push_back(static_cast<float>(pts[perm[c]].y()));
            t.tz.push_back(static_cast<float>(target.z));
        }
        break;
    }
    }
    t.particles = std::move(sel);
    claim(index, t.particles);
    computeTargetSize(index);
    if (target.kind == TargetKind::Shape && target.morphSource)
        prepareMorph(index);
}

void World::Impl::release(std::size_t index, std::int64_t k)
{
    const KeyframeDef& d = def.keyframes[index];
    KeyframeTargets& t = kf[index];
    const auto slot = static_cast<std::uint16_t>(index + 1);
    const bool kick = d.release.kick.squaredNorm() > 0.0 || d.release.kickJitter > 0.0;
    summaryValid = 0;
    for (const std::uint32_t i : t.particles) {
        if (drive[i] != slot)
            continue;
        drive[i] = 0;
        rs[i] = 0.0f;
        pathR[i] = pathDx[i] = pathDy[i] = pathDz[i] = 0.0f;
        if (!kick)
            continue;
        float* v[3] = {&p.vx[i], &p.vy[i], &p.vz[i]};
        for (int a = 0; a < 3; ++a) {
            const double j = 2.0 * uniformDouble(randomBits(def.seed, p.id[i], RandomPurpose::ReleaseKick,
                                                            (static_cast<std::uint64_t>(d.id) << 2) + a)) - 1.0;
            *v[a] += static_cast<float>(d.release.kick[a] + d.release.kickJitter * j);
        }
    }
    (void)k;
    t.phase = KeyframePhase::Done;
}

void World::Impl::rebuildDerived()
{
    const std::size_t n = p.size();
    summaryValid = 0;
    drive.assign(n, 0);
    rs.assign(n, 0.0f);
    tx.assign(n, 0.0f);
    ty.assign(n, 0.0f);
    tz.assign(n, 0.0f);
    for (std::size_t o = 0; o < kf.size(); ++o) {
        const KeyframeTargets& t = kf[o];
        if (def.keyframes[o].kind == KeyframeKind::Attribute)
            continue;
        if (t.phase != KeyframePhase::Travel && t.phase != KeyframePhase::Hold)
            continue;
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            const std::uint32_t i = t.particles[c];
            drive[i] = static_cast<std::uint16_t>(o + 1);
            rs[i] = pathR[i] > 0.0f ? pathR[i] : rOf(o, i);
            tx[i] = t.tx[c];
            ty[i] = t.ty[c];
            tz[i] = t.tz[c];
        }
        computeTargetSize(o);
        const KeyframeDef& d = def.keyframes[o];
        if (t.phase == KeyframePhase::Travel && d.kind == KeyframeKind::Position
            && d.target.kind == TargetKind::Shape && d.target.morphSource)
            prepareMorph(o);
    }
}

// ---------------------------------------------------------------------------------------------
// Density keyframes (paper §4, DESIGN §3.2): centre-of-mass planning with lockstep kd refinement

void World::Impl::planDensity(std::size_t index, std::int64_t k)
{
    const KeyframeDef& d = def.keyframes[index];
    KeyframeTargets& t = kf[index];
    const auto slot = static_cast<std::uint16_t>(index + 1);
    // On the last step the lockstep split pairs each particle with one point; record that pairing
    // as the particle's destination (the hold keeps it there, the editor shows it).
    std::vector<std::pair<std::uint32_t, Eigen::Vector3d>> final;
    const std::int64_t steps = d.arrival - d.activation;
    const std::int64_t N = d.arrival - k;
    const double u = static_cast<double>(k + 1 - d.activation) / static_cast<double>(steps);
    const double nh = static_cast<double>(N) * h;

    // Work lists per area: (particle, target point) pairs that are still driven by this keyframe.
    for (std::size_t a = 0; a < d.density.areas.size(); ++a) {
        std::vector<std::uint32_t> parts;
        std::vector<Eigen::Vector3d> pts;
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            if (t.area[c] != a || drive[t.particles[c]] != slot)
                continue;
            parts.push_back(t.particles[c]);
            pts.emplace_back(t.tx[c], t.ty[c], t.tz[c]);
        }
        if (parts.empty())
            continue;
        int full = 0;
        while ((std::size_t(1) << full) < parts.size())
            ++full;
        // Divisions increase as t -> tn; on the last step every division is a single particle
        // with a single point, which is what makes the final density exact.
        const int depth = N == 1 ? full
                                 : std::min({full, d.density.maxDepth, static_cast<int>(std::floor(u * full))});

        struct Range { std::size_t b, e; int depth; };
        std::vector<Range> todo{{0, parts.size(), depth}};
        while (!todo.empty()) {
            const Range r = todo.back();
            todo.pop_back();
            const std::size_t m = r.e - r.b;
            if (r.depth > 0 && m > 1) {
                Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
                for (std::size_t c = r.b; c < r.e; ++c) {
                    const Eigen::Vector3d q(p.x[parts[c]], p.y[parts[c]], p.z[parts[c]]);
                    lo = lo.cwiseMin(q);
                    hi = hi.cwiseMax(q);
                }
                int axis = 0;
                (hi - lo).maxCoeff(&axis);
                const float* coord = axis == 0 ? p.x.data() : axis == 1 ? p.y.data() : p.z.data();
                const std::size_t mid = r.b + m / 2;
                // The same axis and the same counts for particles and points: lockstep split.
                std::nth_element(parts.begin() + std::ptrdiff_t(r.b), parts.begin() + std::ptrdiff_t(mid),
                                 parts.begin() + std::ptrdiff_t(r.e), [&](std::uint32_t i, std::uint32_t j) {
                                     return coord[i] < coord[j] || (coord[i] == coord[j] && i < j);
                                 });
                std::nth_element(pts.begin() + std::ptrdiff_t(r.b), pts.begin() + std::ptrdiff_t(mid),
                                 pts.begin() + std::ptrdiff_t(r.e), [&](const Eigen::Vector3d& q, const Eigen::Vector3d& w) {
                                     return q[axis] < w[axis]
                                         || (q[axis] == w[axis] && std::tie(q[0], q[1], q[2]) < std::tie(w[0], w[1], w[2]));
                                 });
                todo.push_back({mid, r.e, r.depth - 1});
                todo.push_back({r.b, mid, r.depth - 1});
                continue;
            }
            if (m == 1) {
                const std::uint32_t i = parts[r.b];
                tx[i] = static_cast<float>(pts[r.b].x());
                ty[i] = static_cast<float>(pts[r.b].y());
                tz[i] = static_cast<float>(pts[r.b].z());
                if (N == 1)
                    final.push_back({i, pts[r.b]});
                continue;
            }
            // One division: the same a_key for all of it, planned by its centre of mass X, V toward
            // the centroid P of its points. The kernel computes a_key from (t - x - N h v), so
            // t_i = (P - X - N h V) + x_i + N h v_i gives every member exactly the division's a_key.
            Eigen::Vector3d X = Eigen::Vector3d::Zero(), V = X, P = X;
            for (std::size_t c = r.b; c < r.e; ++c) {
                const std::uint32_t i = parts[c];
                X += Eigen::Vector3d(p.x[i], p.y[i], p.z[i]);
                V += Eigen::Vector3d(p.vx[i], p.vy[i], p.vz[i]);
                P += pts[c];
            }
            X /= double(m);
            V /= double(m);
            P /= double(m);
            const Eigen::Vector3d D = P - X - nh * V;
            for (std::size_t c = r.b; c < r.e; ++c) {
                const std::uint32_t i = parts[c];
                tx[i] = static_cast<float>(D.x() + p.x[i] + nh * p.vx[i]);
                ty[i] = static_cast<float>(D.y() + p.y[i] + nh * p.vy[i]);
                tz[i] = static_cast<float>(D.z() + p.z[i] + nh * p.vz[i]);
            }
        }
    }
    if (!final.empty()) {
        std::sort(final.begin(), final.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (std::size_t c = 0; c < t.particles.size(); ++c) {
            const auto it = std::lower_bound(final.begin(), final.end(), t.particles[c],
                                             [](const auto& a, std::uint32_t i) { return a.first < i; });
            if (it == final.end() || it->first != t.particles[c])
                continue;
            t.tx[c] = static_cast<float>(it->second.x());
            t.ty[c] = static_cast<float>(it->second.y());
            t.tz[c] = static_cast<float>(it->second.z());
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Forces and integration

void World::Impl::applyForces(std::size_t b, std::size_t n, std::int64_t k, float* ax, float* ay, float* az) const
{
    applyForcesAt(k, noise.data(), p.x.data() + b, p.y.data() + b, p.z.data() + b, p.vx.data() + b, p.vy.data() + b,
                  p.vz.data() + b, p.age.data() + b, n, ax, ay, az);
}

// F_i at step k for n particles given by their arrays (the real state or plausibility's candidate
// copies), accumulated into ax, ay, az; noises[fi] is force fi's turbulence set to step k's time.
KS_SIM_CLONES void World::Impl::applyForcesAt(std::int64_t k, const std::optional<CurlNoise>* noises,
                                              const float* __restrict x, const float* __restrict y,
                                              const float* __restrict z, const float* __restrict vx,
                                              const float* __restrict vy, const float* __restrict vz,
                                              const float* __restrict age, std::size_t n, float* __restrict ax,
                                              float* __restrict ay, float* __restrict az) const
{
    alignas(64) float mask[kChunk];
    alignas(64) static const auto kOnes = [] {
        std::array<float, kChunk> a;
        a.fill(1.0f);
        return a;
    }();
    for (std::size_t fi = 0; fi < def.forces.size(); ++fi) {
        const ForceDef& f = def.forces[fi];
        if (!f.enabled || k < f.windowStart || k >= f.windowEnd)
            continue;
        const bool regional = f.region.kind != RegionKind::Everywhere || f.region.invert;
        if ((f.kind == ForceKind::Gravity || f.kind == ForceKind::Wind) && !regional)
            continue; // folded into the constant acceleration
        // Region weight per particle (1 everywhere without a region): keeps every loop branch-free.
        const float* m = kOnes.data();
        if (regional) {
            for (std::size_t i = 0; i < n; ++i)
                mask[i] = contains(f.region, x[i], y[i], z[i]) ? 1.0f : 0.0f;
            m = mask;
        }
        const float s = static_cast<float>(f.strength);
        switch (f.kind) {
        case ForceKind::Gravity:
        case ForceKind::Wind: {
            const float gx = s * float(f.direction.x()), gy = s * float(f.direction.y()), gz = s * float(f.direction.z());
            for (std::size_t i = 0; i < n; ++i) {
                ax[i] += m[i] * gx;
                ay[i] += m[i] * gy;
                az[i] += m[i] * gz;
            }
            break;
        }
        case ForceKind::Drag: {
            // a = -(linear + quadratic |v - w|) (v - w), w the air velocity.
            const float lin = s * float(f.linear), quad = s * float(f.quadratic);
            const float wx = float(f.velocity.x()), wy = float(f.velocity.y()), wz = float(f.velocity.z());
            const float maxDrag = static_cast<float>(1.0 / h);
            for (std::size_t i = 0; i < n; ++i) {
                const float dx = vx[i] - wx, dy = vy[i] - wy, dz = vz[i] - wz;
                // Drag can stop a particle within a step but never reverse it: c h <= 1 keeps
                // strong quadratic drag at high speed stable (no blow-up to inf / NaN).
                const float c = std::min(lin + quad * std::sqrt(dx * dx + dy * dy + dz * dz), maxDrag) * m[i];
                ax[i] -= c * dx;
                ay[i] -= c * dy;
                az[i] -= c * dz;
            }
            break;
        }
        case ForceKind::Turbulence:
            noises[fi]->accumulate(x, y, z, ax, ay, az, n, s, regional ? m : nullptr);
            break;
        case ForceKind::Vortex: {
            // a = strength (n x d_perp) / (|d_perp|^2 + falloff^2): a swirl that fades with distance.
            const Vec3 axis = f.axis.normalized();
            const float nx = float(axis.x()), ny = float(axis.y()), nz = float(axis.z());
            const float cx = float(f.center.x()), cy = float(f.center.y()), cz = float(f.center.z());
            const float soft = float(f.falloff * f.falloff);
            for (std::size_t i = 0; i < n; ++i) {
                float dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
                const float along = dx * nx + dy * ny + dz * nz;
                dx -= along * nx;
                dy -= along * ny;
                dz -= along * nz;
                const float c = s / (dx * dx + dy * dy + dz * dz + soft) * m[i];
                ax[i] += c * (ny * dz - nz * dy);
                ay[i] += c * (nz * dx - nx * dz);
                az[i] += c * (nx * dy - ny * dx);
            }
            break;
        }
        case ForceKind::Attractor: {
            // a = strength d / sqrt(|d|^2 + falloff^2): ~strength far away, 0 at the centre.
            const float cx = float(f.center.x()), cy = float(f.center.y()), cz = float(f.center.z());
            const float soft = float(f.falloff * f.falloff);
            for (std::size_t i = 0; i < n; ++i) {
                const float dx = cx - x[i], dy = cy - y[i], dz = cz - z[i];
                const float c = s / std::sqrt(dx * dx + dy * dy + dz * dz + soft) * m[i];
                ax[i] += c * dx;
                ay[i] += c * dy;
                az[i] += c * dz;
            }
            break;
        }
        case ForceKind::Buoyancy: {
            // a = strength dir / (1 + age / decay): lift that fades as the smoke cools.
            const float bx = s * float(f.direction.x()), by = s * float(f.direction.y()), bz = s * float(f.direction.z());
            const float inv = float(1.0 / f.decay);
            for (std::size_t i = 0; i < n; ++i) {
                const float c = m[i] / (1.0f + age[i] * inv);
                ax[i] += c * bx;
                ay[i] += c * by;
                az[i] += c * bz;
            }
            break;
        }
        }
    }
}

KS_SIM_CLONES void World::Impl::integrate(std::size_t b, std::size_t e, std::int64_t k, const float constAccel[3],
                                         StatsSlice& slice)
{
    const bool obst = !obstacles.empty();
    const float hf = static_cast<float>(h);
    for (std::size_t cb = b; cb < e; cb += kChunk) {
        const std::size_t n = std::min(kChunk, e - cb);
        alignas(64) float ax[kChunk], ay[kChunk], az[kChunk];
        for (std::size_t i = 0; i < n; ++i) {
            ax[i] = constAccel[0];
            ay[i] = constAccel[1];
            az[i] = constAccel[2];
        }
        applyForces(cb, n, k, ax, ay, az);

        float* __restrict x = p.x.data() + cb;
        float* __restrict y = p.y.data() + cb;
        float* __restrict z = p.z.data() + cb;
        float* __restrict vx = p.vx.data() + cb;
        float* __restrict vy = p.vy.data() + cb;
        float* __restrict vz = p.vz.data() + cb;
        float* __restrict age = p.age.data() + cb;
        const std::uint16_t* dr = drive.data() + cb;

        // Which keyframes drive this chunk: none (0), exactly one (its slot) or several (kMixed).
        const std::uint16_t summary = chunkSlot[cb / kChunk];
        const std::uint16_t only = summary == kMixed ? 0 : summary;
        const bool mixed = summary == kMixed;

        if (summary == 0) {
            integrateFree(x, y, z, vx, vy, vz, age, ax, ay, az, n, hf);
            continue;
        }
        // The velocities before the step, for the smoothness figure |dv| / |v| of driven particles.
        alignas(64) float ovx[kChunk], ovy[kChunk], ovz[kChunk];
        std::memcpy(ovx, vx, n * sizeof(float));
        std::memcpy(ovy, vy, n * sizeof(float));
        std::memcpy(ovz, vz, n * sizeof(float));
        const float* __restrict r = rs.data() + cb;
        const float* __restrict px = tx.data() + cb;
        const float* __restrict py = ty.data() + cb;
        const float* __restrict pz = tz.data() + cb;
        const float* __restrict dx = pathDx.data() + cb;
        const float* __restrict dy = pathDy.data() + cb;
        const float* __restrict dz = pathDz.data() + cb;
        if (!mixed && slots[only].mode == SlotMode::Travel) {
            if (slots[only].detour)
                integrateTravel<true>(x, y, z, vx, vy, vz, age, ax, ay, az, r, px, py, pz, dx, dy, dz, n, hf, slots[only]);
            else
                integrateTravel<false>(x, y, z, vx, vy, vz, age, ax, ay, az, r, px, py, pz, dx, dy, dz, n, hf, slots[only]);
        } else {
            // General case: several keyframes and/or holding particles in this chunk.
            for (std::size_t i = 0; i < n; ++i) {
                const SlotParams& sp = slots[dr[i]];
                float a[3] = {ax[i], ay[i], az[i]};
                if (sp.mode == SlotMode::Travel) {
                    const float w = sp.s * r[i];
                    a[0] = w * (a[0] + dx[i]) + (px[i] - x[i] - sp.nh * vx[i]) * sp.c2 + sp.cv * vx[i];
                    a[1] = w * (a[1] + dy[i]) + (py[i] - y[i] - sp.nh * vy[i]) * sp.c2 + sp.cv * vy[i];
                    a[2] = w * (a[2] + dz[i]) + (pz[i] - z[i] - sp.nh * vz[i]) * sp.c2 + sp.cv * vz[i];
                } else if (sp.mode == SlotMode::Hold) {
                    // Damped spring to the target; external forces are off while held.
                    a[0] = -sp.stiffness * (x[i] - px[i]) - sp.damping * vx[i];
                    a[1] = -sp.stiffness * (y[i] - py[i]) - sp.damping * vy[i];
                    a[2] = -sp.stiffness * (z[i] - pz[i]) - sp.damping * vz[i];
                    if (sp.jitter > 0.0f) {
                        const std::uint32_t id = p.id[cb + i];
                        for (int c = 0; c < 3; ++c)
                            a[c] += sp.jitter * (2.0f * uniformFloat(randomBits(def.seed, id, RandomPurpose::HoldJitter,
                                                                                std::uint64_t(k) * 3 + std::uint64_t(c))) - 1.0f);
                    }
                }
                vx[i] += hf * a[0];
                vy[i] += hf * a[1];
                vz[i] += hf * a[2];
                x[i] += hf * vx[i];
                y[i] += hf * vy[i];
                z[i] += hf * vz[i];
                age[i] += hf;
            }
        }
        // The smoothness histogram and obstacle entries of travelling particles, counted here while
        // the chunk is in cache (collide() never moves a travelling particle).
        alignas(64) std::int32_t bins[kChunk];
        for (std::size_t i = 0; i < n; ++i)
            bins[i] = velocityBin(ovx[i], ovy[i], ovz[i], vx[i], vy[i], vz[i]);
        if (!mixed && slots[only].mode == SlotMode::Travel) {
            // One travelling keyframe: one histogram, and free particles of the chunk masked out.
            std::vector<std::uint64_t>& hist = slice.velocityHistogram[only - 1];
            if (hist.empty())
                hist.assign(KeyframeStats::kVelocityBins, 0);
            for (std::size_t i = 0; i < n; ++i)
                bins[i] = dr[i] != 0 ? bins[i] : -1;
            std::uint64_t* __restrict h = hist.data();
            for (std::size_t i = 0; i < n; ++i)
                if (bins[i] >= 0)
                    ++h[bins[i]];
            if (obst)
                for (std::size_t i = 0; i < n; ++i)
                    if (dr[i] != 0 && insideAnyObstacle(x[i], y[i]))
                        ++slice.obstacleEntries[only - 1];
            continue;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint16_t d = dr[i];
            if (d == 0 || slots[d].mode != SlotMode::Travel)
                continue;
            if (bins[i] >= 0) {
                std::vector<std::uint64_t>& hist = slice.velocityHistogram[d - 1];
                if (hist.empty())
                    hist.assign(KeyframeStats::kVelocityBins, 0);
                ++hist[static_cast<std::size_t>(bins[i])];
            }
            if (obst && insideAnyObstacle(x[i], y[i]))
                ++slice.obstacleEntries[d - 1];
        }
    }
}

void World::Impl::blendAttributes(std::size_t index, std::int64_t k)
{
    // Attributes follow the keyframe's weight: w = 1 - s(u), from 0 at t0 to 1 at tn. Blending the
    // remaining distance by (w_next - w_prev) / (1 - w_prev) each step equals lerp(start, target, w)
    // without storing the start values, and lands exactly on the target when w_next = 1.
    const KeyframeDef& d = def.keyframes[index];
    const KeyframeTargets& t = kf[index];
    const double steps = static_cast<double>(d.arrival - d.activation);
    const double wPrev = k == d.activation ? 0.0 : 1.0 - weightAt(d.weight, double(k - d.activation) / steps);
    const double wNext = 1.0 - weightAt(d.weight, double(k + 1 - d.activation) / steps);
    const float f = wPrev >= 1.0 ? 1.0f : static_cast<float>(std::clamp((wNext - wPrev) / (1.0 - wPrev), 0.0, 1.0));
    const std::size_t m = t.particles.size();
    const bool color = !t.tr.empty();
    const bool rgb = d.kind != KeyframeKind::Attribute || d.attributes.color || !d.attributes.particleColors.empty();
    std::optional<float> size, vel[3];
    if (d.kind == KeyframeKind::Attribute) {
        if (d.attributes.size)
            size = static_cast<float>(*d.attributes.size);
        if (d.attributes.velocity)
            for (int c = 0; c < 3; ++c)
                vel[c] = static_cast<float>((*d.attributes.velocity)[c]);
    }
    if (!color && !size && !vel[0])
        return;
    auto lerp = [f](float& v, float target) { v = f >= 1.0f ? target : v + (target - v) * f; };
    const auto slot = static_cast<std::uint16_t>(index + 1);
    const bool driven = d.kind != KeyframeKind::Attribute;
    pool->parallelFor(m, 4096, [&](std::size_t b, std::size_t e) {
        for (std::size_t c = b; c < e; ++c) {
            const std::uint32_t i = t.particles[c];
            if (driven && drive[i] != slot)
                continue;
            if (color) {
                if (rgb) {
                    lerp(p.r[i], t.tr[c]);
                    lerp(p.g[i], t.tg[c]);
                    lerp(p.b[i], t.tb[c]);
                }
                lerp(p.a[i], t.ta[c]);
            }
            if (size)
                lerp(p.sizes[i], *size);
            if (vel[0]) {
                lerp(p.vx[i], *vel[0]);
                lerp(p.vy[i], *vel[1]);
                lerp(p.vz[i], *vel[2]);
            }
        }
    });
}

void World::Impl::constantAccel(std::int64_t k, float out[3]) const
{
    // Gravity and wind without a region are the same for every particle: folded into one constant.
    double c[3] = {0.0, 0.0, 0.0};
    for (const ForceDef& f : def.forces) {
        if (!f.enabled || k < f.windowStart || k >= f.windowEnd)
            continue;
        if ((f.kind == ForceKind::Gravity || f.kind == ForceKind::Wind) && f.region.kind == RegionKind::Everywhere
            && !f.region.invert)
            for (int a = 0; a < 3; ++a)
                c[a] += f.strength * f.direction[a];
    }
    for (int a = 0; a < 3; ++a)
        out[a] = static_cast<float>(c[a]);
}

SlotParams World::Impl::travelParams(const KeyframeDef& d, std::int64_t k) const
{
    SlotParams sp;
    const std::int64_t N = d.arrival - k;
    const double u = static_cast<double>(k + 1 - d.activation) / static_cast<double>(d.arrival - d.activation);
    sp.mode = SlotMode::Travel;
    sp.detour = d.plausibility.enabled && d.plausibility.detour > 0.0;
    sp.s = static_cast<float>(weightAt(d.weight, u));
    sp.nh = static_cast<float>(static_cast<double>(N) * h);
    const double Nd = static_cast<double>(N);
    sp.c2 = static_cast<float>(2.0 / (h * h * Nd * (Nd + 1.0)));
    if (d.arriveAtRest && N >= 2) {
        // Accelerations a_m = A + m B for the remaining steps m = 0..N-1 of semi-implicit
        // Euler meet both x_N = p and v_N = 0:
        //   h^2 (N(N+1)/2 A + (N+1)N(N-1)/6 B) = D = p - x - N h v
        //   h   (N A      + N(N-1)/2 B)        = E = -v
        // so A = (N(N-1)/2 D / h^2 - (N+1)N(N-1)/6 E / h) / det, det = N^2 (N^2 - 1) / 12,
        // i.e. A = c2 D + cv v (the discrete twin of 6 (p - x) / T^2 - 4 v / T).
        // The last step (N = 1) can only meet the position and does (plain a_key).
        const double det = Nd * Nd * (Nd * Nd - 1.0) / 12.0;
        sp.c2 = static_cast<float>(Nd * (Nd - 1.0) / 2.0 / (h * h) / det);
        sp.cv = static_cast<float>((Nd + 1.0) * Nd * (Nd - 1.0) / 6.0 / h / det);
    }
    return sp;
}

void World::Impl::summarize()
{
    const std::size_t n = p.size();
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    chunkSlot.resize(chunks, 0);
    for (std::size_t c = summaryValid / kChunk; c < chunks; ++c) {
        std::uint16_t only = 0;
        for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
            const std::uint16_t s = drive[i];
            if (s != 0 && s != only) {
                if (only != 0) {
                    only = kMixed;
                    break;
                }
                only = s;
            }
        }
        chunkSlot[c] = only;
    }
    summaryValid = n;
}

void World::Impl::doStep()
{
    const std::int64_t k = step;
    recordSnapshots(k);
    for (std::size_t o = 0; o < def.keyframes.size(); ++o)
        if (def.keyframes[o].enabled && def.keyframes[o].activation == k && kf[o].phase == KeyframePhase::Pending) {
            try {
                activate(o);
            } catch (...) {
                // Leave the keyframe pending (every later step() reports the same error).
                kf[o] = KeyframeTargets{};
                kf[o].keyframeId = def.keyframes[o].id;
                throw;
            }
        }

    // Per-step constants: the constant part of F_i, noise time, and each driving keyframe's slot.
    float constAccel[3] = {0.0f, 0.0f, 0.0f};
    constantAccel(k, constAccel);
    for (std::size_t fi = 0; fi < def.forces.size(); ++fi)
        if (def.forces[fi].kind == ForceKind::Turbulence)
            noise[fi]->setTime(static_cast<double>(k) * h);
    for (std::size_t o = 0; o < def.keyframes.size(); ++o) {
        const KeyframeDef& d = def.keyframes[o];
        SlotParams& sp = slots[o + 1];
        sp = {};
        if (d.kind == KeyframeKind::Attribute)
            continue;
        if (kf[o].phase == KeyframePhase::Travel) {
            sp = travelParams(d, k);
            if (d.kind == KeyframeKind::Density && d.density.method == DensityMethod::CenterOfMass)
                planDensity(o, k);
            const PlausibilityDef& pd = d.plausibility;
            if (pd.enabled && (k - d.activation) % pd.cadence == 0)
                evaluatePaths(o, k);
        } else if (kf[o].phase == KeyframePhase::Hold) {
            sp.mode = SlotMode::Hold;
            sp.stiffness = static_cast<float>(d.hold.stiffness);
            sp.damping = static_cast<float>(2.0 * std::sqrt(d.hold.stiffness));
            sp.jitter = static_cast<float>(d.hold.jitter);
        }
    }

    summarize();
    std::mutex merge;
    pool->parallelFor(p.size(), kChunk * 8, [&](std::size_t b, std::size_t e) {
        StatsSlice slice{std::vector<std::vector<std::uint64_t>>(stats.size()),
                         std::vector<std::uint64_t>(stats.size(), 0)};
        integrate(b, e, k, constAccel, slice);
        const std::lock_guard<std::mutex> lock(merge);
        mergeStats(slice);
    });
    if (!obstacles.empty())
        pool->parallelFor(p.size(), 4096, [&](std::size_t b, std::size_t e) { collide(b, e); });

    for (std::size_t o = 0; o < def.keyframes.size(); ++o)
        if (kf[o].phase == KeyframePhase::Travel)
            blendAttributes(o, k);

    step = k + 1;
    if (hook)
        hook(p, k, h);
    emit(step);

    for (std::size_t o = 0; o < def.keyframes.size(); ++o) {
        const KeyframeDef& d = def.keyframes[o];
        KeyframeTargets& t = kf[o];
        if (t.phase == KeyframePhase::Travel && step == d.arrival) {
            if (d.kind == KeyframeKind::Attribute) {
                t.phase = KeyframePhase::Done;
            } else if (d.hold.duration > 0) {
                t.phase = KeyframePhase::Hold;
                // Density: hold each particle at its own target point, not the division's.
                if (d.kind == KeyframeKind::Density)
                    rebuildDerived();
                // a_key lands the position, not the velocity: the form holds from the moment of
                // arrival, so the arrival speed is taken out (otherwise the spring overshoots).
                const auto slot = static_cast<std::uint16_t>(o + 1);
                for (const std::uint32_t i : t.particles)
                    if (drive[i] == slot)
                        p.vx[i] = p.vy[i] = p.vz[i] = 0.0f;
            } else {
                release(o, step);
            }
        } else if (t.phase == KeyframePhase::Hold && step == d.arrival + d.hold.duration) {
            release(o, step);
        }
    }
    refreshDiagnostics();
}

// ---------------------------------------------------------------------------------------------
// World

World::World(SceneDef def, WorldOptions opts)
{
    validate(def);
    m_impl = std::make_unique<Impl>(std::move(def));
    m_impl->pool = std::make_unique<ThreadPool>(std::max(1, opts.threads));
    m_impl->init();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step()
{
    m_impl->doStep();
}

void World::advanceTo(std::int64_t target)
{
    if (target < 0)
        throw std::invalid_argument("World::advanceTo: step " + std::to_string(target) + " is negative");
    if (target < m_impl->step)
        reset();
    while (m_impl->step < target)
        m_impl->doStep();
}

void World::reset()
{
    m_impl->init();
}

std::int64_t World::currentStep() const
{
    return m_impl->step;
}

double World::stepSeconds() const
{
    return m_impl->h;
}

const ParticleBuffer& World::particles() const
{
    return m_impl->p;
}

const SceneDef& World::def() const
{
    return m_impl->def;
}

WorldState World::saveState() const
{
    const Impl& m = *m_impl;
    // A world where plausibility never chose a path saves no path arrays.
    const bool chosen = std::any_of(m.pathR.begin(), m.pathR.end(), [](float r) { return r != 0.0f; })
        || std::any_of(m.pathDx.begin(), m.pathDx.end(), [](float v) { return v != 0.0f; })
        || std::any_of(m.pathDy.begin(), m.pathDy.end(), [](float v) { return v != 0.0f; })
        || std::any_of(m.pathDz.begin(), m.pathDz.end(), [](float v) { return v != 0.0f; });
    WorldState s{m.step, m.p, m.kf, m.snaps, m.stats, {}, {}, {}, {}};
    if (chosen) {
        s.pathR = m.pathR;
        s.pathDx = m.pathDx;
        s.pathDy = m.pathDy;
        s.pathDz = m.pathDz;
    }
    return s;
}

void World::restoreState(const WorldState& state)
{
    const auto& q = state.particles;
    const std::size_t n = q.size();
    const bool consistent = q.y.size() == n && q.z.size() == n && q.vx.size() == n && q.vy.size() == n
        && q.vz.size() == n && q.r.size() == n && q.g.size() == n && q.b.size() == n && q.a.size() == n
        && q.sizes.size() == n && q.age.size() == n && q.id.size() == n && q.group.size() == n;
    if (!consistent || state.step < 0 || state.keyframes.size() != m_impl->def.keyframes.size())
        throw std::invalid_argument("World::restoreState: the state does not belong to this scene");
    for (std::size_t o = 0; o < state.keyframes.size(); ++o) {
        const auto& t = state.keyframes[o];
        const std::size_t m = t.particles.size();
        const bool attribute = m_impl->def.keyframes[o].kind == KeyframeKind::Attribute;
        const bool sized = (attribute ? t.tx.empty() : t.tx.size() == m) && t.ty.size() == t.tx.size()
            && t.tz.size() == t.tx.size() && (t.tr.empty() || t.tr.size() == m) && t.tg.size() == t.tr.size()
            && t.tb.size() == t.tr.size() && t.ta.size() == t.tr.size() && (t.area.empty() || t.area.size() == m);
        if (t.keyframeId != m_impl->def.keyframes[o].id || !sized)
            throw std::invalid_argument("World::restoreState: keyframe " + std::to_string(o) + " does not match");
        for (const auto i : t.particles)
            if (i >= n)
                throw std::invalid_argument("World::restoreState: keyframe " + std::to_string(o)
                                            + " names a particle that does not exist");
    }
    for (const auto& snap : state.snapshots)
        if (snap.y.size() != snap.x.size() || snap.z.size() != snap.x.size() || snap.x.size() > n)
            throw std::invalid_argument("World::restoreState: a snapshot does not match");
    // Path choices and statistics may be absent (a checkpoint relabelled for an edited scene):
    // then no path is chosen and the figures start over.
    const bool paths = !state.pathR.empty();
    if (paths && (state.pathR.size() != n || state.pathDx.size() != n || state.pathDy.size() != n
                  || state.pathDz.size() != n))
        throw std::invalid_argument("World::restoreState: the path arrays do not match the particles");
    if (!state.stats.empty()) {
        if (state.stats.size() != state.keyframes.size())
            throw std::invalid_argument("World::restoreState: the keyframe statistics do not match");
        for (const auto& st : state.stats)
            if (st.velocityHistogram.size() != std::size_t(KeyframeStats::kVelocityBins))
                throw std::invalid_argument("World::restoreState: a velocity histogram does not match");
    }
    Impl& m = *m_impl;
    m.step = state.step;
    m.p = state.particles;
    m.kf = state.keyframes;
    m.snaps = state.snapshots;
    if (paths) {
        m.pathR = state.pathR;
        m.pathDx = state.pathDx;
        m.pathDy = state.pathDy;
        m.pathDz = state.pathDz;
    } else {
        for (auto* v : {&m.pathR, &m.pathDx, &m.pathDy, &m.pathDz})
            v->assign(n, 0.0f);
    }
    if (state.stats.empty())
        m.resetStats();
    else
        m.stats = state.stats;
    m.rebuildDerived();
    m.refreshDiagnostics();
}

std::uint64_t World::stateHash() const
{
    const Impl& m = *m_impl;
    std::uint64_t h = mix64(static_cast<std::uint64_t>(m.step));
    for (const auto* v : {&m.p.x, &m.p.y, &m.p.z, &m.p.vx, &m.p.vy, &m.p.vz, &m.p.r, &m.p.g, &m.p.b, &m.p.a,
                          &m.p.sizes, &m.p.age})
        h = hashVec(h, *v);
    h = hashVec(h, m.p.id);
    h = hashVec(h, m.p.group);
    for (const auto& t : m.kf) {
        h = mix64(h ^ t.keyframeId ^ (static_cast<std::uint64_t>(t.phase) << 40));
        h = hashVec(h, t.particles);
        for (const auto* v : {&t.tx, &t.ty, &t.tz, &t.tr, &t.tg, &t.tb, &t.ta})
            h = hashVec(h, *v);
        h = hashVec(h, t.area);
    }
    for (const auto& s : m.snaps) {
        h = mix64(h ^ s.keyframeId);
        for (const auto* v : {&s.x, &s.y, &s.z})
            h = hashVec(h, *v);
    }
    for (const auto* v : {&m.pathR, &m.pathDx, &m.pathDy, &m.pathDz})
        h = hashVec(h, *v);
    for (const auto& st : m.stats) {
        h = hashVec(h, st.velocityHistogram);
        const std::uint64_t counts[] = {st.evaluations, st.candidates, st.replacements, st.obstacleEntries,
                                        std::bit_cast<std::uint64_t>(st.gSum), std::bit_cast<std::uint64_t>(st.gMin),
                                        static_cast<std::uint64_t>(st.maxAttemptsUsed)};
        h = hashWords(h, counts, sizeof(counts));
    }
    return h;
}

void World::setThreadCount(int threads)
{
    m_impl->pool = std::make_unique<ThreadPool>(std::max(1, threads));
}

int World::threadCount() const
{
    return m_impl->pool->threadCount();
}

const KeyframeTargets* World::keyframeTargets(std::uint32_t id) const
{
    for (const auto& t : m_impl->kf)
        if (t.keyframeId == id)
            return &t;
    return nullptr;
}

const KeyframeDiagnostics* World::keyframeDiagnostics(std::uint32_t id) const
{
    for (const auto& d : m_impl->diag)
        if (d.keyframeId == id)
            return &d;
    return nullptr;
}

void World::setStepHook(StepHook hook)
{
    m_impl->hook = std::move(hook);
}

} // namespace ks::sim
