#include "geometry/morph.h"

#include "geometry/cdt_domains.h"
#include "geometry/morph_correspondence.h"
#include "geometry/sampling.h"
#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace ks::geometry {
namespace {

constexpr std::uint32_t kNoIndex = std::numeric_limits<std::uint32_t>::max();

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo
{
    std::uint32_t index = kNoIndex; ///< into Impl::source / Impl::target
};
struct FaceInfo
{
    int nesting = -1;
    bool inDomain() const { return nesting % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fbb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbb>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: target rings may touch (validation allows it), so constraints can meet.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

double cross(const Point& a, const Point& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// Area centroid of rings with their signed areas (CCW outer +, CW holes -): a part's centroid.
Point centroidOf(const std::vector<const Ring*>& rings)
{
    double area = 0.0;
    Point sum(0.0, 0.0);
    for (const Ring* ring : rings) {
        const auto& p = ring->points;
        for (std::size_t i = 0, n = p.size(); i < n; ++i) {
            const Point& a = p[i];
            const Point& b = p[(i + 1) % n];
            const double c = cross(a, b);
            area += c;
            sum += c * (a + b);
        }
    }
    if (area == 0.0)
        return rings.front()->points.front();
    return sum / (3.0 * area);
}

Point partCentroid(const PolygonWithHoles& part)
{
    std::vector<const Ring*> rings{&part.outer};
    for (const Ring& h : part.holes)
        rings.push_back(&h);
    return centroidOf(rings);
}

/// Maps points into a frame where `b` becomes a box of size 1 on its longer side, centred at 0.
struct Frame
{
    Point centre{0.0, 0.0};
    double scale = 1.0;
    explicit Frame(const Bounds& b)
        : centre(0.5 * (b.min + b.max)), scale(std::max(b.max.x() - b.min.x(), b.max.y() - b.min.y()))
    {
        if (!(scale > 0.0))
            scale = 1.0;
    }
    Point to(const Point& p) const { return (p - centre) / scale; }
    Point from(const Point& q) const { return centre + scale * q; }
};

Bounds ringBounds(const Ring& r)
{
    return bounds(Shape{{PolygonWithHoles{r, {}}}});
}

Shape validated(const Shape& shape, const char* which)
{
    try {
        return normalized(shape);
    } catch (const ShapeError& e) {
        throw ShapeError(std::string(which) + ": " + e.what());
    }
}

double segmentDistance(const Point& p, const Point& a, const Point& b, Point& closest)
{
    const Point ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    closest = a + f * ab;
    return (p - closest).norm();
}

} // namespace

/// One ring of B(t): `count` corresponded vertices from `first`; a side that is a single point
/// (an unmatched part or hole growing from / shrinking to it) is left out of B(t) at that end.
struct RingSpan
{
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool sourceIsPoint = false;
    bool targetIsPoint = false;
    bool absentAt(double t) const { return (t <= 0.0 && sourceIsPoint) || (t >= 1.0 && targetIsPoint); }
};

struct PartSpan
{
    RingSpan outer;
    std::vector<RingSpan> holes;
};

struct Morph::Impl
{
    MorphDef def;
    std::vector<Point> source; ///< corresponded source vertices, all rings back to back
    std::vector<Point> target; ///< target[k] is where source[k] goes
    std::vector<PartSpan> parts;
    double work = 0.0;

    std::vector<std::array<std::uint32_t, 3>> triangles; ///< target triangulation, CCW
    // Uniform grid over the triangles' boxes (CSR): cell c holds cellTriangles[cellStart[c]..[c+1]).
    Point gridMin{0.0, 0.0};
    double cell = 1.0;
    int gridW = 1, gridH = 1;
    std::vector<std::uint32_t> cellStart, cellTriangles;

    RingSpan addRing(const Ring* src, const Ring* dst, const Point& srcPoint, const Point& dstPoint);
    void addPartPair(const PolygonWithHoles* src, const PolygonWithHoles* dst, const Point& srcPoint,
                     const Point& dstPoint);
    void triangulateTarget();
    void buildGrid();
    Point barycentric(std::uint32_t tri, const Point& p) const;
    double triangleDistance(std::uint32_t tri, const Point& p, Point& closest) const;
};

RingSpan Morph::Impl::addRing(const Ring* src, const Ring* dst, const Point& srcPoint, const Point& dstPoint)
{
    RingSpan span;
    span.first = static_cast<std::uint32_t>(source.size());
    span.sourceIsPoint = src == nullptr;
    span.targetIsPoint = dst == nullptr;
    const MorphWorkWeights w{def.stretchWeight, def.bendWeight};
    if (src && dst) {
        RingCorrespondence c = correspondRings(resampleRing(src->points, def.samples),
                                               resampleRing(dst->points, def.samples), w);
        source.insert(source.end(), c.source.begin(), c.source.end());
        target.insert(target.end(), c.target.begin(), c.target.end());
        work += c.work;
    } else {
        // Grows from / shrinks to a point: vertex k of the real ring pairs with the point.
        const std::vector<Point> ring = resampleRing((src ? src : dst)->points, def.samples);
        const std::vector<Point> point(ring.size(), src ? dstPoint : srcPoint);
        source.insert(source.end(), src ? ring.begin() : point.begin(), src ? ring.end() : point.end());
        target.insert(target.end(), src ? point.begin() : ring.begin(), src ? point.end() : ring.end());
        work += src ? diagonalWork(ring, point, 0, w) : diagonalWork(point, ring, 0, w);
    }
    span.count = static_cast<std::uint32_t>(source.size()) - span.first;
    return span;
}

void Morph::Impl::addPartPair(const PolygonWithHoles* src, const PolygonWithHoles* dst, const Point& srcPoint,
                              const Point& dstPoint)
{
    PartSpan part;
    part.outer = addRing(src ? &src->outer : nullptr, dst ? &dst->outer : nullptr, srcPoint, dstPoint);
    if (!src || !dst) {
        // The whole part collapses to (grows from) one point, its holes too.
        for (const Ring& h : (src ? src : dst)->holes)
            part.holes.push_back(addRing(src ? &h : nullptr, dst ? &h : nullptr, srcPoint, dstPoint));
        parts.push_back(std::move(part));
        return;
    }
    // Holes: matched by centroid inside each part's own normalised box, like the parts.
    const Frame fs(ringBounds(src->outer)), fd(ringBounds(dst->outer));
    std::vector<Point> cs, cd, ns, nd;
    for (const Ring& h : src->holes) {
        cs.push_back(centroidOf({&h}));
        ns.push_back(fs.to(cs.back()));
    }
    for (const Ring& h : dst->holes) {
        cd.push_back(centroidOf({&h}));
        nd.push_back(fd.to(cd.back()));
    }
    // Where an unmatched hole grows from / shrinks to: a point of the other part's fill (never its
    // outside or one of its holes, or B(t) would cross itself from the start) near the hole's own
    // position carried into the other part's box: of the centroids c of the other part's triangles,
    // the one minimising |c - wanted| - depth(c) / 2, so it keeps clear of the boundary.
    auto pointFor = [](const Point& own, const Frame& otherFrame, const PolygonWithHoles& otherPart) {
        const Point wanted = otherFrame.from(own);
        const ShapeSampler fill(Shape{{otherPart}});
        Point best = wanted;
        double bestScore = std::numeric_limits<double>::infinity();
        for (const auto& tri : fill.triangles()) {
            const Point c = (tri[0] + tri[1] + tri[2]) / 3.0;
            const double score = (c - wanted).norm() - 0.5 * fill.distanceToBoundary(c);
            if (score < bestScore) {
                bestScore = score;
                best = c;
            }
        }
        return best;
    };
    const std::vector<int> match = matchByDistance(ns, nd);
    std::vector<bool> dstUsed(nd.size(), false);
    for (std::size_t h = 0; h < ns.size(); ++h) {
        if (match[h] >= 0) {
            dstUsed[match[h]] = true;
            part.holes.push_back(
                addRing(&src->holes[h], &dst->holes[match[h]], Point::Zero(), Point::Zero()));
        } else {
            part.holes.push_back(addRing(&src->holes[h], nullptr, Point::Zero(), pointFor(ns[h], fd, *dst)));
        }
    }
    for (std::size_t h = 0; h < nd.size(); ++h) {
        if (!dstUsed[h])
            part.holes.push_back(addRing(nullptr, &dst->holes[h], pointFor(nd[h], fs, *src), Point::Zero()));
    }
    parts.push_back(std::move(part));
}

void Morph::Impl::triangulateTarget()
{
    Cdt cdt;
    auto insertRing = [&](const RingSpan& r) {
        if (r.targetIsPoint)
            return;
        std::vector<Cdt::Vertex_handle> v;
        for (std::uint32_t k = r.first; k < r.first + r.count; ++k) {
            Cdt::Vertex_handle h = cdt.insert(Kernel::Point_2(target[k].x(), target[k].y()));
            if (h->info().index == kNoIndex)
                h->info().index = k;
            v.push_back(h);
        }
        for (std::size_t k = 0; k < v.size(); ++k) {
            if (v[k] != v[(k + 1) % v.size()])
                cdt.insert_constraint(v[k], v[(k + 1) % v.size()]);
        }
    };
    for (const PartSpan& p : parts) {
        insertRing(p.outer);
        for (const RingSpan& h : p.holes)
            insertRing(h);
    }
    // Constraints that meet at an interior point create a vertex of their own: it follows the
    // nearest corresponded vertex through the morph.
    for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
        if (v->info().index != kNoIndex)
            continue;
        const Point p(v->point().x(), v->point().y());
        std::uint32_t best = 0;
        for (std::uint32_t k = 1; k < target.size(); ++k) {
            if ((target[k] - p).squaredNorm() < (target[best] - p).squaredNorm())
                best = k;
        }
        v->info().index = best;
    }
    markNestingDomains(cdt);
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        if (f->info().inDomain())
            triangles.push_back(
                {f->vertex(0)->info().index, f->vertex(1)->info().index, f->vertex(2)->info().index});
    }
    // CGAL's face order depends on its internal storage only (no randomness), but sort anyway so
    // the anchor indices are a function of the geometry alone.
    std::sort(triangles.begin(), triangles.end());
}

void Morph::Impl::buildGrid()
{
    Point lo = target[triangles.front()[0]], hi = lo;
    for (const auto& t : triangles) {
        for (std::uint32_t v : t) {
            lo = lo.cwiseMin(target[v]);
            hi = hi.cwiseMax(target[v]);
        }
    }
    const Point size = hi - lo;
    const double n = static_cast<double>(triangles.size());
    const double extent = std::max(size.x(), size.y());
    cell = size.x() > 0.0 && size.y() > 0.0 ? std::sqrt(size.x() * size.y() / n) : extent / std::sqrt(n);
    cell = std::max(cell, extent / 1024.0);
    gridMin = lo;
    gridW = std::clamp(static_cast<int>(std::ceil(size.x() / cell)), 1, 1024);
    gridH = std::clamp(static_cast<int>(std::ceil(size.y() / cell)), 1, 1024);
    auto cellOf = [&](double v, double origin, int count) {
        return std::clamp(static_cast<int>(std::floor((v - origin) / cell)), 0, count - 1);
    };
    std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(gridW) * gridH);
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        Point a = target[triangles[i][0]], b = a;
        for (std::uint32_t v : triangles[i]) {
            a = a.cwiseMin(target[v]);
            b = b.cwiseMax(target[v]);
        }
        for (int y = cellOf(a.y(), lo.y(), gridH); y <= cellOf(b.y(), lo.y(), gridH); ++y) {
            for (int x = cellOf(a.x(), lo.x(), gridW); x <= cellOf(b.x(), lo.x(), gridW); ++x)
                bins[static_cast<std::size_t>(y) * gridW + x].push_back(i);
        }
    }
    cellStart.assign(bins.size() + 1, 0);
    for (std::size_t c = 0; c < bins.size(); ++c) {
        cellStart[c + 1] = cellStart[c] + static_cast<std::uint32_t>(bins[c].size());
        cellTriangles.insert(cellTriangles.end(), bins[c].begin(), bins[c].end());
    }
}

