#pragma once

// Small closed meshes for tests of volumes: an axis-aligned cube and an octahedron, triangulated,
// outward-facing, `closed` set.

#include "geometry/mesh.h"

namespace ks::testing {

/// The cube |p - c| <= h per axis as 12 triangles.
inline geometry::Mesh cubeMesh(const geometry::Point3& c, double h)
{
    geometry::Mesh m;
    for (int i = 0; i < 8; ++i)
        m.vertices.push_back(c + h * geometry::Point3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    // Each face's corners counter-clockwise seen from outside.
    const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        m.triangles.push_back({q[0], q[1], q[2]});
        m.triangles.push_back({q[0], q[2], q[3]});
    }
    m.closed = true;
    return m;
}

/// The octahedron |x - cx| + |y - cy| + |z - cz| <= r as 8 triangles.
inline geometry::Mesh octahedronMesh(const geometry::Point3& c, double r)
{
    geometry::Mesh m;
    m.vertices = {c + geometry::Point3(r, 0, 0), c + geometry::Point3(-r, 0, 0), c + geometry::Point3(0, r, 0),
                  c + geometry::Point3(0, -r, 0), c + geometry::Point3(0, 0, r), c + geometry::Point3(0, 0, -r)};
    m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    m.closed = true;
    return m;
}

} // namespace ks::testing
