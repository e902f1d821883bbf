#pragma once

#include "geometry/mesh.h"

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace ks::geometry {

enum class MeshFill
{
    Surface, ///< on the triangles, evenly by area
    Volume,  ///< inside the closed mesh
};

/// Points on or inside a mesh with the colour the mesh has there.
struct MeshSamples
{
    std::vector<Point3> points;
    std::vector<std::array<double, 4>> colors; ///< one per point, or empty for an uncoloured mesh
};

/// A mesh prepared for sampling (area table, CGAL AABB tree for inside tests). Construction does
/// the expensive part once; sample() is const and thread-safe.
class MeshSampler
{
public:
    /// Throws ShapeError for a mesh without triangles or, for Volume, a mesh that is not closed.
    MeshSampler(const Mesh& mesh, MeshFill fill);
    ~MeshSampler();
    MeshSampler(MeshSampler&&) noexcept;
    MeshSampler& operator=(MeshSampler&&) noexcept;

    /// Exactly `count` blue-noise points, a pure function of (mesh, fill, count, seed) for any
    /// thread count: 4 * count uniform candidates (triangles picked by area and barycentric
    /// sampling; or points of the bounding box kept when CGAL::Side_of_triangle_mesh says inside),
    /// thinned by weighted sample elimination (Yuksel 2015) over a 3D grid to `count`. Colours are
    /// the barycentric interpolation of the vertex colours (volume: at the nearest surface point).
    /// Throws ShapeError when a volume fill finds too few inside points (a mesh enclosing almost
    /// none of its bounding box; check() refuses those, so this stays a safeguard).
    MeshSamples sample(std::size_t count, std::uint64_t seed) const;

    /// Throws the ShapeError construction or sample() would throw for every count, from the
    /// triangles alone (no search tree): no triangles, no area or an area or volume too large to
    /// compute, an open mesh for Volume, or a volume fill of less than kMinVolumeFraction of the
    /// bounding box. What validation calls, so that a target that cannot be sampled is refused
    /// before frame 0 (issue 29).
    static void check(const Mesh& mesh, MeshFill fill);

    /// A volume fill draws points in the bounding box and keeps those inside: the mesh must enclose
    /// at least this share of its box (draws cost about 1 / share a kept point).
    static constexpr double kMinVolumeFraction = 0.005;

    /// Surface area (Surface) or enclosed volume estimate from the triangles (Volume).
    double measure() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace ks::geometry
