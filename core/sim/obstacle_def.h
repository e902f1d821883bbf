#pragma once

#include "geometry/mesh.h"
#include "geometry/shape.h"
#include "sim/region_def.h"

#include <cstdint>
#include <string>

namespace ks::sim {

enum class ObstacleKind {
    Circle,  ///< a disk of `radius` around `center` in the xy plane, extruded along z
    Polygon, ///< `shape` (parts and holes) in the xy plane, extruded along z
    Sphere,  ///< a ball of `radius` around `center` (3D)
    Box,     ///< the axis-aligned box |p - center| <= halfExtents per axis (3D)
    Mesh,    ///< the inside of the closed triangle mesh `mesh` (3D)
};

/// A solid: a circle or polygon in the drawing plane extruded along z (a prism), or a sphere, box or
/// closed mesh in 3D. Free particles bounce off it along its surface normal, and it
/// defines the plausibility viability test hc (paper §6.3: hc = 0 when a path enters it).
/// Keyframed particles in Travel are not pushed out (that would break the exact arrival); they
/// avoid obstacles through plausibility instead.
struct ObstacleDef
{
    std::uint32_t id = 0;
    std::string name;
    bool enabled = true;
    ObstacleKind kind = ObstacleKind::Circle;
    Vec3 center{0.0, 0.0, 0.0}; ///< Circle (z ignored), Sphere, Box
    double radius = 0.1;        ///< Circle, Sphere, > 0
    Vec3 halfExtents{0.1, 0.1, 0.1}; ///< Box, each > 0
    geometry::Shape shape;      ///< Polygon, scene units
    geometry::Mesh mesh;        ///< Mesh, scene units, closed
    /// Fraction of the normal speed kept (reversed) on contact, in [0, 1].
    double restitution = 0.3;
    /// Fraction of the tangential speed removed on contact, in [0, 1].
    double friction = 0.1;

    bool operator==(const ObstacleDef&) const = default;
};

} // namespace ks::sim
