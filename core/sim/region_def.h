#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>

namespace ks::sim {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d; ///< RGBA, each in [0, 1]

/// Step value meaning "never ends" in time windows.
inline constexpr std::int64_t kForever = std::numeric_limits<std::int64_t>::max();

enum class RegionKind {
    Everywhere, ///< no region: the whole space
    Sphere,     ///< |p - center| <= radius (a disk when used in the z = 0 plane)
    Box,        ///< |p - center| <= halfExtents per axis
};

/// A region of influence (forces) or of selection (keyframes), in scene units.
struct RegionDef
{
    RegionKind kind = RegionKind::Everywhere;
    Vec3 center{0.0, 0.0, 0.0};
    double radius = 1.0;                ///< Sphere
    Vec3 halfExtents{1.0, 1.0, 1.0};    ///< Box
    bool invert = false;                ///< true: everything outside the region

    bool operator==(const RegionDef&) const = default;
};

/// True when p lies in the region (closed).
inline bool contains(const RegionDef& region, double px, double py, double pz)
{
    bool inside = true;
    switch (region.kind) {
    case RegionKind::Everywhere:
        return true;
    case RegionKind::Sphere: {
        const double dx = px - region.center.x(), dy = py - region.center.y(), dz = pz - region.center.z();
        inside = dx * dx + dy * dy + dz * dz <= region.radius * region.radius;
        break;
    }
    case RegionKind::Box:
        inside = std::abs(px - region.center.x()) <= region.halfExtents.x()
            && std::abs(py - region.center.y()) <= region.halfExtents.y()
            && std::abs(pz - region.center.z()) <= region.halfExtents.z();
        break;
    }
    return inside != region.invert;
}

} // namespace ks::sim
