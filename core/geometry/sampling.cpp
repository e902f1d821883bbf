#include "geometry/sampling.h"

#include "base/interrupt.h"
#include "base/rng.h"
#include "geometry/cdt_domains.h"
#include "geometry/parallel_for.h"
#include "geometry/poisson_disk_fill.h"
#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ks::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo
{
    int nesting = -1;
    bool inDomain() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_2<Kernel>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: touching rings (allowed by validation) make constraints meet at interior
// points, which this tag resolves.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

double cross(const Point& a, const Point& b, const Point& c)
{
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

double segmentDistanceSq(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double len2 = ab.squaredNorm();
    double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return (a + t * ab - p).squaredNorm();
}

/// Uniform bucket grid over a set of boxes; cell lists hold item indices.
struct Grid
{
    Point origin{0, 0};
    double cell = 1.0;
    int nx = 1, ny = 1;
    std::vector<std::uint32_t> start; // CSR layout: items of cell c are items[start[c]..start[c+1])
    std::vector<std::uint32_t> items;

    int cx(double x) const
    {
        return std::clamp(static_cast<int>(std::floor((x - origin.x()) / cell)), 0, nx - 1);
    }
    int cy(double y) const
    {
        return std::clamp(static_cast<int>(std::floor((y - origin.y()) / cell)), 0, ny - 1);
    }

    /// About `targetCells` square cells over b; item i is listed in every cell its box touches.
    template <class BoxOf> void build(const Bounds& b, std::size_t count, double targetCells, BoxOf boxOf)
    {
        origin = b.min;
        const Point ext = (b.max - b.min).cwiseMax(Point(1e-300, 1e-300));
        const double cells = std::max(1.0, targetCells);
        cell = std::sqrt(ext.x() * ext.y() / cells);
        if (!(cell > 0.0))
            cell = std::max(ext.x(), ext.y());
        nx = std::clamp(static_cast<int>(std::ceil(ext.x() / cell)), 1, 4096);
        ny = std::clamp(static_cast<int>(std::ceil(ext.y() / cell)), 1, 4096);
        cell = std::max(ext.x() / nx, ext.y() / ny);
        std::vector<std::uint32_t> counts(static_cast<std::size_t>(nx) * ny + 1, 0);
        auto forCells = [&](std::size_t i, auto fn) {
            const Bounds bb = boxOf(i);
            for (int y = cy(bb.min.y()); y <= cy(bb.max.y()); ++y)
                for (int x = cx(bb.min.x()); x <= cx(bb.max.x()); ++x)
                    fn(static_cast<std::size_t>(y) * nx + x);
        };
        for (std::size_t i = 0; i < count; ++i)
            forCells(i, [&](std::size_t c) { ++counts[c + 1]; });
        std::partial_sum(counts.begin(), counts.end(), counts.begin());
        start = counts;
        items.resize(counts.back());
        std::vector<std::uint32_t> fill(counts.begin(), counts.end() - 1);
        for (std::size_t i = 0; i < count; ++i)
            forCells(i, [&](std::size_t c) { items[fill[c]++] = static_cast<std::uint32_t>(i); });
    }
};

} // namespace

struct ShapeSampler::Impl
{
    Shape shape;
    std::vector<std::array<Point, 3>> triangles;
    std::vector<double> cumulativeArea; // prefix sums of triangle areas, for picking by area
    double area = 0.0;
    Point centroid{0, 0};
    Bounds bounds;
    Grid triangleGrid;
    std::vector<std::array<Point, 2>> edges;
    Grid edgeGrid;

    bool contains(const Point& p) const
    {
        if (p.x() < bounds.min.x() || p.x() > bounds.max.x() || p.y() < bounds.min.y() ||
            p.y() > bounds.max.y())
            return false;
        const std::size_t c =
            static_cast<std::size_t>(triangleGrid.cy(p.y())) * triangleGrid.nx + triangleGrid.cx(p.x());
        for (std::uint32_t k = triangleGrid.start[c]; k < triangleGrid.start[c + 1]; ++k) {
            const auto& t = triangles[triangleGrid.items[k]];
            if (cross(t[0], t[1], p) >= 0.0 && cross(t[1], t[2], p) >= 0.0 && cross(t[2], t[0], p) >= 0.0)
                return true;
        }
        return false;
    }

    Point uniformPoint(std::uint64_t seed, std::uint64_t id) const
    {
        // Counters 0..2 of randomBits(seed, id, ShapeSampling, .), the stream hashed once.
        const std::uint64_t stream = sim::randomStream(seed, id, sim::RandomPurpose::ShapeSampling);
        const double pick = sim::uniformDouble(sim::randomAt(stream, 0)) * area;
        auto it = std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), pick);
        const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(it - cumulativeArea.begin()),
                                                    triangles.size() - 1);
        // Uniform in a triangle: p = (1 - sqrt(r1)) A + sqrt(r1) (1 - r2) B + sqrt(r1) r2 C.
        const double r1 = std::sqrt(sim::uniformDouble(sim::randomAt(stream, 1)));
        const double r2 = sim::uniformDouble(sim::randomAt(stream, 2));
        const auto& tri = triangles[t];
        return (1.0 - r1) * tri[0] + r1 * (1.0 - r2) * tri[1] + r1 * r2 * tri[2];
    }

    std::vector<Point> blueNoise(std::size_t count, std::uint64_t seed) const;
};

