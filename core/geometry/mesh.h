#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ks::geometry {

using Point3 = Eigen::Vector3d;

/// A triangle mesh as plain arrays (no CGAL types): what import hands to sampling and the scene.
struct Mesh
{
    std::vector<Point3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    /// RGBA per vertex in [0, 1], or empty when the file carries no vertex colours.
    std::vector<std::array<double, 4>> colors;
    /// Every edge has two triangles (CGAL::is_closed): the mesh bounds a volume.
    bool closed = false;

    bool operator==(const Mesh&) const = default;
};

/// Limits of readMesh: bigger files or meshes are refused before (or while) they are read.
inline constexpr std::size_t kMaxMeshTriangles = 2'000'000;
inline constexpr std::size_t kMaxMeshFileBytes = 256u << 20;
/// Vertices a file may hold: three for every triangle (an STL's unshared corners).
inline constexpr std::size_t kMaxMeshVertices = 3 * kMaxMeshTriangles;
/// Corners of one face that does not flatten to a simple polygon (looked at along its normal), so
/// that it is triangulated by hole filling (CGAL::Polygon_mesh_processing::triangulate_hole_polyline),
/// whose time grows with the cube of the corners; every such face of a mesh together has at most
/// kMaxUnflatCornersTotal. Flat faces of any size are triangulated by a constrained Delaunay
/// triangulation of their outline (n log n).
inline constexpr std::size_t kMaxUnflatFaceCorners = 1000;
inline constexpr std::size_t kMaxUnflatCornersTotal = 10'000;

/// Reads an OBJ, PLY, STL or OFF mesh; `format` is the file extension (case-insensitive, without
/// the dot). Repairs what is safe: exactly duplicated points are merged, faces with fewer than
/// three distinct corners and zero-area triangles are dropped, polygons are triangulated, the
/// triangles are oriented consistently (a non-manifold vertex is split). Vertex colours come from
/// PLY red/green/blue properties and OBJ `v x y z r g b` lines (0-1 floats, or 0-255 when any
/// exceeds 1), as the image importer takes its pixels (value / 255, no
/// transfer curve). Throws ShapeError with a one-line message for an unknown
/// format, unreadable or empty data, a mesh with no area, more than kMaxMeshTriangles triangles,
/// more than kMaxMeshVertices vertices, a face that does not flatten with more corners than
/// kMaxUnflatFaceCorners, or more than kMaxMeshFileBytes bytes. Every count in the file is checked
/// against the bytes that remain and these limits before anything is allocated for it
/// (mesh_soup_reader.h), so the refusal of a hostile file costs about what reading it would.
Mesh readMesh(std::string_view bytes, std::string_view format);

/// readMesh on a file's bytes, the format from its extension; ShapeError when it cannot be read.
Mesh readMeshFile(const std::string& path);

/// Axis-aligned bounds of the vertices; {0,0,0} twice for an empty mesh.
std::array<Point3, 2> meshBounds(const Mesh& mesh);

} // namespace ks::geometry
