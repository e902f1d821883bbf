#pragma once

// Scene builders shared by the sim tests and keyswarm_bench (STYLE §7: one place, like Box2D's
// shared/), so the benchmark measures exactly the scenes the tests check.

#include "sim/rng.h"
#include "sim/scene_def.h"

#include <cstdint>
#include <vector>

namespace ks::testing {

/// A ball of smoke of n particles at the origin (radius 1), grid 30 fps x 4 substeps.
inline sim::SceneDef ballScene(std::uint64_t n, std::uint64_t seed = 7)
{
    sim::SceneDef def;
    def.grid = {30, 4};
    def.seed = seed;
    sim::SourceDef s;
    s.id = 1;
    s.name = "ball";
    s.shape = sim::SourceShape::Ball;
    s.radius = 1.0;
    s.count = n;
    s.color = {0.8, 0.8, 0.9, 1.0};
    s.velocityJitter = 0.2;
    def.sources.push_back(s);
    return def;
}

inline sim::ForceDef gravity(std::uint32_t id, double g = 9.81)
{
    sim::ForceDef f;
    f.id = id;
    f.name = "gravity";
    f.kind = sim::ForceKind::Gravity;
    f.strength = g;
    f.direction = {0.0, -1.0, 0.0};
    return f;
}

inline sim::ForceDef wind(std::uint32_t id, sim::Vec3 push = {1.5, 0.0, 0.3})
{
    sim::ForceDef f;
    f.id = id;
    f.name = "wind";
    f.kind = sim::ForceKind::Wind;
    f.strength = 1.0;
    f.direction = push;
    return f;
}

inline sim::ForceDef drag(std::uint32_t id, double linear = 0.5)
{
    sim::ForceDef f;
    f.id = id;
    f.name = "drag";
    f.kind = sim::ForceKind::Drag;
    f.linear = linear;
    f.quadratic = 0.05;
    return f;
}

inline sim::ForceDef turbulence(std::uint32_t id, int octaves = 1, double amplitude = 4.0)
{
    sim::ForceDef f;
    f.id = id;
    f.name = "turbulence";
    f.kind = sim::ForceKind::Turbulence;
    f.strength = amplitude;
    f.frequency = 0.7;
    f.octaves = octaves;
    f.speed = 0.5;
    return f;
}

/// n points spread over a 6 x 3 x 0.5 box centred at (3, 2, 0): a stand-in for a sampled shape.
inline std::vector<sim::Vec3> targetCloud(std::uint64_t n, std::uint64_t seed = 99)
{
    std::vector<sim::Vec3> pts(n);
    for (std::uint64_t i = 0; i < n; ++i) {
        auto u = [&](std::uint64_t c) { return sim::uniformDouble(sim::randomBits(seed, i, sim::RandomPurpose::ShapeSampling, c)); };
        pts[i] = {3.0 + 6.0 * (u(0) - 0.5), 2.0 + 3.0 * (u(1) - 0.5), 0.5 * (u(2) - 0.5)};
    }
    return pts;
}

/// A position keyframe on every particle toward targetCloud(n), active on [activation, arrival].
inline sim::KeyframeDef pointsKeyframe(std::uint32_t id, std::uint64_t n, std::int64_t activation,
                                       std::int64_t arrival, double rMin = 0.2)
{
    sim::KeyframeDef k;
    k.id = id;
    k.name = "form";
    k.kind = sim::KeyframeKind::Position;
    k.activation = activation;
    k.arrival = arrival;
    k.rMin = rMin;
    k.target.kind = sim::TargetKind::Points;
    k.target.points = targetCloud(n);
    return k;
}

/// The benchmark scene (issue 2): n particles, gravity + drag + turbulence (`octaves`) and one
/// position keyframe on every particle that stays active for `activeSteps` steps.
inline sim::SceneDef benchScene(std::uint64_t n, int octaves = 1, std::int64_t activeSteps = 1'000'000)
{
    sim::SceneDef def = ballScene(n);
    def.forces = {gravity(1), drag(2), turbulence(3, octaves)};
    def.keyframes = {pointsKeyframe(1, n, 0, activeSteps)};
    return def;
}

} // namespace ks::testing