ShapeSampler::ShapeSampler(const Shape& input) : m_impl(std::make_unique<Impl>())
{
    Impl& d = *m_impl;
    d.shape = normalized(input);
    d.bounds = bounds(d.shape);

    Cdt cdt;
    for (const auto& part : d.shape.parts) {
        auto insertRing = [&](const Ring& ring) {
            for (std::size_t i = 0, n = ring.points.size(); i < n; ++i) {
                const Point& a = ring.points[i];
                const Point& b = ring.points[(i + 1) % n];
                cdt.insert_constraint(Kernel::Point_2(a.x(), a.y()), Kernel::Point_2(b.x(), b.y()));
                d.edges.push_back({a, b});
            }
        };
        insertRing(part.outer);
        for (const auto& hole : part.holes)
            insertRing(hole);
    }
    markNestingDomains(cdt);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (!f->info().inDomain())
            continue;
        std::array<Point, 3> t;
        for (int i = 0; i < 3; ++i)
            t[static_cast<std::size_t>(i)] = Point(f->vertex(i)->point().x(), f->vertex(i)->point().y());
        const double a = 0.5 * cross(t[0], t[1], t[2]);
        if (!(a > 0.0))
            continue;
        d.triangles.push_back(t);
        d.area += a;
        d.cumulativeArea.push_back(d.area);
        d.centroid += a * (t[0] + t[1] + t[2]) / 3.0;
    }
    if (d.triangles.empty() || !(d.area > 0.0))
        throw ShapeError("shape has zero area after triangulation");
    d.centroid /= d.area;

    // Fine grids: long thin glyph triangles cover many cells, and the Poisson-disk fill asks
    // contains() ~30 times per point, so few triangles per cell matter more than memory.
    const double fine = std::max(4096.0, 4.0 * static_cast<double>(d.triangles.size() + d.edges.size()));
    d.triangleGrid.build(d.bounds, d.triangles.size(), fine, [&](std::size_t i) {
        const auto& t = d.triangles[i];
        return Bounds{t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2]), false};
    });
    d.edgeGrid.build(d.bounds, d.edges.size(), fine, [&](std::size_t i) {
        const auto& e = d.edges[i];
        return Bounds{e[0].cwiseMin(e[1]), e[0].cwiseMax(e[1]), false};
    });
}

ShapeSampler::~ShapeSampler() = default;
ShapeSampler::ShapeSampler(ShapeSampler&&) noexcept = default;
ShapeSampler& ShapeSampler::operator=(ShapeSampler&&) noexcept = default;

bool ShapeSampler::contains(const Point& p) const
{
    return m_impl->contains(p);
}
double ShapeSampler::area() const
{
    return m_impl->area;
}
Point ShapeSampler::centroid() const
{
    return m_impl->centroid;
}
const std::vector<std::array<Point, 3>>& ShapeSampler::triangles() const
{
    return m_impl->triangles;
}
const Shape& ShapeSampler::shape() const
{
    return m_impl->shape;
}

double ShapeSampler::blueNoiseRadius(std::size_t count) const
{
    return std::sqrt(kBlueNoiseDensity * m_impl->area / static_cast<double>(std::max<std::size_t>(count, 1)));
}