/// Barycentric weights (b1, b2) of p in triangle tri; b0 = 1 - b1 - b2.
Point Morph::Impl::barycentric(std::uint32_t tri, const Point& p) const
{
    const Point& a = target[triangles[tri][0]];
    const Point e1 = target[triangles[tri][1]] - a, e2 = target[triangles[tri][2]] - a, q = p - a;
    const double d = cross(e1, e2);
    return {cross(q, e2) / d, cross(e1, q) / d};
}

double Morph::Impl::triangleDistance(std::uint32_t tri, const Point& p, Point& closest) const
{
    const Point b = barycentric(tri, p);
    if (b.x() >= 0.0 && b.y() >= 0.0 && 1.0 - b.x() - b.y() >= 0.0) {
        closest = p;
        return 0.0;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        Point c;
        const double d =
            segmentDistance(p, target[triangles[tri][k]], target[triangles[tri][(k + 1) % 3]], c);
        if (d < best) {
            best = d;
            closest = c;
        }
    }
    return best;
}

Morph::Morph(const Shape& source, const Shape& target, MorphDef def) : m_impl(std::make_unique<Impl>())
{
    if (def.samples < 8 || def.samples > 4096)
        throw ShapeError("morph: samples must be between 8 and 4096 (got " + std::to_string(def.samples) +
                         ")");
    if (!(def.stretchWeight >= 0.0) || !std::isfinite(def.stretchWeight))
        throw ShapeError("morph: stretchWeight must be a finite number >= 0");
    if (!(def.bendWeight >= 0.0) || !std::isfinite(def.bendWeight))
        throw ShapeError("morph: bendWeight must be a finite number >= 0");
    const Shape src = validated(source, "source");
    const Shape dst = validated(target, "target");
    Impl& m = *m_impl;
    m.def = def;

    // Parts: minimum-cost matching of centroids, each shape normalised to its own bounds.
    const Frame fs(bounds(src)), fd(bounds(dst));
    std::vector<Point> cs, cd, ns, nd;
    for (const auto& p : src.parts) {
        cs.push_back(partCentroid(p));
        ns.push_back(fs.to(cs.back()));
    }
    for (const auto& p : dst.parts) {
        cd.push_back(partCentroid(p));
        nd.push_back(fd.to(cd.back()));
    }
    auto nearest = [](const Point& q, const std::vector<Point>& set) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < set.size(); ++k) {
            if ((set[k] - q).squaredNorm() < (set[best] - q).squaredNorm())
                best = k;
        }
        return best;
    };
    const std::vector<int> match = matchByDistance(ns, nd);
    std::vector<bool> dstUsed(dst.parts.size(), false);
    for (std::size_t p = 0; p < src.parts.size(); ++p) {
        if (match[p] >= 0) {
            dstUsed[match[p]] = true;
            m.addPartPair(&src.parts[p], &dst.parts[match[p]], Point::Zero(), Point::Zero());
        } else {
            m.addPartPair(&src.parts[p], nullptr, Point::Zero(), cd[nearest(ns[p], nd)]);
        }
    }
    for (std::size_t p = 0; p < dst.parts.size(); ++p) {
        if (!dstUsed[p])
            m.addPartPair(nullptr, &dst.parts[p], cs[nearest(nd[p], ns)], Point::Zero());
    }
    m.triangulateTarget();
    if (m.triangles.empty())
        throw ShapeError("target: triangulation of the morph's target has no triangles");
    m.buildGrid();
}

