#pragma once

#include "sim/animation.h"
#include "sim/region_def.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ks::sim {

enum class ForceKind {
    Gravity,    ///< a = strength * direction (direction need not be unit; default -y)
    Wind,       ///< a = strength * direction: a uniform push
    Drag,       ///< a = -(linear + quadratic |u|) u, u = v - `velocity` (the air); capped at u / h
    Turbulence, ///< a = strength * curl noise (3D, animated; frequency, octaves, speed)
    Vortex,     ///< swirl around the axis through `center`: a = strength (axis x d) / (|d|^2 + falloff^2)
    Attractor,  ///< a = strength d / (|d|^2 + falloff^2)^(1/2) toward `center`; strength < 0 repels
    Buoyancy,   ///< a = strength * direction / (1 + age / decay): hot smoke rises, then cools
};

/// A ForceDef parameter that can follow an animation (issue 25).
enum class ForceParam {
    Strength,  ///< component 0
    Direction, ///< components 0..2
    Falloff,   ///< component 0; the animation's values must stay > 0
    Frequency, ///< Turbulence, component 0 (>= 0): the wave vectors are rescaled at each step
    Speed,     ///< Turbulence, component 0 (>= 0): the noise phase follows its integral over time
    RegionCenter,      ///< components 0..2
    RegionRadius,      ///< component 0 (>= 0)
    RegionHalfExtents, ///< components 0..2 (>= 0)
};

/// One animated parameter: `curve`'s times are steps (the document's frames times substeps); the
/// engine evaluates it at each step k (the time of the step's start, as the turbulence's).
struct ForceAnimation
{
    ForceParam param = ForceParam::Strength;
    Animation curve;

    bool operator==(const ForceAnimation&) const = default;
};

/// One term of the paper's external force sum F_i (all forces are accelerations: particles have
/// unit mass). Active inside `region` and on steps [windowStart, windowEnd).
struct ForceDef
{
    std::uint32_t id = 0;
    std::string name;
    ForceKind kind = ForceKind::Gravity;
    bool enabled = true;

    double strength = 1.0;
    Vec3 direction{0.0, -1.0, 0.0}; ///< Gravity, Wind, Buoyancy (use +y for buoyancy)
    Vec3 center{0.0, 0.0, 0.0};     ///< Vortex, Attractor
    Vec3 axis{0.0, 0.0, 1.0};       ///< Vortex
    double falloff = 0.1;           ///< Vortex, Attractor: softening length, > 0
    double linear = 0.5;            ///< Drag: 1/s
    double quadratic = 0.0;         ///< Drag: 1/scene unit
    Vec3 velocity{0.0, 0.0, 0.0};   ///< Drag: velocity of the air
    double frequency = 1.0;         ///< Turbulence: spatial frequency of the first octave, 1/scene unit
    int octaves = 1;                ///< Turbulence: 1..8, each doubles frequency and halves amplitude
    double speed = 1.0;             ///< Turbulence: how fast the field evolves, 1/s
    std::uint64_t seed = 0;         ///< Turbulence: mixed with the scene seed
    double decay = 1.0;             ///< Buoyancy: seconds of age at which the lift halves, > 0

    RegionDef region;
    std::int64_t windowStart = 0;
    std::int64_t windowEnd = kForever;
    /// Parameters that change over time; the plain member is then unused by the step (each step
    /// evaluates the curve at k into a copy: World::Impl::forcesAt).
    std::vector<ForceAnimation> animations;

    bool operator==(const ForceDef&) const = default;
};

} // namespace ks::sim
