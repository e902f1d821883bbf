#include "geometry/stroke_fit.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polyline_simplification_2/Squared_distance_cost.h>
#include <CGAL/Polyline_simplification_2/Stop_above_cost_threshold.h>
#include <CGAL/Polyline_simplification_2/simplify.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>

namespace ks::geometry {

namespace {

// Exact constructions: a stroke that crosses itself makes the triangulation insert the crossing
// points, which inexact constructions could place inconsistently.
using Kernel = CGAL::Epeck;
using KPoint = Kernel::Point_2;

/// A join turning by more than this (between the simplified polyline's two segments) is a corner.
constexpr double kCornerAngle = 70.0 * std::numbers::pi / 180.0;
/// Newton reparameterisations tried before a run is declared too long for one cubic.
constexpr int kFitIterations = 6;

Point unit(const Point& v)
{
    const double n = v.norm();
    return n > 0.0 ? Point(v / n) : Point(0.0, 0.0);
}

std::vector<Point> withoutRepeats(const std::vector<Point>& points, bool closed)
{
    std::vector<Point> out;
    out.reserve(points.size());
    for (const Point& p : points)
        if (out.empty() || p != out.back())
            out.push_back(p);
    if (closed)
        while (out.size() > 1 && out.back() == out.front())
            out.pop_back();
    return out;
}

Point bezierAt(const Point (&c)[4], double t)
{
    const double u = 1.0 - t;
    return u * u * u * c[0] + 3.0 * u * u * t * c[1] + 3.0 * u * t * t * c[2] + t * t * t * c[3];
}

Point firstDerivative(const Point (&c)[4], double t)
{
    const double u = 1.0 - t;
    return 3.0 * u * u * (c[1] - c[0]) + 6.0 * u * t * (c[2] - c[1]) + 3.0 * t * t * (c[3] - c[2]);
}

Point secondDerivative(const Point (&c)[4], double t)
{
    return 6.0 * (1.0 - t) * (c[2] - 2.0 * c[1] + c[0]) + 6.0 * t * (c[3] - 2.0 * c[2] + c[1]);
}

double segmentDistance(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

/// Schneider's least squares for the two handle lengths along fixed unit tangents `t1` (leaving
/// d[0]) and `t2` (leaving d[n-1] backwards), the points at parameters `u`.
void generateCubic(const Point* d, std::size_t n, const Point& t1, const Point& t2, const std::vector<double>& u,
                   Point (&c)[4])
{
    const Point p0 = d[0], p3 = d[n - 1];
    double c00 = 0.0, c01 = 0.0, c11 = 0.0, x0 = 0.0, x1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double t = u[i], s = 1.0 - t;
        const double b0 = s * s * s, b1 = 3.0 * s * s * t, b2 = 3.0 * s * t * t, b3 = t * t * t;
        const Point a1 = t1 * b1, a2 = t2 * b2;
        c00 += a1.dot(a1);
        c01 += a1.dot(a2);
        c11 += a2.dot(a2);
        const Point rest = d[i] - (p0 * (b0 + b1) + p3 * (b2 + b3));
        x0 += a1.dot(rest);
        x1 += a2.dot(rest);
    }
    const double det = c00 * c11 - c01 * c01;
    const double chord = (p3 - p0).norm();
    double alpha1 = 0.0, alpha2 = 0.0;
    if (std::abs(det) > 1e-12 * std::max(1.0, c00 * c11)) {
        alpha1 = (x0 * c11 - x1 * c01) / det;
        alpha2 = (c00 * x1 - c01 * x0) / det;
    }
    // A handle of no length, backwards, or far longer than the chord is a degenerate solution:
    // Schneider's fallback of a third of the chord on both sides.
    const double eps = 1e-6 * chord;
    if (!(alpha1 > eps) || !(alpha2 > eps) || alpha1 > 2.0 * chord || alpha2 > 2.0 * chord)
        alpha1 = alpha2 = chord / 3.0;
    c[0] = p0;
    c[1] = p0 + alpha1 * t1;
    c[2] = p3 + alpha2 * t2;
    c[3] = p3;
}

/// Whether one cubic with these end tangents passes within `tol` of every point d[0..n): each
/// point near its own parameter, and the curve between two points near the chord joining them.
bool fitRun(const Point* d, std::size_t n, const Point& t1, const Point& t2, double tol, Point (&c)[4])
{
    std::vector<double> u(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
        u[i] = u[i - 1] + (d[i] - d[i - 1]).norm();
    if (u[n - 1] <= 0.0)
        return false;
    for (double& t : u)
        t /= u[n - 1];
    for (int iteration = 0; iteration < kFitIterations; ++iteration) {
        generateCubic(d, n, t1, t2, u, c);
        bool ok = true;
        for (std::size_t i = 0; i < n && ok; ++i)
            ok = (bezierAt(c, u[i]) - d[i]).norm() <= tol;
        for (std::size_t i = 0; i + 1 < n && ok; ++i)
            ok = segmentDistance(bezierAt(c, 0.5 * (u[i] + u[i + 1])), d[i], d[i + 1]) <= tol;
        if (ok)
            return true;
        // Newton: move each parameter to where the curve is nearest its point.
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const Point q = bezierAt(c, u[i]) - d[i];
            const Point q1 = firstDerivative(c, u[i]), q2 = secondDerivative(c, u[i]);
            const double den = q1.dot(q1) + q.dot(q2);
            if (std::abs(den) > 1e-300)
                u[i] = std::clamp(u[i] - q.dot(q1) / den, 0.0, 1.0);
        }
    }
    return false;
}

} // namespace

std::vector<Point> resampleStroke(const std::vector<Point>& points, double spacing, bool closed)
{
    const std::vector<Point> in = withoutRepeats(points, closed);
    if (in.size() < 2 || !(spacing > 0.0))
        return in;
    const std::size_t segments = closed ? in.size() : in.size() - 1;
    double total = 0.0;
    for (std::size_t i = 0; i < segments; ++i)
        total += (in[(i + 1) % in.size()] - in[i]).norm();
    // A whole number of even steps, the nearest to `spacing`.
    const auto steps = static_cast<std::size_t>(std::max(closed ? 3.0 : 1.0, std::round(total / spacing)));
    const double step = total / static_cast<double>(steps);
    std::vector<Point> out;
    out.reserve(steps + 1);
    out.push_back(in.front());
    double walked = 0.0; // length up to the start of segment i
    std::size_t i = 0;
    for (std::size_t k = 1; k < steps; ++k) {
        const double want = k * step;
        while (i + 1 < segments && walked + (in[(i + 1) % in.size()] - in[i]).norm() < want) {
            walked += (in[(i + 1) % in.size()] - in[i]).norm();
            ++i;
        }
        const Point a = in[i], b = in[(i + 1) % in.size()];
        const double len = (b - a).norm();
        out.push_back(len > 0.0 ? Point(a + (b - a) * std::clamp((want - walked) / len, 0.0, 1.0)) : a);
    }
    if (!closed)
        out.push_back(in.back());
    return out;
}

std::vector<Point> smoothStroke(const std::vector<Point>& points, int passes, bool closed)
{
    std::vector<Point> cur = points;
    const std::size_t n = cur.size();
    if (n < 3)
        return cur;
    std::vector<Point> next(n);
    for (int pass = 0; pass < passes; ++pass) {
        for (std::size_t i = 0; i < n; ++i) {
            if (!closed && (i == 0 || i == n - 1)) {
                next[i] = cur[i];
                continue;
            }
            const Point& prev = cur[(i + n - 1) % n];
            const Point& after = cur[(i + 1) % n];
            next[i] = 0.25 * prev + 0.5 * cur[i] + 0.25 * after;
        }
        std::swap(cur, next);
    }
    return cur;
}

std::vector<std::size_t> simplifyStroke(const std::vector<Point>& points, double tolerance, bool closed)
{
    const std::size_t n = points.size();
    std::vector<std::size_t> keep;
    if (n <= 2 || (closed && n <= 3)) {
        for (std::size_t i = 0; i < n; ++i)
            keep.push_back(i);
        return keep;
    }
    namespace PS = CGAL::Polyline_simplification_2;
    std::vector<KPoint> in;
    in.reserve(n);
    for (const Point& p : points)
        in.emplace_back(p.x(), p.y());
    std::vector<KPoint> out;
    PS::simplify(in.begin(), in.end(), PS::Squared_distance_cost(), PS::Stop_above_cost_threshold(tolerance * tolerance),
                 std::back_inserter(out), closed);
    // The kept points are input points (exact doubles); points where the stroke crosses itself
    // were added by the triangulation and match none: they are left out.
    std::size_t at = 0;
    for (const KPoint& k : out) {
        const Point p(CGAL::to_double(k.x()), CGAL::to_double(k.y()));
        // Search on from the last match (round the ring when closed).
        const std::size_t span = closed ? n : n - at;
        for (std::size_t step = 0; step < span; ++step) {
            const std::size_t i = (at + step) % n;
            if (points[i] == p) {
                keep.push_back(i);
                at = i;
                break;
            }
        }
    }
    // A closed ring comes back in cyclic order from wherever CGAL started: increasing from the
    // smallest index.
    if (closed)
        std::sort(keep.begin(), keep.end());
    keep.erase(std::unique(keep.begin(), keep.end()), keep.end());
    if (!closed) {
        if (keep.empty() || keep.front() != 0)
            keep.insert(keep.begin(), 0);
        if (keep.back() != n - 1)
            keep.push_back(n - 1);
    }
    return keep;
}

BezierPath fitStroke(const std::vector<Point>& points, double tolerance, bool closed)
{
    BezierPath path;
    path.closed = closed;
    std::vector<Point> ring = withoutRepeats(points, closed);
    const std::size_t n = ring.size();
    if (n <= 2 || (closed && n <= 3)) {
        for (const Point& p : ring)
            path.nodes.push_back(PathNode{p, {}, {}});
        return path;
    }
    // Simplified as an open polyline, so its first point stays a node (where the stroke started,
    // perhaps snapped); a closed ring's last run comes back to it, and the fit checks that run
    // against the points like any other.
    const std::vector<std::size_t> keep = simplifyStroke(ring, tolerance, false);
    std::vector<Point> P = ring;
    std::vector<std::size_t> ks = keep;
    if (closed) {
        P.push_back(ring.front());
        ks.push_back(n);
    }
    const std::size_t m = ks.size() - 1; // runs between breakpoints
    // Tangents (direction of travel) arriving at and leaving each breakpoint.
    std::vector<Point> tIn(m + 1), tOut(m + 1);
    const auto chordDir = [&](std::size_t j) { return unit(P[ks[j + 1]] - P[ks[j]]); }; // run j
    for (std::size_t j = 0; j <= m; ++j) {
        const bool hasPrev = j > 0 || closed;
        const bool hasNext = j < m || closed;
        if (!hasPrev || !hasNext)
            continue;
        const Point a = chordDir(j == 0 ? m - 1 : j - 1);
        const Point b = chordDir(j == m ? 0 : j);
        const double turn = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
        if (turn > kCornerAngle) {
            tIn[j] = a;
            tOut[j] = b;
        } else {
            tIn[j] = tOut[j] = unit(a + b);
        }
    }
    if (!closed) {
        // The ends: the tangent at the neighbouring breakpoint mirrored about the chord (a circular
        // arc's end tangents are mirror images), or the chord when there is one run.
        const Point c0 = chordDir(0), c1 = chordDir(m - 1);
        tOut[0] = m > 1 ? unit(2.0 * c0.dot(tIn[1]) * c0 - tIn[1]) : c0;
        tIn[m] = m > 1 ? unit(2.0 * c1.dot(tOut[m - 1]) * c1 - tOut[m - 1]) : c1;
        tIn[0] = tOut[0];
        tOut[m] = tIn[m];
    }
    // Greedy: from each breakpoint, as many runs as one cubic covers.
    std::vector<std::size_t> chosen{0};
    struct Piece
    {
        bool curved = false;
        Point c1{0.0, 0.0}, c2{0.0, 0.0};
    };
    std::vector<Piece> pieces;
    std::size_t a = 0;
    while (a < m) {
        std::size_t best = 0;
        Point bestC[4] = {Point(0, 0), Point(0, 0), Point(0, 0), Point(0, 0)};
        for (std::size_t b = a + 1; b <= m; ++b) {
            Point c[4];
            const Point* d = P.data() + ks[a];
            const std::size_t count = ks[b] - ks[a] + 1;
            if (!fitRun(d, count, tOut[a], -tIn[b], tolerance, c))
                break;
            best = b;
            std::copy(std::begin(c), std::end(c), std::begin(bestC));
        }
        if (best == 0) {
            // Not even one run fits a cubic with these tangents: its chord does (the simplification
            // kept it within the tolerance).
            pieces.push_back(Piece{});
            a += 1;
        } else {
            pieces.push_back(Piece{true, bestC[1], bestC[2]});
            a = best;
        }
        chosen.push_back(a);
    }
    const std::size_t nodes = closed ? chosen.size() - 1 : chosen.size();
    for (std::size_t i = 0; i < nodes; ++i)
        path.nodes.push_back(PathNode{P[ks[chosen[i]]], {}, {}});
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (!pieces[i].curved)
            continue;
        path.nodes[i].out = pieces[i].c1;
        path.nodes[(i + 1) % nodes].in = pieces[i].c2;
    }
    return path;
}

} // namespace ks::geometry
