// geometry::booleanOf: union, difference, intersection and exclusion of drawn shapes. Areas against
// the analytic ones (overlapping unit squares, concentric circles) and against CGAL's own exact
// area of the same polygon sets; a path that survives whole keeps its Bézier nodes.

#include "geometry/bezier_path.h"
#include "geometry/path_booleans.h"
#include "geometry/shape_error.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks::geometry;

namespace {

BezierShape square(double x0, double y0, double x1, double y1)
{
    BezierShape s;
    s.paths.push_back(roundedRectPath({x0, y0}, {x1, y1}, 0.0));
    return s;
}

BezierShape circle(Point c, double r)
{
    BezierShape s;
    s.paths.push_back(ellipsePath(c, r, r));
    return s;
}

double areaOf(const BezierShape& s)
{
    return s.paths.empty() ? 0.0 : area(fillOf(s));
}

/// CGAL's own: the same flattened fills as Polygon_set_2 operations, their exact area summed.
double cgalArea(BooleanOp op, const std::vector<BezierShape>& operands)
{
    using K = CGAL::Epeck;
    using Set = CGAL::Polygon_set_2<K>;
    const auto setOf = [](const Shape& shape) {
        Set set;
        for (const auto& part : shape.parts) {
            Set::Polygon_2 outer;
            for (const Point& p : part.outer.points)
                outer.push_back(K::Point_2(p.x(), p.y()));
            if (outer.is_clockwise_oriented())
                outer.reverse_orientation();
            Set::Polygon_with_holes_2 pwh(outer);
            for (const Ring& h : part.holes) {
                Set::Polygon_2 hole;
                for (const Point& p : h.points)
                    hole.push_back(K::Point_2(p.x(), p.y()));
                if (hole.is_counterclockwise_oriented())
                    hole.reverse_orientation();
                pwh.add_hole(hole);
            }
            set.join(pwh);
        }
        return set;
    };
    Set result = setOf(fillOf(operands[0]));
    for (std::size_t i = 1; i < operands.size(); ++i) {
        const Set other = setOf(fillOf(operands[i]));
        if (op == BooleanOp::Union)
            result.join(other);
        else if (op == BooleanOp::Difference)
            result.difference(other);
        else if (op == BooleanOp::Intersection)
            result.intersection(other);
        else
            result.symmetric_difference(other);
    }
    std::vector<Set::Polygon_with_holes_2> polygons;
    result.polygons_with_holes(std::back_inserter(polygons));
    K::FT total = 0;
    for (const auto& pwh : polygons) {
        total += pwh.outer_boundary().area();
        for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
            total += h->area(); // clockwise: negative
    }
    return CGAL::to_double(total);
}

int curvedPaths(const BezierShape& s)
{
    int n = 0;
    for (const auto& p : s.paths)
        n += std::any_of(p.nodes.begin(), p.nodes.end(), [](const PathNode& node) { return node.in || node.out; });
    return n;
}

} // namespace

class TestPathBooleans : public QObject
{
    Q_OBJECT

private slots:
    void overlappingUnitSquares()
    {
        const BezierShape a = square(0.0, 0.0, 1.0, 1.0);
        const BezierShape b = square(0.5, 0.0, 1.5, 1.0);
        QCOMPARE(areaOf(booleanOf(BooleanOp::Union, {a, b})), 1.5);
        QCOMPARE(areaOf(booleanOf(BooleanOp::Difference, {a, b})), 0.5);
        QCOMPARE(areaOf(booleanOf(BooleanOp::Difference, {b, a})), 0.5);
        QCOMPARE(areaOf(booleanOf(BooleanOp::Intersection, {a, b})), 0.5);
        QCOMPARE(areaOf(booleanOf(BooleanOp::Exclusion, {a, b})), 1.0);
        // Exclusion of two overlapping squares: two parts.
        QCOMPARE(booleanOf(BooleanOp::Exclusion, {a, b}).paths.size(), std::size_t(2));
        // Disjoint: nothing in common.
        QVERIFY(booleanOf(BooleanOp::Intersection, {a, square(2.0, 0.0, 3.0, 1.0)}).paths.empty());
    }

