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
    /// none of its bounding box).
    MeshSamples sample(std::size_t count, std::uint64_t seed) const;

    /// Surface area (Surface) or enclosed volume estimate from the triangles (Volume).
    double measure() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace ks::geometry
