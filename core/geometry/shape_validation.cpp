#include "geometry/shape_validation.h"

#include "geometry/shape_error.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/box_intersection_d.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ks::geometry {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;

KPoint toK(const Point& p)
{
    return {p.x(), p.y()};
}

std::string ringName(std::size_t part, int hole)
{
    return "part " + std::to_string(part) + (hole < 0 ? " outer" : " hole " + std::to_string(hole));
}

std::string at(const Point& p)
{
    char buf[96];
    std::snprintf(buf, sizeof buf, " near (%.6g, %.6g)", p.x(), p.y());
    return buf;
}

/// Drops consecutive duplicates and vertices that are exactly collinear with their neighbours
/// (exact predicate, so spikes "a b a" and straight runs both go), until nothing changes.
std::vector<Point> cleanRing(const Ring& ring, const std::string& name)
{
    for (std::size_t i = 0; i < ring.points.size(); ++i) {
        const Point& p = ring.points[i];
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
            throw ShapeError(name + ": vertex " + std::to_string(i) + " has a non-finite coordinate");
    }
    std::vector<Point> pts;
    pts.reserve(ring.points.size());
    for (const Point& p : ring.points) {
        if (pts.empty() || pts.back() != p)
            pts.push_back(p);
    }
    while (pts.size() > 1 && pts.front() == pts.back())
        pts.pop_back();
    if (pts.size() < 3) {
        throw ShapeError(name + ": has " + std::to_string(pts.size()) +
                         " distinct vertices; a ring needs at least 3");
    }
    bool changed = true;
    while (changed && pts.size() >= 3) {
        changed = false;
        std::vector<Point> kept;
        kept.reserve(pts.size());
        const std::size_t n = pts.size();
        for (std::size_t i = 0; i < n; ++i) {
            const Point& prev = kept.empty() ? pts[(i + n - 1) % n] : kept.back();
            const Point& next = pts[(i + 1) % n];
            if (prev == pts[i] || CGAL::orientation(toK(prev), toK(pts[i]), toK(next)) == CGAL::COLLINEAR)
                changed = true;
            else
                kept.push_back(pts[i]);
        }
        pts = std::move(kept);
    }
    if (pts.size() < 3)
        throw ShapeError(name + ": zero area (all vertices are collinear)");
    return pts;
}

struct Segment
{
    Point a, b;
    std::size_t ring;  // index into the flat ring list
    std::size_t index; // edge index within the ring
    double minX, maxX, minY, maxY;
};

struct FlatRing
{
    std::size_t part;
    int hole;
    const std::vector<Point>* points;
};

bool onSegment(const KPoint& a, const KPoint& b, const KPoint& p)
{
    return CGAL::collinear_are_ordered_along_line(a, p, b) && p != a && p != b;
}

/// Crossings and collinear overlaps are errors; touching (shared vertex, T-junction) is not.
bool badIntersection(const Segment& s, const Segment& t, Point& where)
{
    const KPoint a = toK(s.a), b = toK(s.b), c = toK(t.a), d = toK(t.b);
    const auto o1 = CGAL::orientation(a, b, c), o2 = CGAL::orientation(a, b, d);
    const auto o3 = CGAL::orientation(c, d, a), o4 = CGAL::orientation(c, d, b);
    if (o1 != CGAL::COLLINEAR && o2 != CGAL::COLLINEAR && o1 != o2 && o3 != CGAL::COLLINEAR &&
        o4 != CGAL::COLLINEAR && o3 != o4) {
        const Point r = s.b - s.a, q = t.b - t.a;
        const double denom = r.x() * q.y() - r.y() * q.x();
        const Point w = t.a - s.a;
        const double u = (w.x() * q.y() - w.y() * q.x()) / denom;
        where = s.a + u * r;
        return true;
    }
    if (o1 == CGAL::COLLINEAR && o2 == CGAL::COLLINEAR) {
        // Overlap of positive length: an interior point of one lies inside the other, or they coincide.
        if (onSegment(a, b, c) || onSegment(a, b, d) || onSegment(c, d, a) || onSegment(c, d, b) ||
            ((a == c && b == d) || (a == d && b == c))) {
            where = onSegment(a, b, c) ? t.a : (onSegment(a, b, d) ? t.b : s.a);
            return true;
        }
    }
    return false;
}

/// Edge pairs whose bounding boxes overlap that one check looks at (~200 ns each): a smooth ring of
/// 2M vertices has about 4M, a ring of 1M spikes thousands of times as many.
constexpr std::size_t kMaxCheckedPairs = 10'000'000;

