#pragma once

#include "sim/animation.h"
#include "sim/region_def.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ks::sim {

enum class SourceShape {
    Ball,      ///< uniform in a sphere of `radius` around `center` (the paper's "ball of smoke")
    Disk,      ///< uniform in a disk of `radius` in the z = 0 plane through `center`
    Rectangle, ///< uniform in the box `center` +- `halfExtents` (halfExtents.z = 0: a flat rectangle)
    Points,    ///< exactly the given `points` (shape fill, image pixels), one particle per point
};

enum class EmissionMode {
    AllAtStart, ///< all `count` particles exist at `startStep`
    Rate,       ///< `rate` particles per second from `startStep` until `count` have been emitted
};

/// A SourceDef parameter that can follow an animation (issue 25); the curve's times are steps.
enum class SourceParam {
    Rate,     ///< particles per second: the count emitted by step k is floor(h * its integral)
    Velocity, ///< components 0..2, at each particle's birth step
    Color,    ///< components 0..3, at each particle's birth step (a point's own colour wins)
    Size,     ///< component 0, at each particle's birth step
    ColorJitter,    ///< component 0 (>= 0), at each particle's birth step
    SizeJitter,     ///< component 0 (in [0, 1]), at each particle's birth step
    VelocityJitter, ///< component 0 (>= 0), at each particle's birth step
    PositionJitter, ///< component 0 (>= 0), at each particle's birth step
};

struct SourceAnimation
{
    SourceParam param = SourceParam::Rate;
    Animation curve;

    bool operator==(const SourceAnimation&) const = default;
};

/// Creates particles. Every particle gets group = the source id.
struct SourceDef
{
    std::uint32_t id = 0;
    std::string name;

    SourceShape shape = SourceShape::Ball;
    Vec3 center{0.0, 0.0, 0.0};
    double radius = 1.0;
    Vec3 halfExtents{1.0, 1.0, 0.0};
    std::vector<Vec3> points;      ///< Points: positions; the count is points.size()
    std::vector<Vec4> pointColors; ///< Points: optional, empty or one RGBA per point

    std::uint64_t count = 1000; ///< particles in total (ignored for Points)
    EmissionMode emission = EmissionMode::AllAtStart;
    double rate = 1000.0;        ///< Rate: particles per second
    std::int64_t startStep = 0;  ///< first step at which particles appear

    Vec4 color{1.0, 1.0, 1.0, 1.0}; ///< r, g, b, opacity (used when a point has no colour)
    double colorJitter = 0.0;       ///< +- per channel, uniform
    double size = 1.0;
    double sizeJitter = 0.0;        ///< +- fraction of size, uniform
    Vec3 velocity{0.0, 0.0, 0.0};   ///< initial velocity
    double velocityJitter = 0.0;    ///< +- per axis, uniform, scene units / s
    double positionJitter = 0.0;    ///< +- per axis, uniform, scene units
    std::vector<SourceAnimation> animations; ///< evaluated at the emission step (issue 25)

    bool operator==(const SourceDef&) const = default;
};

} // namespace ks::sim
