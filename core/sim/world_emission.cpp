// Emission (DESIGN §3): each particle is a pure function of (seed, source id, index within the
// source), and the count emitted by step k a function of k, so emission needs no state. Also the
// Snapshot targets' recording, which happens at the same point of the step.

#include "sim/world_impl.h"

#include "base/rng.h"

#include <algorithm>
#include <cmath>
#include <vector>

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
    for (const SourceAnimation& a : s.animations)
        if (a.param == SourceParam::Rate) {
            // A keyed rate: the particles of its integral over the steps [startStep, k + 1).
            const double n = std::floor(a.curve.integral(static_cast<double>(s.startStep), static_cast<double>(k + 1)) * h);
            return std::min<std::uint64_t>(total, static_cast<std::uint64_t>(std::max(n, 0.0)));
        }
    const double n = std::floor(s.rate * static_cast<double>(k - s.startStep + 1) * h);
    return std::min<std::uint64_t>(total, static_cast<std::uint64_t>(n));
}

float clamp01(double v)
{
    return static_cast<float>(std::clamp(v, 0.0, 1.0));
}

} // namespace

void World::Impl::emit(std::int64_t k)
{
    // Grow every array once, then fill the new particles in parallel: each is a pure function of
    // (seed, source id, index within the source), so the order of filling does not matter.
    struct Batch { const SourceDef* source; std::uint64_t from, to; std::size_t at; SourceLook look; };
    std::vector<Batch> batches;
    std::size_t n = p.size();
    for (const auto& s : def.sources) {
        const std::uint64_t from = k > 0 ? emittedBy(s, k - 1, h) : 0;
        const std::uint64_t to = emittedBy(s, k, h);
        if (to > from) {
            // What the particles born at step k start with: the keyed values at k (issue 25).
            SourceLook look{s.velocity, s.color, s.size, s.colorJitter, s.sizeJitter, s.velocityJitter, s.positionJitter};
            for (const SourceAnimation& a : s.animations) {
                const AnimationValue v = a.curve.evaluate(static_cast<double>(k));
                switch (a.param) {
                case SourceParam::Rate: break;
                case SourceParam::Velocity: look.velocity = Vec3(v[0], v[1], v[2]); break;
                case SourceParam::Color: look.color = Vec4(v[0], v[1], v[2], v[3]); break;
                case SourceParam::Size: look.size = std::max(v[0], 0.0); break;
                case SourceParam::ColorJitter: look.colorJitter = std::max(v[0], 0.0); break;
                case SourceParam::SizeJitter: look.sizeJitter = std::clamp(v[0], 0.0, 1.0); break;
                case SourceParam::VelocityJitter: look.velocityJitter = std::max(v[0], 0.0); break;
                case SourceParam::PositionJitter: look.positionJitter = std::max(v[0], 0.0); break;
                }
            }
            batches.push_back({&s, from, to, n, look});
            n += static_cast<std::size_t>(to - from);
        }
    }
    if (batches.empty())
        return;
    p.resize(n);
    drive.resize(n, 0);
    for (auto* v : {&rs, &tx, &ty, &tz})
        v->resize(n, 0.0f);
    for (auto* v : {&pathR, &pathDx, &pathDy, &pathDz})
        v->resize(n, 0.0f);
    if (!anchorOf.empty())
        anchorOf.resize(n);
    for (const Batch& b : batches)
        pool->parallelFor(static_cast<std::size_t>(b.to - b.from), 4096, [&](std::size_t lo, std::size_t hi) {
            for (std::size_t j = lo; j < hi; ++j)
                spawn(*b.source, b.look, b.from + j, b.at + j);
        });
}

void World::Impl::spawn(const SourceDef& s, const SourceLook& look, std::uint64_t j, std::size_t i)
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
    if (look.positionJitter > 0.0)
        for (int a = 0; a < 3; ++a)
            pos[a] += look.positionJitter * sym(RandomPurpose::SourcePosition, 1000 + static_cast<std::uint64_t>(a));
    Vec3 vel = look.velocity;
    if (look.velocityJitter > 0.0)
        for (int a = 0; a < 3; ++a)
            vel[a] += look.velocityJitter * sym(RandomPurpose::SourceVelocity, static_cast<std::uint64_t>(a));
    Vec4 col = s.shape == SourceShape::Points && !s.pointColors.empty() ? s.pointColors[j] : look.color;
    if (look.colorJitter > 0.0)
        for (int a = 0; a < 4; ++a)
            col[a] += look.colorJitter * sym(RandomPurpose::SourceAttribute, static_cast<std::uint64_t>(a));
    double size = look.size;
    if (look.sizeJitter > 0.0)
        size *= 1.0 + look.sizeJitter * sym(RandomPurpose::SourceAttribute, 4);

    p.x()[i] = static_cast<float>(pos.x());
    p.y()[i] = static_cast<float>(pos.y());
    p.z()[i] = static_cast<float>(pos.z());
    p.vx()[i] = static_cast<float>(vel.x());
    p.vy()[i] = static_cast<float>(vel.y());
    p.vz()[i] = static_cast<float>(vel.z());
    p.r()[i] = clamp01(col[0]);
    p.g()[i] = clamp01(col[1]);
    p.b()[i] = clamp01(col[2]);
    p.a()[i] = clamp01(col[3]);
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
            snaps.push_back({d.id, {p.x().begin(), p.x().end()}, {p.y().begin(), p.y().end()}, {p.z().begin(), p.z().end()}});
    }
}

} // namespace ks::sim
