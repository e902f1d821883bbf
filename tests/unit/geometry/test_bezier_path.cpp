// geometry::BezierPath: flattening within its tolerance, the exact Bézier circle and rounded
// rectangle, de Casteljau splits that keep the curve, and corner paths that give back the polygons
// they were made from.

#include "geometry/bezier_path.h"
#include "geometry/shape_validation.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks::geometry;

namespace {

/// Distance from p to the segment ab.
double segmentDistance(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    return (a + t * ab - p).norm();
}

/// Largest distance from the curve (densely sampled) to the polyline.
double deviation(const BezierPath& path, const std::vector<Point>& poly)
{
    double worst = 0.0;
    for (int i = 0; i < segmentCount(path); ++i) {
        const CubicSegment s = segment(path, i);
        for (int k = 0; k <= 2000; ++k) {
            const Point p = pointAt(s, k / 2000.0);
            double d = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < poly.size(); ++j)
                d = std::min(d, segmentDistance(p, poly[j], poly[(j + 1) % poly.size()]));
            worst = std::max(worst, d);
        }
    }
    return worst;
}

/// The analytic area of a closed cubic path (Green's theorem on each cubic, exact for polynomials).
double bezierArea(const BezierPath& path)
{
    double a = 0.0;
    for (int i = 0; i < segmentCount(path); ++i) {
        const CubicSegment s = segment(path, i);
        // 20-point Gauss would do; a fine midpoint rule on x dy - y dx is exact enough here.
        constexpr int n = 20000;
        for (int k = 0; k < n; ++k) {
            const Point p = pointAt(s, (k + 0.5) / n);
            const Point q = pointAt(s, (k + 1.0) / n) - pointAt(s, double(k) / n);
            a += 0.5 * (p.x() * q.y() - p.y() * q.x());
        }
    }
    return a;
}

/// A heart of two cubic segments between a top notch and a bottom tip.
BezierPath heart()
{
    BezierPath h;
    h.nodes = {PathNode{{0.0, 0.5}, Point{-1.2, 1.3}, Point{1.2, 1.3}},
               PathNode{{0.0, -1.0}, Point{1.3, 0.1}, Point{-1.3, 0.1}}};
    return h;
}

} // namespace

class TestBezierPath : public QObject
{
    Q_OBJECT

private slots:
    void flatteningStaysWithinTolerance_data()
    {
        QTest::addColumn<double>("tolerance");
        QTest::newRow("coarse") << 1e-2;
        QTest::newRow("fine") << 1e-4;
    }
    void flatteningStaysWithinTolerance()
    {
        QFETCH(double, tolerance);
        const BezierPath h = heart();
        const std::vector<Point> poly = flatten(h, tolerance);
        QVERIFY(poly.size() > 4);
        QVERIFY2(deviation(h, poly) <= tolerance, qPrintable(QString::number(deviation(h, poly))));
        // The bound is not wildly pessimistic: a tenth of the tolerance would need more points.
        QVERIFY(flatten(h, tolerance / 10).size() > poly.size() * 2);
    }

    void bezierCircleAreaIsNearPiRSquared()
    {
        const double r = 3.0;
        const BezierPath c = ellipsePath({1.0, -2.0}, r, r);
        QCOMPARE(c.nodes.size(), std::size_t(4));
        // The kappa circle is known to bulge by at most 0.027% of r; its area is pi r^2 within 0.1%.
        const double exact = std::numbers::pi * r * r;
        QVERIFY(std::abs(bezierArea(c) - exact) / exact < 1e-3);
        // Its filled (flattened) area matches the curve's own area: the chords lose at most
        // perimeter * tolerance, here 2 pi r * 1e-4 * diagonal / (pi r^2) = 5.7e-4 of it.
        BezierShape s;
        s.paths = {c};
        const double filled = area(fillOf(s));
        const double relative = std::abs(filled - bezierArea(c)) / bezierArea(c);
        QVERIFY2(relative < 5.7e-4, qPrintable(QString("%1 %2 %3").arg(relative).arg(filled, 0, 'g', 10).arg(bezierArea(c), 0, 'g', 10)));
        for (const PathNode& n : c.nodes)
            QVERIFY(std::abs((n.p - Point(1.0, -2.0)).norm() - r) < 1e-12);
    }

