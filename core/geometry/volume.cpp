#include "geometry/volume.h"

#include "base/rng.h"
#include "geometry/parallel_for.h"
#include "geometry/shape_error.h"

#include <Eigen/Geometry>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace ks::geometry {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<CPoint>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel, CGAL::Default, Tree>;

constexpr std::size_t kParallelGrain = 1024;

CPoint toCgal(const Point3& p)
{
    return {p.x(), p.y(), p.z()};
}

Point3 fromCgal(const CPoint& p)
{
    return {p.x(), p.y(), p.z()};
}

void checkPositive(const char* what, double v)
{
    if (!std::isfinite(v) || !(v > 0.0))
        throw ShapeError(std::string(what) + " must be a positive number");
}

} // namespace

struct Volume::Impl
{
    VolumeDef def;
    Point3 lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
    double volume = 0.0;
    SurfaceMesh sm;
    std::optional<Tree> tree; // Mesh: the one tree of both queries
    std::optional<Side> side;

    SurfacePoint nearestBox(const Point3& p) const
    {
        const Point3 q = p.cwiseMax(lo).cwiseMin(hi);
        const Point3 d = p - q;
        const double len = d.norm();
        if (len > 0.0)
            return {q, d / len, len};
        // Inside (or on the boundary): the nearest face.
        double best = std::numeric_limits<double>::infinity();
        SurfacePoint out;
        for (int a = 0; a < 3; ++a)
            for (const int sign : {-1, 1}) {
                const double face = sign < 0 ? lo[a] : hi[a];
                const double dist = sign < 0 ? p[a] - lo[a] : hi[a] - p[a];
                if (dist < best) {
                    best = dist;
                    out.point = p;
                    out.point[a] = face;
                    out.normal = Point3::Zero();
                    out.normal[a] = sign;
                    out.signedDistance = -dist;
                }
            }
        return out;
    }

    SurfacePoint nearestSphere(const Point3& p) const
    {
        const Point3 d = p - def.center;
        const double len = d.norm();
        const Point3 n = len > 0.0 ? Point3(d / len) : Point3(1.0, 0.0, 0.0);
        return {def.center + def.radius * n, n, len - def.radius};
    }

    bool meshContains(const Point3& p) const { return (*side)(toCgal(p)) == CGAL::ON_BOUNDED_SIDE; }

    SurfacePoint nearestMesh(const Point3& p) const
    {
        const auto [cq, face] = tree->closest_point_and_primitive(toCgal(p));
        const Point3 q = fromCgal(cq);
        const bool inside = meshContains(p);
        const Point3 d = p - q;
        const double len = d.norm();
        Point3 n;
        if (len > 1e-12 * std::max(1.0, (hi - lo).norm())) {
            n = inside ? Point3(-d / len) : Point3(d / len);
        } else {
            // On the surface: the face's normal, turned outward by asking the inside test.
            const auto h = halfedge(face, sm);
            const Point3 a = fromCgal(sm.point(source(h, sm))), b = fromCgal(sm.point(target(h, sm))),
                         c = fromCgal(sm.point(target(next(h, sm), sm)));
            n = (b - a).cross(c - a).normalized();
            if (meshContains(q + 1e-6 * (hi - lo).norm() * n))
                n = -n;
        }
        return {q, n, inside ? -len : len};
    }
};

Volume::Volume(const VolumeDef& def) : m_impl(std::make_unique<Impl>())
{
    Impl& im = *m_impl;
    im.def = def;
    switch (def.kind) {
    case VolumeKind::Box:
        for (int a = 0; a < 3; ++a) {
            if (!std::isfinite(def.center[a]))
                throw ShapeError("box centre must be finite");
            checkPositive("box half size", def.halfExtents[a]);
        }
        im.lo = def.center - def.halfExtents;
        im.hi = def.center + def.halfExtents;
        im.volume = 8.0 * def.halfExtents.prod();
        return;
    case VolumeKind::Sphere:
        if (!def.center.allFinite())
            throw ShapeError("sphere centre must be finite");
        checkPositive("sphere radius", def.radius);
        im.lo = def.center - Point3::Constant(def.radius);
        im.hi = def.center + Point3::Constant(def.radius);
        im.volume = 4.0 / 3.0 * std::numbers::pi * def.radius * def.radius * def.radius;
        return;
    case VolumeKind::Mesh:
        break;
    }
    const Mesh& mesh = def.mesh;
    if (mesh.triangles.empty())
        throw ShapeError("mesh has no triangles");
    if (!mesh.closed)
        throw ShapeError("mesh is open (it has border edges), so it has no inside");
    for (const Point3& v : mesh.vertices) {
        if (!v.allFinite())
            throw ShapeError("mesh has a non-finite vertex");
        im.sm.add_vertex(toCgal(v));
    }
    for (const auto& t : mesh.triangles) {
        for (const std::uint32_t v : t)
            if (v >= mesh.vertices.size())
                throw ShapeError("a mesh triangle names vertex " + std::to_string(v) + " of " +
                                 std::to_string(mesh.vertices.size()));
        if (im.sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                           SurfaceMesh::Vertex_index(t[2])) == SurfaceMesh::null_face())
            throw ShapeError("mesh is not manifold (an edge has more than two triangles), so its inside is not defined");
        const Point3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        im.volume += a.dot(b.cross(c)) / 6.0;
    }
    if (!CGAL::is_closed(im.sm))
        throw ShapeError("mesh is open (it has border edges), so it has no inside");
    im.volume = std::abs(im.volume);
    const auto [lo, hi] = meshBounds(mesh);
    im.lo = lo;
    im.hi = hi;
    im.tree.emplace(faces(im.sm).first, faces(im.sm).second, im.sm);
    im.tree->accelerate_distance_queries();
    im.side.emplace(*im.tree);
    // Both lazily built search structures are built here, before threads share them.
    (void)im.tree->closest_point(toCgal(lo));
    (void)(*im.side)(toCgal(lo));
}

