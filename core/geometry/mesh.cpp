#include "geometry/mesh.h"

#include "geometry/mesh_soup_reader.h"
#include "geometry/shape_error.h"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <map>

namespace ks::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<CPoint>;
using Polygon = std::vector<std::size_t>;
using Color = std::array<double, 4>;

struct Soup
{
    std::vector<CPoint> points;
    std::vector<Polygon> polygons;
    std::vector<Color> colors; // per point, or empty
};

std::string lower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return out;
}

Soup readSoup(std::string_view bytes, const std::string& format)
{
    MeshSoup read = readMeshSoup(bytes, format);
    Soup soup;
    soup.points.reserve(read.points.size());
    for (const Point3& p : read.points)
        soup.points.emplace_back(p.x(), p.y(), p.z());
    read.points = {};
    soup.polygons = std::move(read.polygons);
    soup.colors = std::move(read.colors);
    if (!soup.colors.empty() && soup.colors.size() != soup.points.size())
        soup.colors.clear();
    return soup;
}

/// Refuses, before CGAL triangulates, the faces whose triangulation is not bounded: a face of more
/// than four corners that does not project to a simple polygon along its normal goes to CGAL's hole
/// filling (cubic in its corners: 10k corners take about a minute). The test is CGAL's own (a
/// constrained Delaunay triangulation of the outline in the plane of compute_face_normal that
/// needs no new vertex).
void checkUnflatFaces(const SurfaceMesh& sm)
{
    namespace PMP = CGAL::Polygon_mesh_processing;
    using PTraits = CGAL::Projection_traits_3<Kernel>;
    using Cdt = CGAL::Constrained_Delaunay_triangulation_2<PTraits, CGAL::Default, CGAL::Exact_intersections_tag>;
    std::size_t total = 0;
    std::size_t index = 0;
    for (const auto f : sm.faces()) {
        ++index;
        const std::size_t corners = CGAL::halfedges_around_face(sm.halfedge(f), sm).size();
        if (corners <= 4)
            continue;
        const Kernel::Vector_3 normal = PMP::compute_face_normal(f, sm);
        if (normal == Kernel::Vector_3(0, 0, 0))
            continue; // triangulate_faces refuses it at once
        Cdt cdt{PTraits(normal)};
        Cdt::Vertex_handle first, previous;
        for (const auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm)) {
            const Cdt::Vertex_handle v = cdt.insert(sm.point(sm.target(h)));
            if (first == Cdt::Vertex_handle())
                first = v;
            if (previous != Cdt::Vertex_handle() && previous != v)
                cdt.insert_constraint(previous, v);
            previous = v;
        }
        cdt.insert_constraint(previous, first);
        if (cdt.dimension() == 2 && cdt.number_of_vertices() == corners)
            continue;
        total += corners;
        if (corners > kMaxUnflatFaceCorners || total > kMaxUnflatCornersTotal)
            throw ShapeError("mesh face " + std::to_string(index - 1) + " has " + std::to_string(corners) +
                             " corners and is not flat (its outline crosses itself seen along its normal); "
                             "such faces can have at most " + std::to_string(kMaxUnflatFaceCorners) +
                             " corners, " + std::to_string(kMaxUnflatCornersTotal) +
                             " all together: triangulate it before import");
    }
}

/// Merges exactly equal points (the first keeps its colour), drops repeated corners, faces with
/// fewer than three distinct corners and points no face uses, and refuses non-finite coordinates.
void mergeDuplicates(Soup& soup)
{
    std::map<std::array<double, 3>, std::size_t> seen;
    std::vector<std::size_t> remap(soup.points.size());
    std::vector<CPoint> points;
    std::vector<Color> colors;
    for (std::size_t i = 0; i < soup.points.size(); ++i) {
        const CPoint& p = soup.points[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
            throw ShapeError("mesh vertex " + std::to_string(i) + " is not finite");
        const auto [it, fresh] = seen.try_emplace({p.x(), p.y(), p.z()}, points.size());
        if (fresh) {
            points.push_back(p);
            if (!soup.colors.empty())
                colors.push_back(soup.colors[i]);
        }
        remap[i] = it->second;
    }
    std::vector<Polygon> polygons;
    for (const Polygon& poly : soup.polygons) {
        Polygon out;
        for (const std::size_t v : poly) {
            if (v >= remap.size())
                throw ShapeError("a mesh face names vertex " + std::to_string(v) + " of " +
                                 std::to_string(remap.size()));
            const std::size_t m = remap[v];
            if (out.empty() || out.back() != m)
                out.push_back(m);
        }
        while (out.size() > 1 && out.front() == out.back())
            out.pop_back();
        Polygon sorted = out;
        std::sort(sorted.begin(), sorted.end());
        if (out.size() >= 3 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end())
            polygons.push_back(std::move(out));
    }
    std::vector<std::size_t> used(points.size(), SIZE_MAX);
    soup.points.clear();
    soup.colors.clear();
    for (Polygon& poly : polygons)
        for (std::size_t& v : poly) {
            if (used[v] == SIZE_MAX) {
                used[v] = soup.points.size();
                soup.points.push_back(points[v]);
                if (!colors.empty())
                    soup.colors.push_back(colors[v]);
            }
            v = used[v];
        }
    soup.polygons = std::move(polygons);
}

/// Records the copies orient_polygon_soup makes of non-manifold vertices, so colours follow.
struct ColorVisitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
    std::vector<Color>* colors = nullptr;
    void duplicated_vertex(std::size_t original, std::size_t copy)
    {
        if (colors->empty())
            return;
        if (colors->size() <= copy)
            colors->resize(copy + 1);
        (*colors)[copy] = (*colors)[original];
    }
};

} // namespace