double ShapeSampler::distanceToBoundary(const Point& p) const
{
    const Impl& d = *m_impl;
    const Grid& g = d.edgeGrid;
    // Search rings of grid cells outwards; stop once the ring is farther than the best edge found.
    const int px = static_cast<int>(std::floor((p.x() - g.origin.x()) / g.cell));
    const int py = static_cast<int>(std::floor((p.y() - g.origin.y()) / g.cell));
    double best = std::numeric_limits<double>::infinity();
    const int maxRing = std::max({std::abs(px), std::abs(px - g.nx), std::abs(py), std::abs(py - g.ny)}) + 1;
    for (int r = 0; r <= maxRing; ++r) {
        const double ringDist = (r - 1) * g.cell;
        if (r > 0 && ringDist > 0.0 && ringDist * ringDist > best)
            break;
        for (int y = py - r; y <= py + r; ++y) {
            if (y < 0 || y >= g.ny)
                continue;
            const bool edgeRow = (y == py - r || y == py + r);
            for (int x = px - r; x <= px + r; x += (edgeRow ? 1 : 2 * r)) {
                if (x >= 0 && x < g.nx) {
                    const std::size_t c = static_cast<std::size_t>(y) * g.nx + x;
                    for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
                        const auto& e = d.edges[g.items[k]];
                        best = std::min(best, segmentDistanceSq(p, e[0], e[1]));
                    }
                }
                if (r == 0)
                    break;
            }
        }
    }
    return std::sqrt(best);
}

