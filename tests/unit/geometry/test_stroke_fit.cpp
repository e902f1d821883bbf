// geometry::fitStroke: a pointer stroke simplified by CGAL's Polyline_simplification_2 and fitted
// with few cubic Bézier segments stays within its tolerance of the input, both ways (every input
// point near the curve, every point of the curve near the input polyline); corners stay corners;
// self-intersecting and degenerate strokes neither crash nor lose their ends.

#include "geometry/bezier_path.h"
#include "geometry/stroke_fit.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks::geometry;

namespace {

double segmentDistance(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    return (a + t * ab - p).norm();
}

double polylineDistance(const Point& p, const std::vector<Point>& poly, bool closed)
{
    double d = std::numeric_limits<double>::infinity();
    const std::size_t n = poly.size();
    for (std::size_t j = 0; j + (closed ? 0 : 1) < n; ++j)
        d = std::min(d, segmentDistance(p, poly[j], poly[(j + 1) % n]));
    return d;
}

/// The curve densely sampled.
std::vector<Point> dense(const BezierPath& path)
{
    std::vector<Point> out;
    for (int i = 0; i < segmentCount(path); ++i) {
        const CubicSegment s = segment(path, i);
        for (int k = 0; k < 400; ++k)
            out.push_back(pointAt(s, k / 400.0));
    }
    if (!path.closed && !path.nodes.empty())
        out.push_back(path.nodes.back().p);
    return out;
}

/// Largest distance from an input point to the curve, and from the curve to the input polyline.
std::pair<double, double> deviations(const BezierPath& path, const std::vector<Point>& input, bool closed)
{
    const std::vector<Point> curve = dense(path);
    double toCurve = 0.0, toInput = 0.0;
    for (const Point& p : input)
        toCurve = std::max(toCurve, polylineDistance(p, curve, path.closed));
    for (const Point& p : curve)
        toInput = std::max(toInput, polylineDistance(p, input, closed));
    return {toCurve, toInput};
}

/// Deterministic jitter in [-1, 1] (no random engine: the same on every platform).
double jitter(int i)
{
    return std::sin(i * 12.9898) * 0.5 + std::sin(i * 78.233 + 1.0) * 0.5;
}

/// A hand-drawn circle: radius 100 with a wobble, points every 3°, ending where it started.
std::vector<Point> wobblyCircle()
{
    std::vector<Point> pts;
    for (int i = 0; i < 120; ++i) {
        const double a = i * 2.0 * std::numbers::pi / 120.0;
        const double r = 100.0 + 0.6 * jitter(i);
        pts.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return pts;
}

} // namespace

class TestStrokeFit : public QObject
{
    Q_OBJECT

private slots:
    void simplificationKeepsTheEndsAndTheTolerance();
    void closedCircleFitsWithFewSegments();
    void openWaveFitsWithFewSegments();
    void cornerStaysACorner();
    void selfIntersectingStroke();
    void degenerateStrokes();
    void smoothingTakesOutJitter();
    void resamplingTakesEvenSteps();
};

void TestStrokeFit::simplificationKeepsTheEndsAndTheTolerance()
{
    std::vector<Point> pts;
    for (int i = 0; i <= 200; ++i)
        pts.emplace_back(i, 30.0 * std::sin(i / 25.0) + 0.4 * jitter(i));
    const double tol = 1.0;
    const std::vector<std::size_t> keep = simplifyStroke(pts, tol, false);
    QVERIFY(keep.size() >= 3 && keep.size() < 40);
    QCOMPARE(keep.front(), std::size_t(0));
    QCOMPARE(keep.back(), pts.size() - 1);
    QVERIFY(std::is_sorted(keep.begin(), keep.end()));
    std::vector<Point> simplified;
    for (std::size_t i : keep)
        simplified.push_back(pts[i]);
    for (const Point& p : pts)
        QVERIFY(polylineDistance(p, simplified, false) <= tol * (1.0 + 1e-9));
}

void TestStrokeFit::closedCircleFitsWithFewSegments()
{
    const std::vector<Point> pts = wobblyCircle();
    const double tol = 2.0;
    const BezierPath path = fitStroke(pts, tol, true);
    QVERIFY(path.closed);
    QVERIFY2(path.nodes.size() >= 3 && path.nodes.size() <= 8, qPrintable(QString::number(path.nodes.size())));
    const auto [toCurve, toInput] = deviations(path, pts, true);
    qInfo("circle: %zu nodes from %zu points, deviation %.3f / %.3f (tolerance %.1f)", path.nodes.size(), pts.size(),
          toCurve, toInput, tol);
    QVERIFY2(toCurve <= tol, qPrintable(QString::number(toCurve)));
    QVERIFY2(toInput <= tol, qPrintable(QString::number(toInput)));
    // A circle has no corners: every node is smooth (handles in line).
    for (const PathNode& n : path.nodes) {
        QVERIFY(n.in && n.out);
        const Point a = (*n.in - n.p).normalized(), b = (*n.out - n.p).normalized();
        QVERIFY(a.dot(b) < -0.999);
    }
}

void TestStrokeFit::openWaveFitsWithFewSegments()
{
    std::vector<Point> pts;
    for (int i = 0; i <= 300; ++i)
        pts.emplace_back(i, 40.0 * std::sin(i / 40.0) + 0.3 * jitter(i));
    const double tol = 1.0;
    const BezierPath path = fitStroke(pts, tol, false);
    QVERIFY(!path.closed);
    QVERIFY2(path.nodes.size() >= 2 && path.nodes.size() <= 7, qPrintable(QString::number(path.nodes.size())));
    QCOMPARE(path.nodes.front().p, pts.front());
    QCOMPARE(path.nodes.back().p, pts.back());
    const auto [toCurve, toInput] = deviations(path, pts, false);
    qInfo("wave: %zu nodes from %zu points, deviation %.3f / %.3f (tolerance %.1f)", path.nodes.size(), pts.size(),
          toCurve, toInput, tol);
    QVERIFY2(toCurve <= tol, qPrintable(QString::number(toCurve)));
    QVERIFY2(toInput <= tol, qPrintable(QString::number(toInput)));
}

void TestStrokeFit::cornerStaysACorner()
{
    // A V: down to (50, 0), then up.
    std::vector<Point> pts;
    for (int i = 0; i <= 50; ++i)
        pts.emplace_back(i, 50.0 - i);
    for (int i = 51; i <= 100; ++i)
        pts.emplace_back(i, i - 50.0);
    const BezierPath path = fitStroke(pts, 0.5, false);
    QVERIFY(path.nodes.size() <= 4);
    const auto corner = std::find_if(path.nodes.begin(), path.nodes.end(),
                                     [](const PathNode& n) { return (n.p - Point(50, 0)).norm() < 0.5; });
    QVERIFY(corner != path.nodes.end());
    const auto [toCurve, toInput] = deviations(path, pts, false);
    QVERIFY(toCurve <= 0.5 && toInput <= 0.5);
}

void TestStrokeFit::selfIntersectingStroke()
{
    // A figure eight, drawn once round (it crosses itself at the origin).
    std::vector<Point> pts;
    for (int i = 0; i < 160; ++i) {
        const double t = i * 2.0 * std::numbers::pi / 160.0;
        pts.emplace_back(80.0 * std::sin(t), 40.0 * std::sin(2.0 * t) + 0.3 * jitter(i));
    }
    for (bool closed : {true, false}) {
        const BezierPath path = fitStroke(pts, 1.5, closed);
        QVERIFY(path.nodes.size() >= 3 && path.nodes.size() <= 16);
        const auto [toCurve, toInput] = deviations(path, pts, closed);
        QVERIFY2(toCurve <= 1.5, qPrintable(QString::number(toCurve)));
        QVERIFY2(toInput <= 1.5, qPrintable(QString::number(toInput)));
    }
}

void TestStrokeFit::degenerateStrokes()
{
    QCOMPARE(fitStroke({}, 1.0, false).nodes.size(), std::size_t(0));
    QCOMPARE(fitStroke({Point(1, 1)}, 1.0, false).nodes.size(), std::size_t(1));
    // Repeated points are one point.
    QCOMPARE(fitStroke({Point(1, 1), Point(1, 1), Point(1, 1)}, 1.0, false).nodes.size(), std::size_t(1));
    const BezierPath line = fitStroke({Point(0, 0), Point(0, 0), Point(10, 0), Point(20, 0)}, 1.0, false);
    QCOMPARE(line.nodes.size(), std::size_t(2));
    QCOMPARE(line.nodes.back().p, Point(20, 0));
    // A closed stroke of two distinct points cannot enclose anything; it still comes back whole.
    QVERIFY(fitStroke({Point(0, 0), Point(10, 0)}, 1.0, true).nodes.size() <= 2);
}

void TestStrokeFit::smoothingTakesOutJitter()
{
    std::vector<Point> pts;
    for (int i = 0; i <= 100; ++i)
        pts.emplace_back(i, 2.0 * jitter(i));
    const std::vector<Point> smooth = smoothStroke(pts, 3, false);
    QCOMPARE(smooth.size(), pts.size());
    QCOMPARE(smooth.front(), pts.front());
    QCOMPARE(smooth.back(), pts.back());
    double before = 0.0, after = 0.0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
        before = std::max(before, std::abs(pts[i].y()));
        after = std::max(after, std::abs(smooth[i].y()));
    }
    QVERIFY2(after < 0.6 * before, qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(after)));
}