Mesh readMesh(std::string_view bytes, std::string_view formatName)
{
    namespace PMP = CGAL::Polygon_mesh_processing;
    const std::string format = lower(formatName);
    if (bytes.size() > kMaxMeshFileBytes)
        throw ShapeError("mesh is " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                         std::to_string(kMaxMeshFileBytes) + " bytes (" + std::to_string(kMaxMeshFileBytes >> 20) + " MB)");
    if (bytes.empty())
        throw ShapeError("mesh file is empty");
    Soup soup = readSoup(bytes, format);
    mergeDuplicates(soup);
    std::size_t triangleCount = 0;
    for (const Polygon& p : soup.polygons)
        triangleCount += p.size() - 2;
    if (triangleCount == 0)
        throw ShapeError("mesh has no faces");
    if (triangleCount > kMaxMeshTriangles)
        throw ShapeError("mesh has " + std::to_string(triangleCount) + " triangles, more than the limit of " +
                         std::to_string(kMaxMeshTriangles));

    ColorVisitor visitor;
    visitor.colors = &soup.colors;
    PMP::orient_polygon_soup(soup.points, soup.polygons, CGAL::parameters::visitor(visitor));
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(soup.points, soup.polygons, sm);
    checkUnflatFaces(sm);
    if (!CGAL::is_triangle_mesh(sm) && !PMP::triangulate_faces(sm))
        throw ShapeError("mesh has a face that cannot be triangulated");

    Mesh mesh;
    mesh.closed = CGAL::is_closed(sm);
    mesh.vertices.reserve(sm.number_of_vertices());
    for (const auto v : sm.vertices()) {
        const CPoint& p = sm.point(v);
        mesh.vertices.emplace_back(p.x(), p.y(), p.z());
        if (!soup.colors.empty())
            mesh.colors.push_back(soup.colors.at(static_cast<std::size_t>(v.idx())));
    }
    for (const auto f : sm.faces()) {
        std::array<std::uint32_t, 3> tri{};
        int k = 0;
        for (const auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
            tri[static_cast<std::size_t>(k++)] = static_cast<std::uint32_t>(v.idx());
        const Point3 e1 = mesh.vertices[tri[1]] - mesh.vertices[tri[0]];
        const Point3 e2 = mesh.vertices[tri[2]] - mesh.vertices[tri[0]];
        if (e1.cross(e2).norm() > 0.0)
            mesh.triangles.push_back(tri);
    }
    if (mesh.triangles.empty())
        throw ShapeError("mesh has no area (every triangle is degenerate)");
    return mesh;
}

Mesh readMeshFile(const std::string& path)
{
    const std::size_t dot = path.find_last_of('.');
    const std::string format = dot == std::string::npos ? std::string() : path.substr(dot + 1);
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    if (!in)
        throw ShapeError("cannot open the mesh file " + path);
    const auto size = static_cast<std::size_t>(in.tellg());
    if (size > kMaxMeshFileBytes)
        throw ShapeError("mesh file is " + std::to_string(size) + " bytes, more than the limit of " +
                         std::to_string(kMaxMeshFileBytes) + " bytes (" + std::to_string(kMaxMeshFileBytes >> 20) + " MB)");
    std::string bytes(size, '\0');
    in.seekg(0);
    if (!in.read(bytes.data(), static_cast<std::streamsize>(size)))
        throw ShapeError("cannot read the mesh file " + path);
    return readMesh(bytes, format);
}

std::array<Point3, 2> meshBounds(const Mesh& mesh)
{
    if (mesh.vertices.empty())
        return {Point3::Zero(), Point3::Zero()};
    Point3 lo = mesh.vertices.front(), hi = lo;
    for (const Point3& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    return {lo, hi};
}

} // namespace ks::geometry
