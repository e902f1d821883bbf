#include "geometry/mesh_sampling.h"

#include "geometry/parallel_for.h"
#include "geometry/shape_error.h"

#include <Eigen/Geometry>

#include "base/interrupt.h"
#include "base/rng.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <queue>

namespace ks::geometry {
namespace {

constexpr std::size_t kParallelGrain = 1024; // items per thread at least

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CPoint = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<CPoint>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Color = std::array<double, 4>;

constexpr std::size_t kOversampling = 4;

/// Weighted sample elimination (Yuksel 2015, "Sample Elimination for Generating Poisson Disk
/// Sample Sets"): removes the candidate with the largest crowding weight until `count` are left.
/// `dims` is 2 for points on a surface of measure `measure`, 3 for a volume.
std::vector<std::size_t> eliminate(const std::vector<Point3>& pts, std::size_t count, double measure, int dims)
{
    const std::size_t m = pts.size();
    std::vector<std::size_t> keep(m);
    std::iota(keep.begin(), keep.end(), std::size_t(0));
    if (count >= m)
        return keep;
    const double n = static_cast<double>(count);
    const double rMax = dims == 2 ? std::sqrt(measure / (2.0 * std::sqrt(3.0) * n))
                                  : std::cbrt(measure / (4.0 * std::sqrt(2.0) * n));
    const double rMin = rMax * (1.0 - std::pow(n / static_cast<double>(m), 1.5)) * 0.65;
    const double reach = 2.0 * rMax;

    Point3 lo = pts.front(), hi = lo;
    for (const Point3& p : pts) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    double cell = std::max(reach, 1e-300);
    const Point3 ext = (hi - lo).cwiseMax(Point3::Constant(1e-300));
    auto dimsOf = [&](double c) {
        return std::array<long, 3>{std::min(static_cast<long>(ext.x() / c) + 1, 1L << 20),
                                   std::min(static_cast<long>(ext.y() / c) + 1, 1L << 20),
                                   std::min(static_cast<long>(ext.z() / c) + 1, 1L << 20)};
    };
    auto g = dimsOf(cell);
    constexpr double kMaxCells = double(1 << 24);
    if (double(g[0]) * double(g[1]) * double(g[2]) > kMaxCells) {
        cell *= std::cbrt(double(g[0]) * double(g[1]) * double(g[2]) / kMaxCells) * 1.01;
        g = dimsOf(cell);
    }
    auto cellOf = [&](const Point3& p) {
        std::array<long, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[static_cast<std::size_t>(a)] =
                std::clamp(static_cast<long>((p[a] - lo[a]) / cell), 0L, g[static_cast<std::size_t>(a)] - 1);
        return c;
    };
    auto flat = [&](const std::array<long, 3>& c) { return static_cast<std::size_t>((c[2] * g[1] + c[1]) * g[0] + c[0]); };
    std::vector<std::uint32_t> start(static_cast<std::size_t>(g[0] * g[1] * g[2]) + 1, 0), items(m);
    for (const Point3& p : pts)
        ++start[flat(cellOf(p)) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < m; ++i)
            items[fill[flat(cellOf(pts[i]))]++] = static_cast<std::uint32_t>(i);
    }

    // Neighbour lists with their weights, in parallel over points, then joined in index order.
    auto weightOf = [&](double d) { return std::pow(1.0 - std::max(d, 2.0 * rMin) / reach, 8.0); };
    std::vector<std::vector<std::pair<std::uint32_t, float>>> near(m);
    parallelFor(m, kParallelGrain, [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i) {
            if ((i & 4095) == 0 && base::interruptRequested())
                return;
            const auto c = cellOf(pts[i]);
            for (long z = std::max(0L, c[2] - 1); z <= std::min(g[2] - 1, c[2] + 1); ++z)
                for (long y = std::max(0L, c[1] - 1); y <= std::min(g[1] - 1, c[1] + 1); ++y)
                    for (long x = std::max(0L, c[0] - 1); x <= std::min(g[0] - 1, c[0] + 1); ++x) {
                        const std::size_t ci = flat({x, y, z});
                        for (std::uint32_t k = start[ci]; k < start[ci + 1]; ++k) {
                            const std::uint32_t j = items[k];
                            if (j == i)
                                continue;
                            const double d = (pts[i] - pts[j]).norm();
                            if (d < reach)
                                near[i].emplace_back(j, static_cast<float>(weightOf(d)));
                        }
                    }
            std::sort(near[i].begin(), near[i].end());
        }
    });
    base::throwIfInterrupted();
    std::vector<double> weight(m, 0.0);
    for (std::size_t i = 0; i < m; ++i)
        for (const auto& [j, w] : near[i])
            weight[i] += w;

