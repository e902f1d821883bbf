#pragma once

// CGAL's own view of a geometry::Mesh, for tests that measure samples and particles against the
// mesh without the sampler's code: an AABB tree for distances, Side_of_triangle_mesh for inside.

#include "geometry/mesh.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace ks::testing {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SM = CGAL::Surface_mesh<K::Point_3>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<SM>>>;

inline SM toSurfaceMesh(const geometry::Mesh& m)
{
    SM sm;
    for (const auto& v : m.vertices)
        sm.add_vertex(K::Point_3(v.x(), v.y(), v.z()));
    for (const auto& t : m.triangles)
        sm.add_face(SM::Vertex_index(t[0]), SM::Vertex_index(t[1]), SM::Vertex_index(t[2]));
    return sm;
}

} // namespace ks::testing