void checkIntersections(const std::vector<FlatRing>& rings)
{
    std::vector<Segment> segs;
    for (std::size_t r = 0; r < rings.size(); ++r) {
        const auto& pts = *rings[r].points;
        for (std::size_t i = 0, n = pts.size(); i < n; ++i) {
            const Point& a = pts[i];
            const Point& b = pts[(i + 1) % n];
            segs.push_back({a, b, r, i, std::min(a.x(), b.x()), std::max(a.x(), b.x()),
                            std::min(a.y(), b.y()), std::max(a.y(), b.y())});
        }
    }
    // The report names the first bad pair in (minX, ring, index) order, whichever order the box
    // intersection finds the pairs in.
    std::sort(segs.begin(), segs.end(), [](const Segment& s, const Segment& t) {
        return s.minX < t.minX ||
               (s.minX == t.minX && (s.ring < t.ring || (s.ring == t.ring && s.index < t.index)));
    });
    // Only segments whose bounding boxes overlap are tested (CGAL's box intersection:
    // O(n log^2 n + pairs), where an x sweep alone is quadratic in a band of near-vertical edges).
    using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, std::size_t>;
    std::vector<Box> boxes;
    boxes.reserve(segs.size());
    for (std::size_t i = 0; i < segs.size(); ++i) {
        double lo[2] = {segs[i].minX, segs[i].minY};
        double hi[2] = {segs[i].maxX, segs[i].maxY};
        boxes.emplace_back(lo, hi, i);
    }
    std::size_t firstI = segs.size(), firstJ = segs.size();
    Point firstWhere;
    std::size_t pairs = 0;
    // Once a problem is known, looking at millions more pairs only to name an earlier one is not
    // worth it: the search stops there (the answer is still the same for the same shape).
    struct Enough
    {
    };
    try {
        CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
            if (++pairs > 4'000'000 && firstI < segs.size())
                throw Enough{};
            if (pairs > kMaxCheckedPairs)
                throw ShapeError("the outlines are too intricate to check (more than " +
                                 std::to_string(kMaxCheckedPairs) +
                                 " pairs of edges with overlapping bounds; simplify the drawing)");
            const std::size_t i = std::min(x.info(), y.info()), j = std::max(x.info(), y.info());
            if (i > firstI || (i == firstI && j >= firstJ))
                return;
            const Segment& s = segs[i];
            const Segment& t = segs[j];
            if (s.ring == t.ring) {
                const std::size_t n = rings[s.ring].points->size();
                const std::size_t d = s.index > t.index ? s.index - t.index : t.index - s.index;
                if (d == 1 || d == n - 1)
                    return; // neighbours share a vertex by construction
            }
            Point where;
            if (!badIntersection(s, t, where))
                return;
            firstI = i;
            firstJ = j;
            firstWhere = where;
        });
    } catch (const Enough&) {
    }
    if (firstI == segs.size())
        return;
    const Segment& s = segs[firstI];
    const Segment& t = segs[firstJ];
    const FlatRing& rs = rings[s.ring];
    const FlatRing& rt = rings[t.ring];
    if (s.ring == t.ring)
        throw ShapeError(ringName(rs.part, rs.hole) + ": self-intersection" + at(firstWhere));
    throw ShapeError(ringName(rs.part, rs.hole) + " crosses " + ringName(rt.part, rt.hole) + at(firstWhere));
}

/// Where `ring` lies relative to `other`, judged by its first vertex not on `other`'s boundary.
/// Without crossings (checked before) one vertex decides for the whole ring.
CGAL::Bounded_side sideOf(const std::vector<Point>& ring, const std::vector<KPoint>& other, Point& witness)
{
    for (const Point& p : ring) {
        const auto side = CGAL::bounded_side_2(other.begin(), other.end(), toK(p), Kernel());
        if (side != CGAL::ON_BOUNDARY) {
            witness = p;
            return side;
        }
    }
    witness = ring.front();
    return CGAL::ON_BOUNDARY;
}

Bounds ringBounds(const std::vector<Point>& pts)
{
    Bounds b{pts.front(), pts.front(), false};
    for (const Point& p : pts) {
        b.min = b.min.cwiseMin(p);
        b.max = b.max.cwiseMax(p);
    }
    return b;
}

bool boundsOverlap(const Bounds& a, const Bounds& b)
{
    return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() &&
           b.min.y() <= a.max.y();
}

std::vector<KPoint> toKRing(const std::vector<Point>& pts)
{
    std::vector<KPoint> k;
    k.reserve(pts.size());
    for (const Point& p : pts)
        k.push_back(toK(p));
    return k;
}

} // namespace