    // Largest weight first; ties by the smaller index. Stale heap entries are skipped.
    using Entry = std::pair<double, std::uint32_t>;
    auto less = [](const Entry& a, const Entry& b) { return a.first < b.first || (a.first == b.first && a.second > b.second); };
    std::priority_queue<Entry, std::vector<Entry>, decltype(less)> heap(less);
    for (std::size_t i = 0; i < m; ++i)
        heap.emplace(weight[i], static_cast<std::uint32_t>(i));
    std::vector<char> alive(m, 1);
    std::size_t left = m;
    for (std::size_t pops = 1; left > count; ++pops) {
        if ((pops & 65535) == 0)
            base::throwIfInterrupted();
        const auto [w, i] = heap.top();
        heap.pop();
        if (!alive[i] || w != weight[i])
            continue;
        alive[i] = 0;
        --left;
        for (const auto& [j, wij] : near[i]) {
            if (!alive[j])
                continue;
            weight[j] -= wij;
            heap.emplace(weight[j], j);
        }
    }
    keep.clear();
    for (std::size_t i = 0; i < m; ++i)
        if (alive[i])
            keep.push_back(i);
    return keep;
}

} // namespace

struct MeshSampler::Impl
{
    Mesh mesh;
    MeshFill fill = MeshFill::Surface;
    std::vector<double> cumulativeArea; // surface: triangle picked by area
    double area = 0.0;
    double volume = 0.0;
    SurfaceMesh sm;
    std::optional<Tree> tree; // volume: closest points (colours)
    std::optional<CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel>> side;

    Color colorAt(std::size_t tri, const Point3& p) const
    {
        const auto& t = mesh.triangles[tri];
        const Point3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const Point3 n = (b - a).cross(c - a);
        const double nn = std::max(n.squaredNorm(), 1e-300);
        const double wa = std::clamp((c - b).cross(p - b).dot(n) / nn, 0.0, 1.0);
        const double wb = std::clamp((a - c).cross(p - c).dot(n) / nn, 0.0, 1.0);
        const double wc = std::max(0.0, 1.0 - wa - wb);
        Color out{};
        for (std::size_t k = 0; k < 4; ++k)
            out[k] = wa * mesh.colors[t[0]][k] + wb * mesh.colors[t[1]][k] + wc * mesh.colors[t[2]][k];
        return out;
    }
};

namespace {

struct Measures
{
    double area = 0.0;
    double volume = 0.0;
};

Measures measureMesh(const Mesh& mesh, std::vector<double>* cumulativeArea)
{
    if (mesh.triangles.empty())
        throw ShapeError("mesh has no triangles");
    if (!mesh.colors.empty() && mesh.colors.size() != mesh.vertices.size())
        throw ShapeError("mesh has " + std::to_string(mesh.colors.size()) + " colours for " +
                         std::to_string(mesh.vertices.size()) + " vertices");
    Measures m;
    if (cumulativeArea)
        cumulativeArea->reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        for (const std::uint32_t v : t)
            if (v >= mesh.vertices.size())
                throw ShapeError("a mesh triangle names vertex " + std::to_string(v) + " of " +
                                 std::to_string(mesh.vertices.size()));
        const Point3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        m.area += 0.5 * (b - a).cross(c - a).norm();
        m.volume += a.dot(b.cross(c)) / 6.0;
        if (cumulativeArea)
            cumulativeArea->push_back(m.area);
    }
    m.volume = std::abs(m.volume);
    if (!(m.area > 0.0))
        throw ShapeError("mesh has no area");
    if (!std::isfinite(m.area) || !std::isfinite(m.volume))
        throw ShapeError("mesh is too large to measure (its area or volume overflows); scale it down");
    return m;
}

} // namespace

void MeshSampler::check(const Mesh& mesh, MeshFill fill)
{
    const Measures m = measureMesh(mesh, nullptr);
    if (fill == MeshFill::Surface)
        return;
    if (!mesh.closed)
        throw ShapeError("mesh is open (it has border edges), so it has no inside to fill; use the surface fill");
    const auto [lo, hi] = meshBounds(mesh);
    const Point3 ext = hi - lo;
    const double box = ext.x() * ext.y() * ext.z();
    if (!(m.volume >= kMinVolumeFraction * box) || !(box > 0.0))
        throw ShapeError("mesh encloses almost none of its bounding box (" +
                         std::to_string(box > 0.0 ? m.volume / box : 0.0) + " of it, at least " +
                         std::to_string(kMinVolumeFraction) + " is needed); cannot fill its volume, use the surface fill");
}

MeshSampler::MeshSampler(const Mesh& mesh, MeshFill fill) : m_impl(std::make_unique<Impl>())
{
    Impl& im = *m_impl;
    im.mesh = mesh;
    im.fill = fill;
    const Measures measures = measureMesh(mesh, &im.cumulativeArea);
    im.area = measures.area;
    im.volume = measures.volume;
    if (fill == MeshFill::Surface)
        return;
    check(mesh, fill);
    for (const Point3& v : mesh.vertices)
        im.sm.add_vertex(CPoint(v.x(), v.y(), v.z()));
    for (const auto& t : mesh.triangles)
        if (im.sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                           SurfaceMesh::Vertex_index(t[2])) == SurfaceMesh::null_face())
            throw ShapeError("mesh is not manifold (an edge has more than two triangles), so its inside is not defined");
    im.side.emplace(im.sm);
    if (!mesh.colors.empty()) {
        im.tree.emplace(faces(im.sm).first, faces(im.sm).second, im.sm);
        im.tree->accelerate_distance_queries();
        (void)im.tree->closest_point(CPoint(0, 0, 0)); // builds the search tree before threads share it
    }
}