    void areasMatchCgal()
    {
        const BezierShape disk = circle({0.0, 0.0}, 1.0);
        const BezierShape box = square(0.2, -0.5, 2.0, 0.5);
        const BezierShape small = circle({1.5, 0.0}, 0.7);
        for (BooleanOp op : {BooleanOp::Union, BooleanOp::Difference, BooleanOp::Intersection, BooleanOp::Exclusion}) {
            const std::vector<BezierShape> operands{disk, box, small};
            // The exact result (polygons) against CGAL's own area of the same sets.
            std::vector<Shape> fills;
            for (const BezierShape& b : operands)
                fills.push_back(fillOf(b));
            const double exact = area(booleanFill(op, fills));
            const double cgal = cgalArea(op, operands);
            QVERIFY2(std::abs(exact - cgal) <= 1e-9 * std::abs(cgal),
                     qPrintable(QStringLiteral("op %1: %2 vs CGAL %3").arg(int(op)).arg(exact, 0, 'g', 17).arg(cgal, 0, 'g', 17)));
            QVERIFY(exact > 0.1);
            // The drawn result keeps the arcs that come through whole and is flattened again for
            // its target, at its own tolerance: the same area to the flattening's 1e-4.
            const double drawn = areaOf(booleanOf(op, operands));
            QVERIFY2(std::abs(drawn - cgal) <= 1e-3 * std::abs(cgal),
                     qPrintable(QStringLiteral("op %1: drawn %2 vs CGAL %3").arg(int(op)).arg(drawn).arg(cgal)));
        }
    }

    void ringOfCirclesAnalytic()
    {
        // A disk minus a concentric one: an annulus, pi (R^2 - r^2) to the flattening (3.4e-4).
        const BezierShape big = circle({0.0, 0.0}, 1.0);
        const BezierShape hole = circle({0.0, 0.0}, 0.5);
        const BezierShape ring = booleanOf(BooleanOp::Difference, {big, hole});
        const double want = std::numbers::pi * (1.0 - 0.25);
        QVERIFY2(std::abs(areaOf(ring) - want) / want < 1e-3, qPrintable(QString::number(areaOf(ring))));
        // Both circles survive whole: their four Bézier nodes each, not a polyline.
        QCOMPARE(ring.paths.size(), std::size_t(2));
        QCOMPARE(curvedPaths(ring), 2);
        QVERIFY(ring.paths[0] == big.paths[0] || ring.paths[1] == big.paths[0]);
        QVERIFY(ring.paths[0] == hole.paths[0] || ring.paths[1] == hole.paths[0]);
        QCOMPARE(ring.rule, FillRule::EvenOdd);
    }

    void survivorsKeepCurves()
    {
        // Two disjoint circles and a square overlapping neither: all three come through whole.
        const BezierShape a = circle({0.0, 0.0}, 0.5);
        const BezierShape b = circle({2.0, 0.0}, 0.5);
        const BezierShape c = square(-0.5, 1.0, 0.5, 2.0);
        const BezierShape u = booleanOf(BooleanOp::Union, {a, b, c});
        QCOMPARE(u.paths.size(), std::size_t(3));
        QCOMPARE(curvedPaths(u), 2);
        for (const BezierPath& p : u.paths)
            QVERIFY(p == a.paths[0] || p == b.paths[0] || p.nodes.size() == 4);
        // Overlapping ones keep the arcs that are not cut: of each circle's four quarter arcs the
        // three away from the other circle; the cut ones are corner nodes along the flattening.
        const BezierShape v = booleanOf(BooleanOp::Union, {a, circle({0.5, 0.0}, 0.5)});
        QCOMPARE(v.paths.size(), std::size_t(1));
        int withHandles = 0;
        for (const PathNode& n : v.paths[0].nodes)
            withHandles += n.in || n.out;
        // Quarter arcs whole: circle a's at x <= 0 (two) and circle b's at x >= 0.5 (two), both
        // ends of each with a handle: 3 nodes per pair of arcs, 6 in all.
        QCOMPARE(withHandles, 6);
        // Two circles of radius r = 0.5 at distance d = 0.5 overlap by 2 r^2 acos(d / 2r) - d/2 sqrt(4r^2 - d^2).
        const double lens = 2.0 * 0.25 * std::acos(0.5) - 0.25 * std::sqrt(1.0 - 0.25);
        const double want = 2.0 * std::numbers::pi * 0.25 - lens;
        QVERIFY2(std::abs(areaOf(v) - want) / want < 1e-3, qPrintable(QString::number(areaOf(v))));
    }

    void mappedIsExact()
    {
        const BezierShape a = circle({0.0, 0.0}, 1.0);
        const Affine m{2.0, 0.0, 1.0, 0.0, 2.0, -1.0};
        const BezierShape b = mapped(a, m);
        QVERIFY(b.paths[0].nodes[0].p == Point(3.0, -1.0));
        QVERIFY(std::abs(areaOf(b) - 4.0 * areaOf(a)) < 1e-9);
    }

    void refusesBadOperands()
    {
        QVERIFY_THROWS_EXCEPTION(ShapeError, booleanOf(BooleanOp::Union, {}));
        QVERIFY_THROWS_EXCEPTION(ShapeError, booleanOf(BooleanOp::Union, {BezierShape{}}));
    }
};

QTEST_GUILESS_MAIN(TestPathBooleans)
#include "test_path_booleans.moc"