    void targetsDoNotDependOnScale()
    {
        // The tolerance is relative: a shape ten times bigger is cut into the same number of pieces.
        BezierShape small;
        small.paths = {heart()};
        BezierShape big = small;
        for (PathNode& n : big.paths[0].nodes) {
            n.p *= 10.0;
            *n.in *= 10.0;
            *n.out *= 10.0;
        }
        QCOMPARE(flatten(big.paths[0], flatnessFor(big)).size(), flatten(small.paths[0], flatnessFor(small)).size());
    }

    void roundedRectangleArea()
    {
        const BezierPath r = roundedRectPath({0.0, 0.0}, {4.0, 2.0}, 0.5);
        QCOMPARE(r.nodes.size(), std::size_t(8));
        const double exact = 4.0 * 2.0 - (4.0 - std::numbers::pi) * 0.25;
        QVERIFY(std::abs(bezierArea(r) - exact) / exact < 1e-4);
        const BezierPath plain = roundedRectPath({0.0, 0.0}, {4.0, 2.0}, 0.0);
        QCOMPARE(plain.nodes.size(), std::size_t(4));
        QCOMPARE(bezierArea(plain), 8.0);
    }

    void splitKeepsTheCurve()
    {
        BezierPath h = heart();
        const BezierPath before = h;
        const CubicSegment s = segment(before, 0);
        const int at = splitSegment(h, 0, 0.3);
        QCOMPARE(at, 1);
        QCOMPARE(h.nodes.size(), std::size_t(3));
        QVERIFY((h.nodes[1].p - pointAt(s, 0.3)).norm() < 1e-12);
        // Both halves trace the original: u in [0, 1] of the first half is t = 0.3 u.
        for (double u : {0.1, 0.5, 0.9}) {
            QVERIFY((pointAt(segment(h, 0), u) - pointAt(s, 0.3 * u)).norm() < 1e-12);
            QVERIFY((pointAt(segment(h, 1), u) - pointAt(s, 0.3 + 0.7 * u)).norm() < 1e-12);
        }
        QVERIFY(std::abs(bezierArea(h) - bezierArea(before)) < 1e-9);
        // A straight segment splits into two straight ones.
        BezierPath sq = roundedRectPath({0, 0}, {1, 1}, 0.0);
        splitSegment(sq, 0, 0.25);
        QCOMPARE(sq.nodes[1].p, Point(0.25, 0.0));
        QVERIFY(!sq.nodes[1].in && !sq.nodes[1].out);
        const SegmentHit hit = nearestOnPath(before, pointAt(s, 0.3) + Point(0.0, 1e-3));
        QCOMPARE(hit.segment, 0);
        QVERIFY(std::abs(hit.t - 0.3) < 1e-2);
    }

    void cornerPathsGiveBackThePolygons()
    {
        Shape polys;
        polys.parts.push_back({Ring{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}}, {Ring{{{1, 1}, {1, 3}, {3, 3}, {3, 1}}}}});
        polys.parts.push_back({Ring{{{5, 0}, {6, 0}, {5.5, 1}}}, {}});
        const BezierShape paths = pathsFrom(polys);
        QCOMPARE(paths.paths.size(), std::size_t(3));
        QCOMPARE(paths.rule, FillRule::EvenOdd);
        QCOMPARE(fillOf(paths), normalized(polys));
        // Holes turning the same way as their outer boundary are still holes under even-odd.
        Shape same = polys;
        std::reverse(same.parts[0].holes[0].points.begin(), same.parts[0].holes[0].points.end());
        QCOMPARE(area(fillOf(pathsFrom(same))), area(normalized(polys)));
    }

    void heartFillsByNonzero()
    {
        BezierShape s;
        s.paths = {heart()};
        const double a = area(fillOf(s));
        QVERIFY2(std::abs(a - std::abs(bezierArea(heart()))) / a < 5e-4, qPrintable(QString("%1 %2").arg(a).arg(bezierArea(heart()))));
        // Two overlapping circles fill as their union under nonzero, with a hole under even-odd.
        BezierShape two;
        two.paths = {ellipsePath({0, 0}, 1, 1), ellipsePath({1, 0}, 1, 1)};
        const double nonzero = area(fillOf(two));
        two.rule = FillRule::EvenOdd;
        const double evenOdd = area(fillOf(two));
        const double lens = 2.0 * std::acos(0.5) - 0.5 * std::sqrt(3.0);
        QVERIFY(std::abs(nonzero - (2 * std::numbers::pi - lens)) < 2e-3);
        QVERIFY(std::abs(evenOdd - (2 * std::numbers::pi - 2 * lens)) < 2e-3);
    }
};

QTEST_GUILESS_MAIN(TestBezierPath)
#include "test_bezier_path.moc"