MeshSampler::~MeshSampler() = default;
MeshSampler::MeshSampler(MeshSampler&&) noexcept = default;
MeshSampler& MeshSampler::operator=(MeshSampler&&) noexcept = default;

double MeshSampler::measure() const
{
    return m_impl->fill == MeshFill::Surface ? m_impl->area : m_impl->volume;
}

MeshSamples MeshSampler::sample(std::size_t count, std::uint64_t seed) const
{
    const Impl& im = *m_impl;
    MeshSamples out;
    if (count == 0)
        return out;
    const std::size_t m = count * kOversampling;
    const std::uint64_t stream = sim::randomStream(seed, 0, sim::RandomPurpose::MeshSampling);
    auto u = [stream](std::uint64_t i, std::uint64_t k) { return sim::uniformDouble(sim::randomAt(stream, i * 4 + k)); };
    std::vector<Point3> cand(m);
    std::vector<std::uint32_t> candTri; // surface: the triangle of each candidate
    if (im.fill == MeshFill::Surface) {
        candTri.resize(m);
        parallelFor(m, kParallelGrain, [&](std::size_t b, std::size_t e) {
            for (std::size_t i = b; i < e; ++i) {
                const double a = u(i, 0) * im.area;
                const auto it = std::upper_bound(im.cumulativeArea.begin(), im.cumulativeArea.end(), a);
                const std::size_t tri = std::min<std::size_t>(
                    static_cast<std::size_t>(it - im.cumulativeArea.begin()), im.mesh.triangles.size() - 1);
                const auto& t = im.mesh.triangles[tri];
                const double s = std::sqrt(u(i, 1)), r = u(i, 2);
                cand[i] = (1.0 - s) * im.mesh.vertices[t[0]] + s * (1.0 - r) * im.mesh.vertices[t[1]]
                    + s * r * im.mesh.vertices[t[2]];
                candTri[i] = static_cast<std::uint32_t>(tri);
            }
        });
    } else {
        const auto [lo, hi] = meshBounds(im.mesh);
        (void)(*im.side)(CPoint(lo.x(), lo.y(), lo.z())); // builds the tree before threads share it
        std::size_t found = 0;
        std::uint64_t next = 0;
        // check() saw at least kMinVolumeFraction inside: twice the draws that needs on average.
        const auto maxTries = static_cast<std::uint64_t>(2.0 * double(m) / kMinVolumeFraction) + 4096;
        while (found < m) {
            if (next >= maxTries)
                throw ShapeError("mesh encloses almost none of its bounding box; cannot fill its volume");
            const std::size_t batch = std::min<std::uint64_t>(maxTries - next, 2 * (m - found) + 1024);
            std::vector<Point3> trial(batch);
            std::vector<char> inside(batch, 0);
            parallelFor(batch, kParallelGrain, [&](std::size_t b, std::size_t e) {
                for (std::size_t k = b; k < e; ++k) {
                    if ((k & 4095) == 0 && base::interruptRequested())
                        return;
                    const std::uint64_t i = next + k;
                    const Point3 p(lo.x() + u(i, 0) * (hi.x() - lo.x()), lo.y() + u(i, 1) * (hi.y() - lo.y()),
                                   lo.z() + u(i, 2) * (hi.z() - lo.z()));
                    trial[k] = p;
                    inside[k] = (*im.side)(CPoint(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE;
                }
            });
            base::throwIfInterrupted();
            for (std::size_t k = 0; k < batch && found < m; ++k)
                if (inside[k])
                    cand[found++] = trial[k];
            next += batch;
        }
    }
    const std::vector<std::size_t> keep =
        eliminate(cand, count, measure(), im.fill == MeshFill::Surface ? 2 : 3);
    out.points.reserve(count);
    for (const std::size_t i : keep)
        out.points.push_back(cand[i]);
    if (im.mesh.colors.empty())
        return out;
    out.colors.resize(count);
    parallelFor(count, kParallelGrain, [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            const Point3& p = out.points[k];
            if (im.fill == MeshFill::Surface) {
                out.colors[k] = im.colorAt(candTri[keep[k]], p);
            } else {
                const auto [q, face] = im.tree->closest_point_and_primitive(CPoint(p.x(), p.y(), p.z()));
                out.colors[k] = im.colorAt(static_cast<std::size_t>(face.idx()), Point3(q.x(), q.y(), q.z()));
            }
        }
    });
    return out;
}

} // namespace ks::geometry