Morph::~Morph() = default;
Morph::Morph(Morph&&) noexcept = default;
Morph& Morph::operator=(Morph&&) noexcept = default;

Shape Morph::at(double t) const
{
    const Impl& m = *m_impl;
    t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
    // SG92 vertex interpolation: B(t) = (1 - t) S_k + t T_k.
    auto ring = [&](const RingSpan& r) {
        Ring out;
        out.points.reserve(r.count);
        for (std::uint32_t k = r.first; k < r.first + r.count; ++k)
            out.points.push_back((1.0 - t) * m.source[k] + t * m.target[k]);
        return out;
    };
    Shape shape;
    for (const PartSpan& p : m.parts) {
        if (p.outer.absentAt(t))
            continue;
        PolygonWithHoles part{ring(p.outer), {}};
        for (const RingSpan& h : p.holes) {
            if (!h.absentAt(t))
                part.holes.push_back(ring(h));
        }
        shape.parts.push_back(std::move(part));
    }
    return shape;
}

MorphAnchor Morph::anchor(const Point& targetPoint) const
{
    const Impl& m = *m_impl;
    const Point p = targetPoint.allFinite() ? targetPoint : m.target[m.triangles.front()[0]];
    const int cx = std::clamp(static_cast<int>(std::floor((p.x() - m.gridMin.x()) / m.cell)), 0, m.gridW - 1);
    const int cy = std::clamp(static_cast<int>(std::floor((p.y() - m.gridMin.y()) / m.cell)), 0, m.gridH - 1);
    auto cellRange = [&](int x, int y) {
        const std::size_t c = static_cast<std::size_t>(y) * m.gridW + x;
        return std::pair{m.cellStart[c], m.cellStart[c + 1]};
    };

    // Visits every triangle listed in the cells of Chebyshev rings 0..k around p's cell.
    auto visitRing = [&](int k, auto&& fn) {
        for (int y = cy - k; y <= cy + k; ++y) {
            if (y < 0 || y >= m.gridH)
                continue;
            const bool edgeRow = y == cy - k || y == cy + k;
            for (int x = cx - k; x <= cx + k; x += edgeRow ? 1 : 2 * k) {
                if (x < 0 || x >= m.gridW)
                    continue;
                const auto [b, e] = cellRange(x, y);
                for (std::uint32_t i = b; i < e; ++i)
                    fn(m.cellTriangles[i]);
            }
        }
    };
    // Inside the target: the containing triangle of lowest index. Every triangle containing p lists
    // p's cell, so this is what the general search below would pick, only faster.
    {
        const auto [b, e] = cellRange(cx, cy);
        std::uint32_t inside = kNoIndex;
        Point w(0.0, 0.0);
        for (std::uint32_t i = b; i < e; ++i) {
            const std::uint32_t tri = m.cellTriangles[i];
            const Point q = m.barycentric(tri, p);
            if (tri < inside && q.x() >= 0.0 && q.y() >= 0.0 && 1.0 - q.x() - q.y() >= 0.0) {
                inside = tri;
                w = q;
            }
        }
        if (inside != kNoIndex) {
            MorphAnchor a;
            a.triangle = inside;
            a.b0 = static_cast<float>(1.0 - w.x() - w.y());
            a.b1 = static_cast<float>(w.x());
            a.b2 = static_cast<float>(w.y());
            return a;
        }
    }
    // Pass 1, the distance to the nearest triangle: rings of cells until no unvisited cell can hold
    // one nearer than that plus the tolerance below (a cell at ring k + 1 is at least k cells away
    // from any point of, or beyond, the centre cell).
    const double tolerance = 0.05 * m.cell;
    double nearest = std::numeric_limits<double>::infinity();
    std::uint32_t nearestTri = 0;
    Point nearestPoint = p;
    int rings = 0;
    const int maxRing = std::max(m.gridW, m.gridH);
    for (; rings <= maxRing; ++rings) {
        visitRing(rings, [&](std::uint32_t tri) {
            Point c;
            const double d = m.triangleDistance(tri, p, c);
            if (d < nearest || (d == nearest && tri < nearestTri)) {
                nearest = d;
                nearestTri = tri;
                nearestPoint = c;
            }
        });
        if (nearest + tolerance <= rings * m.cell)
            break;
    }
    // Pass 2: of the triangles that nearly tie, the one p is least outside of (most negative weight
    // nearest 0; ties by index). Inside the target that is the containing triangle; a hair outside it
    // avoids the slivers that near-collinear boundary vertices make, whose extrapolated weights would
    // be thousands and lose all precision as floats.
    std::uint32_t best = nearestTri;
    double bestScore = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= std::min(rings, maxRing); ++k) {
        visitRing(k, [&](std::uint32_t tri) {
            Point c;
            if (m.triangleDistance(tri, p, c) > nearest + tolerance)
                return;
            const Point w = m.barycentric(tri, p);
            const double score = std::max(0.0, -std::min({1.0 - w.x() - w.y(), w.x(), w.y()}));
            if (score < bestScore || (score == bestScore && tri < best)) {
                bestScore = score;
                best = tri;
            }
        });
    }

    // Exact weights (slightly negative a hair outside, so carry(anchor(p), 1) == p); a point far
    // outside is first moved to the closest point of the nearest triangle, so it is not extrapolated.
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
        const auto& tri = m.triangles[nearestTri];
        longest = std::max(longest, (m.target[tri[k]] - m.target[tri[(k + 1) % 3]]).norm());
    }
    const bool far = nearest > longest;
    const Point b = far ? m.barycentric(nearestTri, nearestPoint) : m.barycentric(best, p);
    MorphAnchor a;
    a.triangle = far ? nearestTri : best;
    a.b0 = static_cast<float>(1.0 - b.x() - b.y());
    a.b1 = static_cast<float>(b.x());
    a.b2 = static_cast<float>(b.y());
    return a;
}

Point Morph::carry(const MorphAnchor& anchor, double t) const
{
    const Impl& m = *m_impl;
    const auto& tri = m.triangles[std::min<std::size_t>(anchor.triangle, m.triangles.size() - 1)];
    t = std::isfinite(t) ? std::clamp(t, 0.0, 1.0) : 0.0;
    const double w[3] = {anchor.b0, anchor.b1, anchor.b2};
    Point p(0.0, 0.0);
    for (int k = 0; k < 3; ++k)
        p += w[k] * ((1.0 - t) * m.source[tri[k]] + t * m.target[tri[k]]);
    return p;
}

double Morph::work() const
{
    return m_impl->work;
}

} // namespace ks::geometry
