#include "geometry/bezier_path.h"

#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace ks::geometry {

namespace {

/// kappa: the handle length, as a fraction of the radius, of the cubic closest to a quarter circle.
const double kKappa = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0;

bool strictlyInside(const std::vector<Point>& r, const Point& p)
{
    bool inside = false;
    for (std::size_t i = 0, n = r.size(), j = n - 1; i < n; j = i++) {
        const Point& a = r[i];
        const Point& b = r[j];
        if ((a.y() > p.y()) != (b.y() > p.y()) &&
            p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
            inside = !inside;
    }
    return inside;
}

bool cornersOnly(const BezierShape& shape)
{
    for (const BezierPath& path : shape.paths) {
        if (!path.closed)
            return false;
        for (const PathNode& n : path.nodes) {
            if (n.in || n.out)
                return false;
        }
    }
    return true;
}

/// Corner rings in file order as polygons with holes: a ring inside the latest outer boundary is
/// its hole when the fill rule makes it one (even-odd always, nonzero when it turns the other way).
/// What this gets wrong normalized() refuses, and the caller falls back to the exact union.
Shape nestInOrder(const BezierShape& shape)
{
    Shape out;
    double outerSign = 0.0;
    for (const BezierPath& path : shape.paths) {
        Ring ring;
        for (const PathNode& n : path.nodes)
            ring.points.push_back(n.p);
        const double sign = signedArea(ring) < 0.0 ? -1.0 : 1.0;
        bool hole = false;
        if (!out.parts.empty()) {
            const auto& outer = out.parts.back().outer.points;
            const bool inside = std::any_of(ring.points.begin(), ring.points.end(),
                                            [&](const Point& p) { return strictlyInside(outer, p); });
            hole = inside && (shape.rule == FillRule::EvenOdd || sign != outerSign);
        }
        if (hole) {
            out.parts.back().holes.push_back(std::move(ring));
        } else {
            outerSign = sign;
            out.parts.push_back(PolygonWithHoles{std::move(ring), {}});
        }
    }
    return out;
}

/// How many line pieces flatten() cuts segment s into for `tolerance`.
int piecesOf(const CubicSegment& s, double tolerance)
{
    if (s.straight)
        return 1;
    const double m = std::max((s.p0 - 2.0 * s.p1 + s.p2).norm(), (s.p1 - 2.0 * s.p2 + s.p3).norm());
    const double want = tolerance > 0.0 ? std::ceil(std::sqrt(0.75 * m / tolerance)) : kMaxPiecesPerSegment;
    return std::isfinite(want) ? std::clamp(static_cast<int>(std::min(want, 1e6)), 1, kMaxPiecesPerSegment)
                               : kMaxPiecesPerSegment;
}

Point lerp(const Point& a, const Point& b, double t)
{
    return a + t * (b - a);
}

} // namespace

int segmentCount(const BezierPath& path)
{
    const int n = static_cast<int>(path.nodes.size());
    if (n < 2)
        return 0;
    return path.closed ? n : n - 1;
}

CubicSegment segment(const BezierPath& path, int i)
{
    const std::size_t n = path.nodes.size();
    const PathNode& a = path.nodes.at(static_cast<std::size_t>(i));
    const PathNode& b = path.nodes.at((static_cast<std::size_t>(i) + 1) % n);
    CubicSegment s;
    s.p0 = a.p;
    s.p3 = b.p;
    s.p1 = a.out.value_or(a.p);
    s.p2 = b.in.value_or(b.p);
    s.straight = !a.out && !b.in;
    return s;
}

Point pointAt(const CubicSegment& s, double t)
{
    const double u = 1.0 - t;
    return u * u * u * s.p0 + 3.0 * u * u * t * s.p1 + 3.0 * u * t * t * s.p2 + t * t * t * s.p3;
}

std::vector<Point> flatten(const BezierPath& path, double tolerance)
{
    std::vector<Point> out;
    const int count = segmentCount(path);
    if (count == 0) {
        for (const PathNode& n : path.nodes)
            out.push_back(n.p);
        return out;
    }
    for (int i = 0; i < count; ++i) {
        const CubicSegment s = segment(path, i);
        out.push_back(s.p0);
        const int pieces = piecesOf(s, tolerance);
        for (int k = 1; k < pieces; ++k)
            out.push_back(pointAt(s, static_cast<double>(k) / pieces));
    }
    if (!path.closed)
        out.push_back(path.nodes.back().p);
    return out;
}

Bounds bounds(const BezierShape& shape)
{
    Bounds b;
    const auto add = [&](const Point& p) {
        if (b.empty) {
            b.min = b.max = p;
            b.empty = false;
        } else {
            b.min = b.min.cwiseMin(p);
            b.max = b.max.cwiseMax(p);
        }
    };
    for (const BezierPath& path : shape.paths) {
        for (const PathNode& n : path.nodes) {
            add(n.p);
            if (n.in)
                add(*n.in);
            if (n.out)
                add(*n.out);
        }
    }
    return b;
}

double flatnessFor(const BezierShape& shape)
{
    const Bounds b = bounds(shape);
    const double diagonal = b.empty ? 0.0 : (b.max - b.min).norm();
    return diagonal > 0.0 ? kRelativeFlatness * diagonal : kRelativeFlatness;
}

Shape fillOf(const BezierShape& shape)
{
    if (shape.paths.empty())
        throw ShapeError("has no paths");
    if (cornersOnly(shape)) {
        try {
            return normalized(nestInOrder(shape));
        } catch (const ShapeError&) {
            // Crossing or overlapping rings: the fill rule decides, below.
        }
    }
    const double tolerance = flatnessFor(shape);
    // Bound the flattened size before making it: the union refuses more anyway.
    std::size_t pieces = 0;
    for (const BezierPath& path : shape.paths) {
        for (int i = 0, n = segmentCount(path); i < n; ++i)
            pieces += static_cast<std::size_t>(piecesOf(segment(path, i), tolerance));
        if (pieces > kMaxUnionSegments)
            throw ShapeError("the curves flatten to more than " + std::to_string(kMaxUnionSegments) + " segments");
    }
    FilledRings area;
    area.rule = shape.rule;
    for (const BezierPath& path : shape.paths) {
        Ring ring{flatten(path, tolerance)};
        if (ring.points.size() >= 3)
            area.rings.push_back(std::move(ring));
    }
    if (area.rings.empty())
        throw ShapeError("no path has 3 or more points");
    Shape filled = filledUnion({area}, Bounds{}).shape;
    if (filled.parts.empty())
        throw ShapeError("encloses no area");
    return normalized(filled);
}

BezierShape pathsFrom(const Shape& polygons)
{
    BezierShape out;
    const auto add = [&](const Ring& r) {
        BezierPath path;
        for (const Point& p : r.points)
            path.nodes.push_back(PathNode{p, {}, {}});
        out.paths.push_back(std::move(path));
    };
    for (const PolygonWithHoles& part : polygons.parts) {
        add(part.outer);
        for (const Ring& h : part.holes) {
            add(h);
            out.rule = FillRule::EvenOdd;
        }
    }
    return out;
}

BezierPath ellipsePath(Point c, double rx, double ry)
{
    const double kx = kKappa * rx;
    const double ky = kKappa * ry;
    BezierPath path;
    path.nodes = {
        PathNode{{c.x() + rx, c.y()}, Point{c.x() + rx, c.y() - ky}, Point{c.x() + rx, c.y() + ky}},
        PathNode{{c.x(), c.y() + ry}, Point{c.x() + kx, c.y() + ry}, Point{c.x() - kx, c.y() + ry}},
        PathNode{{c.x() - rx, c.y()}, Point{c.x() - rx, c.y() + ky}, Point{c.x() - rx, c.y() - ky}},
        PathNode{{c.x(), c.y() - ry}, Point{c.x() - kx, c.y() - ry}, Point{c.x() + kx, c.y() - ry}},
    };
    return path;
}

BezierPath roundedRectPath(Point min, Point max, double radius)
{
    const double r = std::clamp(radius, 0.0, 0.5 * std::min(max.x() - min.x(), max.y() - min.y()));
    BezierPath path;
    if (!(r > 0.0)) {
        path.nodes = {PathNode{min, {}, {}}, PathNode{{max.x(), min.y()}, {}, {}}, PathNode{max, {}, {}},
                      PathNode{{min.x(), max.y()}, {}, {}}};
        return path;
    }
    const double k = (1.0 - kKappa) * r;
    const double x0 = min.x(), y0 = min.y(), x1 = max.x(), y1 = max.y();
    // Each corner is an arc from one straight side's end to the next side's start.
    path.nodes = {
        PathNode{{x0 + r, y0}, Point{x0 + k, y0}, {}},
        PathNode{{x1 - r, y0}, {}, Point{x1 - k, y0}},
        PathNode{{x1, y0 + r}, Point{x1, y0 + k}, {}},
        PathNode{{x1, y1 - r}, {}, Point{x1, y1 - k}},
        PathNode{{x1 - r, y1}, Point{x1 - k, y1}, {}},
        PathNode{{x0 + r, y1}, {}, Point{x0 + k, y1}},
        PathNode{{x0, y1 - r}, Point{x0, y1 - k}, {}},
        PathNode{{x0, y0 + r}, {}, Point{x0, y0 + k}},
    };
    return path;
}

int splitSegment(BezierPath& path, int i, double t)
{
    const CubicSegment s = segment(path, i);
    const std::size_t n = path.nodes.size();
    const std::size_t a = static_cast<std::size_t>(i);
    const std::size_t b = (a + 1) % n;
    PathNode mid;
    if (s.straight) {
        mid.p = lerp(s.p0, s.p3, t);
    } else {
        const Point p01 = lerp(s.p0, s.p1, t), p12 = lerp(s.p1, s.p2, t), p23 = lerp(s.p2, s.p3, t);
        const Point p012 = lerp(p01, p12, t), p123 = lerp(p12, p23, t);
        mid.p = lerp(p012, p123, t);
        mid.in = p012;
        mid.out = p123;
        path.nodes[a].out = p01;
        path.nodes[b].in = p23;
    }
    path.nodes.insert(path.nodes.begin() + static_cast<std::ptrdiff_t>(a + 1), mid);
    return i + 1;
}

SegmentHit nearestOnPath(const BezierPath& path, const Point& p)
{
    SegmentHit best;
    best.distance = std::numeric_limits<double>::infinity();
    constexpr int kSamples = 64;
    for (int i = 0, count = segmentCount(path); i < count; ++i) {
        const CubicSegment s = segment(path, i);
        double bestT = 0.0;
        double bestD = std::numeric_limits<double>::infinity();
        for (int k = 0; k <= kSamples; ++k) {
            const double t = static_cast<double>(k) / kSamples;
            const double d = (pointAt(s, t) - p).squaredNorm();
            if (d < bestD) {
                bestD = d;
                bestT = t;
            }
        }
        // Ternary-style refinement around the best sample.
        double step = 1.0 / kSamples;
        for (int it = 0; it < 40; ++it) {
            step *= 0.5;
            for (double cand : {bestT - step, bestT + step}) {
                if (cand < 0.0 || cand > 1.0)
                    continue;
                const double d = (pointAt(s, cand) - p).squaredNorm();
                if (d < bestD) {
                    bestD = d;
                    bestT = cand;
                }
            }
        }
        if (std::sqrt(bestD) < best.distance) {
            best = SegmentHit{i, bestT, std::sqrt(bestD)};
        }
    }
    return best;
}

} // namespace ks::geometry