Volume::~Volume() = default;
Volume::Volume(Volume&&) noexcept = default;
Volume& Volume::operator=(Volume&&) noexcept = default;

bool Volume::contains(const Point3& p) const
{
    const Impl& im = *m_impl;
    switch (im.def.kind) {
    case VolumeKind::Box:
        return (p.array() > im.lo.array()).all() && (p.array() < im.hi.array()).all();
    case VolumeKind::Sphere:
        return (p - im.def.center).squaredNorm() < im.def.radius * im.def.radius;
    case VolumeKind::Mesh:
        return (p.array() > im.lo.array()).all() && (p.array() < im.hi.array()).all() && im.meshContains(p);
    }
    return false;
}

SurfacePoint Volume::nearest(const Point3& p) const
{
    const Impl& im = *m_impl;
    switch (im.def.kind) {
    case VolumeKind::Box:
        return im.nearestBox(p);
    case VolumeKind::Sphere:
        return im.nearestSphere(p);
    case VolumeKind::Mesh:
        break;
    }
    return im.nearestMesh(p);
}

std::array<Point3, 2> Volume::bounds() const
{
    return {m_impl->lo, m_impl->hi};
}

double Volume::measure() const
{
    return m_impl->volume;
}

std::vector<Point3> Volume::sample(std::size_t count, std::uint64_t seed) const
{
    const Impl& im = *m_impl;
    std::vector<Point3> out(count);
    const std::uint64_t stream = sim::randomStream(seed, 0, sim::RandomPurpose::ShapeSampling);
    auto u = [stream](std::uint64_t i, std::uint64_t k) { return sim::uniformDouble(sim::randomAt(stream, i * 4 + k)); };
    auto inBounds = [&](std::uint64_t i) {
        return Point3(im.lo.x() + u(i, 0) * (im.hi.x() - im.lo.x()), im.lo.y() + u(i, 1) * (im.hi.y() - im.lo.y()),
                      im.lo.z() + u(i, 2) * (im.hi.z() - im.lo.z()));
    };
    switch (im.def.kind) {
    case VolumeKind::Box:
        for (std::size_t i = 0; i < count; ++i)
            out[i] = inBounds(i);
        return out;
    case VolumeKind::Sphere:
        for (std::size_t i = 0; i < count; ++i) {
            const double r = im.def.radius * std::cbrt(u(i, 0));
            const double cz = 2.0 * u(i, 1) - 1.0, phi = 2.0 * std::numbers::pi * u(i, 2);
            const double s = std::sqrt(std::max(0.0, 1.0 - cz * cz));
            out[i] = im.def.center + r * Point3(s * std::cos(phi), s * std::sin(phi), cz);
        }
        return out;
    case VolumeKind::Mesh:
        break;
    }
    std::size_t found = 0;
    std::uint64_t next = 0;
    const std::uint64_t maxTries = std::uint64_t(count) * 200 + 1024;
    while (found < count) {
        if (next >= maxTries)
            throw ShapeError("mesh encloses almost none of its bounding box; cannot fill its volume");
        const std::size_t batch = std::min<std::uint64_t>(maxTries - next, 2 * (count - found) + 1024);
        std::vector<Point3> trial(batch);
        std::vector<char> inside(batch, 0);
        parallelFor(batch, kParallelGrain, [&](std::size_t b, std::size_t e) {
            for (std::size_t k = b; k < e; ++k) {
                trial[k] = inBounds(next + k);
                inside[k] = im.meshContains(trial[k]);
            }
        });
        for (std::size_t k = 0; k < batch && found < count; ++k)
            if (inside[k])
                out[found++] = trial[k];
        next += batch;
    }
    return out;
}

} // namespace ks::geometry