Shape normalized(const Shape& shape)
{
    if (shape.parts.empty())
        throw ShapeError("shape has no parts");
    Shape out;
    out.parts.resize(shape.parts.size());
    for (std::size_t p = 0; p < shape.parts.size(); ++p) {
        const PolygonWithHoles& in = shape.parts[p];
        PolygonWithHoles& part = out.parts[p];
        part.outer.points = cleanRing(in.outer, ringName(p, -1));
        for (std::size_t h = 0; h < in.holes.size(); ++h)
            part.holes.push_back({cleanRing(in.holes[h], ringName(p, static_cast<int>(h)))});
    }

    // Crossings first: a symmetric bow-tie has zero signed area, and "self-intersection" is the
    // message that tells the user what is wrong with it.
    {
        std::vector<FlatRing> raw;
        for (std::size_t p = 0; p < out.parts.size(); ++p) {
            raw.push_back({p, -1, &out.parts[p].outer.points});
            for (std::size_t h = 0; h < out.parts[p].holes.size(); ++h)
                raw.push_back({p, static_cast<int>(h), &out.parts[p].holes[h].points});
        }
        checkIntersections(raw);
    }

    // Zero area is judged relative to the ring's own extent so tiny but real shapes pass.
    auto checkArea = [](const std::vector<Point>& pts, const std::string& name) {
        const Bounds b = ringBounds(pts);
        const double extent = (b.max - b.min).squaredNorm();
        if (!(std::abs(signedArea(Ring{pts})) > 1e-14 * extent))
            throw ShapeError(name + ": zero area");
    };
    for (std::size_t p = 0; p < out.parts.size(); ++p) {
        PolygonWithHoles& part = out.parts[p];
        checkArea(part.outer.points, ringName(p, -1));
        if (signedArea(part.outer) < 0.0)
            std::reverse(part.outer.points.begin(), part.outer.points.end());
        for (std::size_t h = 0; h < part.holes.size(); ++h) {
            checkArea(part.holes[h].points, ringName(p, static_cast<int>(h)));
            if (signedArea(part.holes[h]) > 0.0)
                std::reverse(part.holes[h].points.begin(), part.holes[h].points.end());
        }
    }

    std::vector<std::vector<KPoint>> outerK;
    std::vector<Bounds> outerB;
    for (const auto& part : out.parts) {
        outerK.push_back(toKRing(part.outer.points));
        outerB.push_back(ringBounds(part.outer.points));
    }
    std::vector<std::vector<std::vector<KPoint>>> holesK(out.parts.size());
    std::vector<std::vector<Bounds>> holesB(out.parts.size());
    for (std::size_t p = 0; p < out.parts.size(); ++p) {
        const auto& part = out.parts[p];
        for (std::size_t h = 0; h < part.holes.size(); ++h) {
            holesK[p].push_back(toKRing(part.holes[h].points));
            holesB[p].push_back(ringBounds(part.holes[h].points));
            Point w;
            if (sideOf(part.holes[h].points, outerK[p], w) != CGAL::ON_BOUNDED_SIDE)
                throw ShapeError(ringName(p, static_cast<int>(h)) + ": lies outside its outer boundary" +
                                 at(w));
        }
        for (std::size_t h = 0; h < part.holes.size(); ++h) {
            for (std::size_t k = 0; k < part.holes.size(); ++k) {
                Point w;
                // A ring inside another lies within its bounds: most pairs need no point test.
                if (h != k && boundsOverlap(holesB[p][h], holesB[p][k]) &&
                    sideOf(part.holes[h].points, holesK[p][k], w) == CGAL::ON_BOUNDED_SIDE)
                    throw ShapeError(ringName(p, static_cast<int>(h)) + ": lies inside hole " +
                                     std::to_string(k) + at(w));
            }
        }
    }
    // Parts must not overlap: part q may sit in a hole of part p (an island), never in its fill.
    for (std::size_t q = 0; q < out.parts.size(); ++q) {
        for (std::size_t p = 0; p < out.parts.size(); ++p) {
            if (p == q || !boundsOverlap(outerB[p], outerB[q]))
                continue;
            Point w;
            if (sideOf(out.parts[q].outer.points, outerK[p], w) != CGAL::ON_BOUNDED_SIDE)
                continue;
            bool inHole = false;
            for (std::size_t h = 0; h < holesK[p].size() && !inHole; ++h) {
                const auto& hk = holesK[p][h];
                const Bounds& hb = holesB[p][h];
                const bool inBounds = hb.min.x() <= w.x() && w.x() <= hb.max.x() && hb.min.y() <= w.y() &&
                                      w.y() <= hb.max.y();
                if (inBounds && CGAL::bounded_side_2(hk.begin(), hk.end(), toK(w), Kernel()) != CGAL::ON_UNBOUNDED_SIDE)
                    inHole = true;
            }
            if (!inHole)
                throw ShapeError("part " + std::to_string(q) + " overlaps part " + std::to_string(p) + at(w));
        }
    }
    return out;
}

} // namespace ks::geometry
