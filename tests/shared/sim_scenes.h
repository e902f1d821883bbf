#pragma once

// Scene builders shared by the sim tests and keyswarm_bench (STYLE §7: one place, like Box2D's
// shared/), so the benchmark measures exactly the scenes the tests check.

#include "base/rng.h"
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

/// An axis-aligned rectangle as a one-part shape.
inline geometry::Shape rectangleShape(double x0, double y0, double x1, double y1)
{
    geometry::Shape s;
    geometry::PolygonWithHoles part;
    part.outer.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    s.parts.push_back(part);
    return s;
}

/// A sim-level copy of resources/examples/howdy.keyswarm (reading the real file needs ks::core):
/// the same smoke ball, forces, grid, seed and keyframe timing (frames 55 -> 130 = steps 220 -> 520,
/// rMin 0.4, least-travel assignment); the text "Howdy" is stood in for by five letter-sized blocks
/// filling the same fit box [-1.55, 1.55] x [-0.75, 0.75]. `n` particles (the file has 12000).
inline sim::SceneDef howdyScene(std::uint64_t n = 12000)
{
    sim::SceneDef def;
    def.grid = {30, 4};
    def.seed = 2005;
    sim::SourceDef s;
    s.id = 1;
    s.name = "smoke ball";
    s.shape = sim::SourceShape::Ball;
    s.center = {0.0, -0.55, 0.0};
    s.radius = 0.3;
    s.count = n;
    s.color = {0.85, 0.88, 0.95, 0.12};
    s.colorJitter = 0.05;
    s.size = 0.024;
    s.sizeJitter = 0.3;
    s.velocity = {0.0, 0.15, 0.0};
    s.velocityJitter = 0.05;
    def.sources.push_back(s);

    sim::ForceDef turb;
    turb.id = 2;
    turb.name = "turbulence";
    turb.kind = sim::ForceKind::Turbulence;
    turb.strength = 1.2;
    turb.frequency = 2.0;
    turb.octaves = 3;
    turb.speed = 0.4;
    sim::ForceDef air;
    air.id = 3;
    air.name = "air drag";
    air.kind = sim::ForceKind::Drag;
    air.linear = 1.0;
    air.quadratic = 0.0;
    sim::ForceDef lift;
    lift.id = 4;
    lift.name = "buoyancy";
    lift.kind = sim::ForceKind::Buoyancy;
    lift.strength = 0.25;
    lift.direction = {0.0, 1.0, 0.0};
    lift.decay = 2.0;
    def.forces = {turb, air, lift};

    sim::KeyframeDef k;
    k.id = 6;
    k.name = "form Howdy";
    k.kind = sim::KeyframeKind::Position;
    k.activation = 220;
    k.arrival = 520;
    k.rMin = 0.4;
    k.target.kind = sim::TargetKind::Shape;
    for (int letter = 0; letter < 5; ++letter) {
        const double x0 = -1.47 + 0.6 * letter;
        k.target.shape.parts.push_back(rectangleShape(x0, -0.67, x0 + 0.5, 0.67).parts[0]);
    }
    k.target.sampling = geometry::SamplingMethod::UniformRandom;
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    k.hold.duration = 240;
    k.hold.stiffness = 60.0;
    k.hold.jitter = 0.02;
    def.keyframes = {k};
    return def;
}

} // namespace ks::testing
