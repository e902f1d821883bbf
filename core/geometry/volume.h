#pragma once

#include "geometry/mesh.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ks::geometry {

enum class VolumeKind {
    Box,    ///< axis-aligned: |p - center| <= halfExtents per axis
    Sphere, ///< |p - center| <= radius
    Mesh,   ///< the inside of a closed triangle mesh
};

/// A solid in 3D, in scene units: what a density area or an obstacle fills.
struct VolumeDef
{
    VolumeKind kind = VolumeKind::Box;
    Point3 center{0.0, 0.0, 0.0};           ///< Box, Sphere
    Point3 halfExtents{0.5, 0.5, 0.5};      ///< Box, each > 0
    double radius = 0.5;                    ///< Sphere, > 0
    Mesh mesh;                              ///< Mesh: closed and manifold

    bool operator==(const VolumeDef&) const = default;
};

/// The point of a volume's boundary nearest to a query point.
struct SurfacePoint
{
    Point3 point{0.0, 0.0, 0.0};
    Point3 normal{1.0, 0.0, 0.0}; ///< outward, unit length
    double signedDistance = 0.0;  ///< from the query point to `point`, negative inside
};

/// A volume prepared for queries: for a mesh one CGAL AABB tree over its triangles, built once,
/// answers both the inside test (Side_of_triangle_mesh) and the nearest surface point. Every query
/// is const, thread-safe and a pure function of the volume and its arguments.
class Volume
{
public:
    /// Throws ShapeError for a non-finite or non-positive size, or a mesh that is empty, open or
    /// not manifold (its inside is not defined).
    explicit Volume(const VolumeDef& def);
    ~Volume();
    Volume(Volume&&) noexcept;
    Volume& operator=(Volume&&) noexcept;

    /// Strictly inside (points on the boundary are outside).
    bool contains(const Point3& p) const;
    /// The nearest boundary point with its outward normal and the signed distance to it.
    SurfacePoint nearest(const Point3& p) const;
    /// Axis-aligned bounds {lo, hi}.
    std::array<Point3, 2> bounds() const;
    /// The enclosed volume (a mesh's from its triangles).
    double measure() const;
    /// `count` points uniformly inside, a pure function of (volume, count, seed) for any thread
    /// count: point i is drawn from counters of (seed, i); a mesh keeps the points of its bounds
    /// that are inside, in counter order. Throws ShapeError when a mesh encloses almost none of its
    /// bounding box.
    std::vector<Point3> sample(std::size_t count, std::uint64_t seed) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace ks::geometry
