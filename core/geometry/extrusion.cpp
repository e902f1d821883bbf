#include "geometry/extrusion.h"

#include "geometry/cdt_domains.h"
#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>

namespace ks::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo
{
    int nesting = -1;
    bool inDomain() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: rings that touch make constraints meet at interior points; the walls are
// built from the triangulation's own boundary edges, so such split edges still close the mesh.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

} // namespace

Mesh extrude(const Shape& input, double depth)
{
    if (!(depth > 0.0) || !std::isfinite(depth))
        throw ShapeError("extrusion depth must be a positive number");
    const Shape shape = normalized(input);
    Cdt cdt;
    for (const auto& part : shape.parts) {
        auto insertRing = [&](const Ring& ring) {
            for (std::size_t i = 0, n = ring.points.size(); i < n; ++i) {
                const Point& a = ring.points[i];
                const Point& b = ring.points[(i + 1) % n];
                cdt.insert_constraint(Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y()));
            }
        };
        insertRing(part.outer);
        for (const auto& hole : part.holes)
            insertRing(hole);
    }
    markNestingDomains(cdt);

    Mesh mesh;
    const double h = 0.5 * depth;
    const auto n = static_cast<std::uint32_t>(cdt.number_of_vertices());
    mesh.vertices.resize(2 * std::size_t(n));
    std::uint32_t next = 0;
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v, ++next) {
        v->info() = next;
        mesh.vertices[next] = Point3(v->point().x(), v->point().y(), -h);
        mesh.vertices[next + n] = Point3(v->point().x(), v->point().y(), h);
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inDomain())
            continue;
        const std::uint32_t a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
        mesh.triangles.push_back({a + n, b + n, c + n}); // top cap, counter-clockwise seen from +z
        mesh.triangles.push_back({a, c, b});             // bottom cap, facing -z
        for (int i = 0; i < 3; ++i) {
            if (f->neighbor(i)->info().inDomain())
                continue;
            // The edge from ccw(i) to cw(i) runs counter-clockwise around f: the inside is on its
            // left, so (p, q, q + top) faces outward.
            const std::uint32_t p = f->vertex(Cdt::ccw(i))->info(), q = f->vertex(Cdt::cw(i))->info();
            mesh.triangles.push_back({p, q, q + n});
            mesh.triangles.push_back({p, q + n, p + n});
        }
    }
    if (mesh.triangles.empty())
        throw ShapeError("shape has zero area after triangulation");
    mesh.closed = true;
    return mesh;
}

} // namespace ks::geometry