void TestStrokeFit::resamplingTakesEvenSteps()
{
    // Bunched then sparse, as a hand slowing and speeding up; closed, the long way back too.
    const std::vector<Point> pts{Point(0, 0), Point(0.1, 0), Point(0.2, 0), Point(10, 0), Point(10, 10)};
    const std::vector<Point> open = resampleStroke(pts, 1.0, false);
    QCOMPARE(open.front(), pts.front());
    QCOMPARE(open.back(), pts.back());
    QCOMPARE(open.size(), std::size_t(21)); // 20 steps of 1
    for (std::size_t i = 1; i < open.size(); ++i)
        QVERIFY(std::abs(polylineDistance(open[i], pts, false)) < 1e-12);
    const std::vector<Point> closed = resampleStroke(pts, 1.0, true);
    // 20 along the open part, then about 14 down the diagonal back to the start.
    QVERIFY2(closed.size() >= 33 && closed.size() <= 35, qPrintable(QString::number(closed.size())));
    for (std::size_t i = 0; i < closed.size(); ++i) {
        const double step = (closed[(i + 1) % closed.size()] - closed[i]).norm();
        QVERIFY2(step <= 1.1 && step > 0.6, qPrintable(QString::number(step)));
    }
}

QTEST_GUILESS_MAIN(TestStrokeFit)
#include "test_stroke_fit.moc"
