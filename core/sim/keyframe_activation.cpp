// Keyframe activation (paper §3-§5): which particles a keyframe drives (selection, the overlap
// rule) and toward what (per target kind: points, snapshot, sampled shape, mesh, density areas);
// the samplers, assignments and morphs go through the TargetCache when the World has one.

#include "base/interrupt.h"
#include "sim/world_impl.h"

#include "base/rng.h"
#include "geometry/assignment.h"
#include "geometry/color_raster.h"
#include "geometry/mesh_sampling.h"
#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "geometry/volume.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace ks::sim {

namespace {

/// Appends destination q and, when the target carries colours (`color` set), its colour.
template <typename Point, typename Color>
void pushDestination(KeyframeTargets& t, const Point& q, const Color* color)
{
    t.tx.push_back(static_cast<float>(q[0]));
    t.ty.push_back(static_cast<float>(q[1]));
    t.tz.push_back(static_cast<float>(q[2]));
    if (color) {
        t.tr.push_back(static_cast<float>((*color)[0]));
        t.tg.push_back(static_cast<float>((*color)[1]));
        t.tb.push_back(static_cast<float>((*color)[2]));
        t.ta.push_back(static_cast<float>((*color)[3]));
    }
}

} // namespace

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
            in = contains(s.region, p.x()[i], p.y()[i], p.z()[i]);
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
        if (!a.particleColors.empty() || a.color || a.opacity || a.animates(AttributeParam::Color)
            || a.animates(AttributeParam::Opacity)) {
            t.tr.resize(m);
            t.tg.resize(m);
            t.tb.resize(m);
            t.ta.resize(m);
            for (std::size_t c = 0; c < m; ++c) {
                const std::uint32_t i = t.particles[c];
                Vec4 col(p.r()[i], p.g()[i], p.b()[i], p.a()[i]);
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
            // A plane area's points lie at its z; a volume's are drawn in 3D.
            std::vector<geometry::Point3> pts;
            const std::string where = at((field + ".density.areas").c_str(), a);
            try {
                if (areas[a].volume) {
                    pts = geometry::Volume(*areas[a].volume).sample(counts[a], mix64(kseed ^ a));
                } else {
                    for (const geometry::Point& q : sampleShape(areas[a].shape, counts[a],
                                                                geometry::SamplingMethod::UniformRandom, mix64(kseed ^ a)))
                        pts.emplace_back(q.x(), q.y(), areas[a].z);
                }
            } catch (const base::Interrupted&) {
                throw;
            } catch (const std::exception& e) {
                throw ValidationError(where + (areas[a].volume ? ".volume" : ".shape"), e.what());
            }
            std::size_t next = 0;
            for (std::size_t c = 0; c < chosen.size(); ++c) {
                if (chosen[c].second != a)
                    continue;
                t.particles[c] = chosen[c].first;
                t.area[c] = static_cast<std::uint32_t>(a);
                t.tx[c] = static_cast<float>(pts[next].x());
                t.ty[c] = static_cast<float>(pts[next].y());
                t.tz[c] = static_cast<float>(pts[next].z());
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
                src[c] = {p.x()[sel[c]], p.y()[sel[c]]};
                dst[c] = target.points[c].head<2>();
            }
            perm = assignTargets(src, dst, target.assignment, kseed);
        }
        const bool colored = !target.colors.empty();
        for (std::size_t c = 0; c < m; ++c)
            pushDestination(t, target.points[perm[c]], colored ? &target.colors[perm[c]] : nullptr);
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
            pts = sampleShape(target.shape, m, target.sampling, kseed);
            std::vector<geometry::Point> src(m);
            for (std::size_t c = 0; c < m; ++c)
                src[c] = {p.x()[sel[c]], p.y()[sel[c]]};
            perm = assignTargets(src, pts, target.assignment, mix64(kseed + 1));
        } catch (const base::Interrupted&) {
            throw;
        } catch (const std::exception& e) {
            throw ValidationError(field + ".target.shape", e.what());
        }
        const bool colored = !target.shapeColors.empty();
        for (std::size_t c = 0; c < m; ++c) {
            const geometry::Point& q = pts[perm[c]];
            const std::array<double, 4> color = colored ? geometry::colorAt(target.shapeColors, q) : std::array<double, 4>{};
            pushDestination(t, geometry::Point3(q.x(), q.y(), target.z), colored ? &color : nullptr);
        }
        break;
    }
    case TargetKind::Mesh: {
        const std::size_t m = sel.size();
        geometry::MeshSamples samples;
        std::vector<std::uint32_t> perm;
        try {
            samples = sampleMesh(target.mesh, target.fill, m, kseed);
            std::vector<geometry::Point3> src(m);
            for (std::size_t c = 0; c < m; ++c)
                src[c] = {p.x()[sel[c]], p.y()[sel[c]], p.z()[sel[c]]};
            perm = assignTargets3d(src, samples.points, target.assignment, mix64(kseed + 1));
        } catch (const base::Interrupted&) {
            throw;
        } catch (const std::exception& e) {
            throw ValidationError(field + ".target.mesh", e.what());
        }
        if (!target.shapeColors.empty()) {
            samples.colors.resize(m);
            for (std::size_t c = 0; c < m; ++c)
                samples.colors[c] = geometry::colorAt(target.shapeColors, samples.points[c].head<2>());
        }
        const bool colored = !samples.colors.empty();
        for (std::size_t c = 0; c < m; ++c)
            pushDestination(t, samples.points[perm[c]], colored ? &samples.colors[perm[c]] : nullptr);
        break;
    }
    }
    t.particles = std::move(sel);
    claim(index, t.particles);
    computeTargetSize(index);
    if (target.kind == TargetKind::Shape && target.morphSource)
        prepareMorph(index);
}

std::vector<geometry::Point> World::Impl::sampleShape(const geometry::Shape& shape, std::size_t count,
                                                     geometry::SamplingMethod method, std::uint64_t seed) const
{
    if (targets)
        return targets->sample(shape, count, method, seed);
    return geometry::ShapeSampler(shape).sample(count, method, seed);
}

std::vector<std::uint32_t> World::Impl::assignTargets(std::span<const geometry::Point> sources,
                                                      std::span<const geometry::Point> destinations,
                                                      geometry::AssignmentMethod method, std::uint64_t seed) const
{
    if (targets)
        return targets->assign(sources, destinations, method, seed);
    return geometry::assign(sources, destinations, method, seed);
}

geometry::MeshSamples World::Impl::sampleMesh(const geometry::Mesh& mesh, geometry::MeshFill fill,
                                              std::size_t count, std::uint64_t seed) const
{
    if (targets)
        return targets->meshSample(mesh, fill, count, seed);
    return geometry::MeshSampler(mesh, fill).sample(count, seed);
}

std::vector<std::uint32_t> World::Impl::assignTargets3d(std::span<const geometry::Point3> sources,
                                                        std::span<const geometry::Point3> destinations,
                                                        geometry::AssignmentMethod method,
                                                        std::uint64_t seed) const
{
    if (targets)
        return targets->assign3d(sources, destinations, method, seed);
    return geometry::assign3d(sources, destinations, method, seed);
}

std::shared_ptr<const geometry::Morph> World::Impl::buildMorph(const geometry::Shape& source,
                                                               const geometry::Shape& target,
                                                               const geometry::MorphDef& def) const
{
    if (targets)
        return targets->morph(source, target, def);
    return std::make_shared<const geometry::Morph>(source, target, def);
}

} // namespace ks::sim
