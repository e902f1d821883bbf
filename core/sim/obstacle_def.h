#pragma once

#include "geometry/shape.h"
#include "sim/region_def.h"

#include <cstdint>
#include <string>

namespace ks::sim {

enum class ObstacleKind {
    Circle,  ///< a disk of `radius` around `center` in the xy plane
    Polygon, ///< `shape` (parts and holes) in the xy plane
};

/// A solid in the drawing plane, extruded along z (a prism): free particles bounce off it, and it
/// defines the plausibility viability test hc (paper §6.3: hc = 0 when a path enters it).
/// Keyframed particles in Travel are not pushed out (that would break the exact arrival); they
/// avoid obstacles through plausibility instead.
struct ObstacleDef
{
    std::uint32_t id = 0;
    std::string name;
    bool enabled = true;
    ObstacleKind kind = ObstacleKind::Circle;
    Vec3 center{0.0, 0.0, 0.0}; ///< Circle (z ignored)
    double radius = 0.1;        ///< Circle, > 0
    geometry::Shape shape;      ///< Polygon, scene units
    /// Fraction of the normal speed kept (reversed) on contact, in [0, 1].
    double restitution = 0.3;
    /// Fraction of the tangential speed removed on contact, in [0, 1].
    double friction = 0.1;

    bool operator==(const ObstacleDef&) const = default;
};

} // namespace ks::sim
