#include "sim/world.h"
#include "sim/world_impl.h"

#include "base/interrupt.h"
#include "geometry/shape_error.h"

#include "base/rng.h"
#include "geometry/morph.h"
#include "sim/curl_noise.h"
#include "sim/forces.h"
#include "sim/fused_kernel.h"
#include "sim/thread_pool.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>

namespace ks::sim {

namespace {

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

template <class T, class A>
std::uint64_t hashVec(std::uint64_t h, const std::vector<T, A>& v)
{
    return hashWords(h, v.data(), v.size() * sizeof(T));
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
// Setup and the step's orchestration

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
    forcesAnimated = anyForceAnimated(def.forces);
    forcesNow.clear();
    if (forcesAnimated)
        forcesNow = def.forces;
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
    obMinX = obMinY = obMinZ = std::numeric_limits<double>::infinity();
    obMaxX = obMaxY = obMaxZ = -obMinX;
    for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
        const ObstacleDef& o = def.obstacles[i];
        if (!o.enabled)
            continue;
        try {
            obstacles.push_back(prepareObstacle(o));
        } catch (const geometry::ShapeError& e) {
            throw ValidationError(at("obstacles", i) + ".mesh", e.what());
        }
        obMinX = std::min(obMinX, obstacles.back().minX);
        obMinY = std::min(obMinY, obstacles.back().minY);
        obMinZ = std::min(obMinZ, obstacles.back().minZ);
        obMaxX = std::max(obMaxX, obstacles.back().maxX);
        obMaxY = std::max(obMaxY, obstacles.back().maxY);
        obMaxZ = std::max(obMaxZ, obstacles.back().maxZ);
    }
    std::uint64_t total = 0;
    for (const auto& s : def.sources)
        total += s.shape == SourceShape::Points ? s.points.size() : s.count;
    if (total > 0) {
        p.reserve(total);
        for (auto* v : {&rs, &tx, &ty, &tz})
            v->reserve(total);
        for (auto* v : {&pathR, &pathDx, &pathDy, &pathDz})
            v->reserve(total);
        drive.reserve(total);
    }
    emit(0);
    refreshDiagnostics();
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
    base::throwIfInterrupted();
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
    if (forcesAnimated)
        forcesAtStep(def.forces, k, forcesNow);
    constantAcceleration(activeForces(), k, constAccel);
    setNoisesAtStep(def.forces, k, h, noise.data());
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
    const std::optional<FusedForces> fused =
        fusedKernels ? fusedForcesOf(activeForces(), noise, k, h, constAccel) : std::nullopt;
    std::mutex merge;
    pool->parallelFor(p.size(), kChunk * 8, [&](std::size_t b, std::size_t e) {
        StatsSlice slice{std::vector<std::vector<std::uint64_t>>(stats.size()),
                         std::vector<std::uint64_t>(stats.size(), 0),
                         std::vector<std::vector<std::uint32_t>>(stats.size())};
        integrate(b, e, k, constAccel, fused ? &*fused : nullptr, slice);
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

    advancePhases();
    refreshDiagnostics();
}

// ---------------------------------------------------------------------------------------------
// World

World::World(SceneDef def, WorldOptions opts)
{
    validate(def);
    m_impl = std::make_unique<Impl>(std::move(def));
    m_impl->pool = std::make_unique<ThreadPool>(std::max(1, opts.threads));
    m_impl->fusedKernels = opts.fusedKernels;
    m_impl->targets = std::move(opts.targets);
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
    const bool consistent = q.consistent();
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
    for (const std::span<const float> v : {m.p.x(), m.p.y(), m.p.z(), m.p.vx(), m.p.vy(), m.p.vz(), m.p.r(), m.p.g(),
                                           m.p.b(), m.p.a(), std::span<const float>(m.p.sizes),
                                           std::span<const float>(m.p.age)})
        h = hashWords(h, v.data(), v.size_bytes());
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