std::vector<Point> ShapeSampler::Impl::blueNoise(std::size_t count, std::uint64_t seed) const
{
    const FillDomain domain{bounds, area, [this](const Point& p) { return contains(p); },
                            [this, seed](std::uint64_t id) { return uniformPoint(seed, id); }};
    double radius = std::sqrt(kBlueNoiseDensity * area / static_cast<double>(count));
    std::vector<Point> pts = poissonDiskFill(domain, radius, seed);
    for (int attempt = 0; pts.size() < count && attempt < 40; ++attempt) {
        radius *= 0.9;
        pts = poissonDiskFill(domain, radius, seed);
    }
    if (pts.size() < count) // pathological (e.g. count far above what floats can separate): top up
        for (std::uint64_t id = 0; pts.size() < count; ++id)
            pts.push_back(uniformPoint(seed ^ 0x70'70ULL, id));

    // Thin the surplus where the fill is densest: drop the point with the closest neighbour, update
    // the neighbours that pointed at it, repeat. Brute force over a kNN list is enough because the
    // surplus is at most ~20% and neighbours are local.
    const std::size_t surplus = pts.size() - count;
    if (surplus == 0)
        return pts;
    const std::size_t n = pts.size();
    Grid g;
    // Cells a little wider than 2r (a few points each): the 3 x 3 around a point hold every
    // neighbour closer than 2r, and the fill gives almost every point one (its parent).
    const Point extent = bounds.max - bounds.min;
    const double cells = std::min(4.0 * static_cast<double>(n), extent.x() * extent.y() / (4.84 * radius * radius));
    g.build(bounds, n, cells, [&](std::size_t i) { return Bounds{pts[i], pts[i], false}; });
    std::vector<double> nn(n, std::numeric_limits<double>::infinity());
    std::vector<char> removed(n, 0);
    auto nearest = [&](std::size_t i) {
        double best = std::numeric_limits<double>::infinity();
        const int x0 = g.cx(pts[i].x()), y0 = g.cy(pts[i].y());
        const int reach = std::max(1, static_cast<int>(std::ceil(2.0 * radius / g.cell)));
        for (int y = std::max(0, y0 - reach); y <= std::min(g.ny - 1, y0 + reach); ++y)
            for (int x = std::max(0, x0 - reach); x <= std::min(g.nx - 1, x0 + reach); ++x) {
                const std::size_t c = static_cast<std::size_t>(y) * g.nx + x;
                for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
                    const std::uint32_t j = g.items[k];
                    if (j != i && !removed[j])
                        best = std::min(best, (pts[j] - pts[i]).squaredNorm());
                }
            }
        return best;
    };
    // Independent per point (nothing is removed yet), so the slices may run on any threads.
    parallelFor(n, 4096, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end && !base::interruptRequested(); ++i)
            nn[i] = nearest(i);
    });
    base::throwIfInterrupted();
    // Lazy priority queue on (nn distance, index): stale entries are skipped when popped. Only the
    // removals' candidates go in at first: the entries below `bar`, a few times the surplus. nn
    // only grows, so while the top is below bar it is the smallest of all; when it is not, every
    // live entry goes in.
    using Entry = std::pair<double, std::uint32_t>;
    auto cmp = [](const Entry& a, const Entry& e) {
        return a.first > e.first || (a.first == e.first && a.second > e.second);
    };
    // The bar: the first of r^2 (1 + 2^-6), r^2 (1 + 2^-5), ... that at least `head` entries lie
    // below (each try one pass over nn), then (bound, 0) is below every entry left out.
    const std::size_t head = 4 * surplus + 64;
    const Entry everything{std::numeric_limits<double>::infinity(), std::numeric_limits<std::uint32_t>::max()};
    Entry bar = everything;
    for (double step = 1.0 / 64; step <= 8.0; step *= 2) {
        const double bound = radius * radius * (1.0 + step);
        if (static_cast<std::size_t>(std::count_if(nn.begin(), nn.end(), [&](double v) { return v < bound; })) >= head) {
            bar = Entry{bound, 0};
            break;
        }
    }
    std::vector<Entry> heap;
    for (std::size_t i = 0; i < n; ++i)
        if (cmp(bar, Entry{nn[i], static_cast<std::uint32_t>(i)}))
            heap.emplace_back(nn[i], static_cast<std::uint32_t>(i));
    std::make_heap(heap.begin(), heap.end(), cmp);
    std::size_t dropped = 0;
    for (std::size_t pops = 1; dropped < surplus; ++pops) {
        if ((pops & 65535) == 0)
            base::throwIfInterrupted();
        if (heap.empty() || !cmp(bar, heap.front())) { // the top is not below bar
            if (bar == everything)
                break;
            heap.clear();
            for (std::size_t i = 0; i < n; ++i)
                if (!removed[i])
                    heap.emplace_back(nn[i], static_cast<std::uint32_t>(i));
            bar = everything;
            std::make_heap(heap.begin(), heap.end(), cmp);
            continue;
        }
        std::pop_heap(heap.begin(), heap.end(), cmp);
        const Entry e = heap.back();
        heap.pop_back();
        if (removed[e.second] || e.first != nn[e.second])
            continue;
        removed[e.second] = 1;
        ++dropped;
        const Point& p = pts[e.second];
        const int x0 = g.cx(p.x()), y0 = g.cy(p.y());
        const int reach = std::max(1, static_cast<int>(std::ceil(2.0 * radius / g.cell)));
        for (int y = std::max(0, y0 - reach); y <= std::min(g.ny - 1, y0 + reach); ++y)
            for (int x = std::max(0, x0 - reach); x <= std::min(g.nx - 1, x0 + reach); ++x) {
                const std::size_t c = static_cast<std::size_t>(y) * g.nx + x;
                for (std::uint32_t k = g.start[c]; k < g.start[c + 1]; ++k) {
                    const std::uint32_t j = g.items[k];
                    // Only points whose nearest neighbour was the removed one change.
                    if (!removed[j] && (pts[j] - p).squaredNorm() == nn[j]) {
                        const double v = nearest(j);
                        if (v != nn[j]) {
                            nn[j] = v;
                            heap.emplace_back(v, j);
                            std::push_heap(heap.begin(), heap.end(), cmp);
                        }
                    }
                }
            }
    }
    std::vector<Point> out;
    out.reserve(count);
    for (std::size_t i = 0; i < n; ++i)
        if (!removed[i])
            out.push_back(pts[i]);
    return out;
}

std::vector<Point> ShapeSampler::sample(std::size_t count, SamplingMethod method, std::uint64_t seed) const
{
    if (count == 0)
        return {};
    if (method == SamplingMethod::BlueNoise)
        return m_impl->blueNoise(count, seed);
    std::vector<Point> out(count);
    for (std::size_t i = 0; i < count; ++i)
        out[i] = m_impl->uniformPoint(seed, i);
    return out;
}

} // namespace ks::geometry
