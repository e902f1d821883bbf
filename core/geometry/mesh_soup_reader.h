#pragma once

// Private to keyswarm_geometry: the polygon soups readMesh repairs and triangulates.

#include "geometry/mesh.h"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ks::geometry {

/// Points, polygons (indices into points, in file order) and per-point colours (or none) as a
/// mesh file holds them.
struct MeshSoup
{
    std::vector<Point3> points;
    std::vector<std::vector<std::size_t>> polygons;
    std::vector<std::array<double, 4>> colors;
};

/// Reads an OBJ, PLY (ASCII or binary), STL (ASCII or binary) or OFF soup. Bounded by the work it
/// causes, not only by the file's size: every count a header or a face gives (vertices, faces,
/// corners of a face, items of a PLY list) is checked against the bytes that remain and the limits
/// (kMaxMeshVertices, kMaxMeshTriangles) before anything is allocated for it, negative counts are
/// refused, and the triangles the faces will make are counted while reading, so reading stops at
/// the limit. Faces with fewer than three corners are dropped as they are read. OBJ may start
/// with a UTF-8 byte-order mark and separate with tabs. Throws ShapeError with a one-line message.
MeshSoup readMeshSoup(std::string_view bytes, const std::string& format);

} // namespace ks::geometry
