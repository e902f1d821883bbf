#include "geometry/morph.h"
#include "geometry/morph_correspondence.h"
#include "geometry/sampling.h"
#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"
#include "geometry_test_shapes.h"

#include <QElapsedTimer>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>

using namespace ks::geometry;
using namespace ks::geometry::test;

namespace {

Shape one(Ring outer, std::vector<Ring> holes = {})
{
    return Shape{{PolygonWithHoles{std::move(outer), std::move(holes)}}};
}

/// Paper figure 9: a square and a triangle of about the same size around the same centre.
Shape square()
{
    return one(rect(-1, -1, 1, 1));
}
Shape triangle()
{
    return one(Ring{{Point(-1.3, -1), Point(1.3, -1), Point(0, 1.4)}});
}

double segmentDistance(const Point& p, const Point& a, const Point& b)
{
    const Point ab = b - a;
    const double f = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + f * ab)).norm();
}

double distanceToRing(const Point& p, const Ring& r)
{
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < r.points.size(); ++i)
        d = std::min(d, segmentDistance(p, r.points[i], r.points[(i + 1) % r.points.size()]));
    return d;
}

/// Every vertex of `got` lies on `want`'s boundary and every vertex of `want` is one of `got`'s.
bool sameRingUpToResampling(const Ring& got, const Ring& want)
{
    for (const Point& p : got.points) {
        if (distanceToRing(p, want) > 1e-9)
            return false;
    }
    for (const Point& w : want.points) {
        double d = std::numeric_limits<double>::infinity();
        for (const Point& p : got.points)
            d = std::min(d, (p - w).norm());
        if (d > 1e-9)
            return false;
    }
    return true;
}

/// An L (two arms of a 3 x 3 square) and a U (three arms of one): the corners fall at different
/// arc-length fractions, so equal-arc-length correspondence bends and stretches.
Shape shapeL()
{
    return one(Ring{{Point(0, 0), Point(3, 0), Point(3, 1), Point(1, 1), Point(1, 3), Point(0, 3)}});
}
Shape shapeU()
{
    return one(Ring{{Point(0, 0), Point(3, 0), Point(3, 3), Point(2, 3), Point(2, 1), Point(1, 1),
                     Point(1, 3), Point(0, 3)}});
}

} // namespace

class TestMorph : public QObject
{
    Q_OBJECT

private slots:
    void squareToTriangleEnds()
    {
        const Morph m(square(), triangle());
        const Shape b0 = m.at(0.0), b1 = m.at(1.0);
        QCOMPARE(b0.parts.size(), std::size_t(1));
        QCOMPARE(b1.parts.size(), std::size_t(1));
        QCOMPARE(b0.parts[0].outer.points.size(), b1.parts[0].outer.points.size());
        QVERIFY(b0.parts[0].outer.points.size() >= 96);
        QVERIFY(sameRingUpToResampling(b0.parts[0].outer, normalized(square()).parts[0].outer));
        QVERIFY(sameRingUpToResampling(b1.parts[0].outer, normalized(triangle()).parts[0].outer));
        QVERIFY(std::isfinite(m.work()) && m.work() > 0.0);
    }

    void squareToTriangleInBetweenIsSimple()
    {
        const Morph m(square(), triangle());
        const double a0 = area(square()), a1 = area(triangle());
        for (int k = 1; k <= 9; ++k) {
            const double t = 0.1 * k;
            const Shape b = m.at(t);
            try {
                normalized(b); // throws on any self-intersection
            } catch (const ShapeError& e) {
                QFAIL(qPrintable(QString("B(%1): %2").arg(t).arg(e.what())));
            }
            const double a = area(b);
            QVERIFY2(a >= std::min(a0, a1) - 1e-9 && a <= std::max(a0, a1) + 1e-9,
                     qPrintable(QString("area of B(%1) = %2, ends %3 and %4").arg(t).arg(a).arg(a0).arg(a1)));
        }
    }

    void carryEndsAtTheAnchoredPointAndStartsInTheSource()
    {
        const Morph m(square(), triangle());
        const ShapeSampler src(square());
        const ShapeSampler mid(m.at(0.5));
        const auto points = ShapeSampler(triangle()).sample(2000, SamplingMethod::UniformRandom, 3);
        for (const Point& p : points) {
            const MorphAnchor a = m.anchor(p);
            QVERIFY((m.carry(a, 1.0) - p).norm() < 1e-5);
            const Point s = m.carry(a, 0.0);
            QVERIFY2(src.contains(s) || src.distanceToBoundary(s) < 1e-5,
                     qPrintable(QString("(%1, %2) -> (%3, %4)").arg(p.x()).arg(p.y()).arg(s.x()).arg(s.y())));
            // B(t) carries the point inside (or on) the in-between boundary.
            const Point h = m.carry(a, 0.5);
            QVERIFY(mid.contains(h) || mid.distanceToBoundary(h) < 1e-5);
        }
        // A hair outside the target still anchors, to the closest triangle.
        const Point outside(0.0, -1.0 - 1e-7);
        QVERIFY((m.carry(m.anchor(outside), 1.0) - outside).norm() < 1e-5);
    }

    void anchorsOnACurvedTargetStayExact()
    {
        // A 128-gon resampled to 96 vertices: its sampled points lie a hair outside the chords, next
        // to sliver triangles of near-collinear boundary vertices; they must still carry back exactly.
        Shape blocks;
        for (int i = 0; i < 3; ++i)
            blocks.parts.push_back(PolygonWithHoles{rect(10.0 * i, -5, 10.0 * i + 7, 5),
                                                    {rect(10.0 * i + 2, -3, 10.0 * i + 5, 3)}});
        const Shape ball = one(circle({13.5, 0}, 8, 128));
        const Morph m(blocks, ball);
        for (const Point& p : ShapeSampler(ball).sample(20000, SamplingMethod::UniformRandom, 8))
            QVERIFY((m.carry(m.anchor(p), 1.0) - p).norm() < 1e-5);
        // Far outside: no extrapolation, a finite point on the target.
        const Point far = m.carry(m.anchor(Point(1e4, -3e4)), 1.0);
        QVERIFY(far.allFinite());
        QVERIFY(ShapeSampler(m.at(1.0)).distanceToBoundary(far) < 1e-9);
        QVERIFY(m.carry(m.anchor(Point(std::nan(""), 0.0)), 0.5).allFinite());
    }

    void dynamicProgrammingBeatsEqualArcLength()
    {
        const MorphWorkWeights w;
        const auto l = resampleRing(normalized(shapeL()).parts[0].outer.points, 96);
        const auto u = resampleRing(normalized(shapeU()).parts[0].outer.points, 96);
        QElapsedTimer timer;
        timer.start();
        const RingCorrespondence c = correspondRings(l, u, w);
        qInfo("correspondence of two 96-vertex rings: %lld ms", static_cast<long long>(timer.elapsed()));
        QCOMPARE(c.source.size(), c.target.size());
        double naive = std::numeric_limits<double>::infinity();
        for (int r = 0; r < 96; ++r)
            naive = std::min(naive, diagonalWork(l, u, r, w));
        qInfo("L -> U work: DP %.4f, best equal-arc-length %.4f, start-to-start %.4f", c.work, naive,
              diagonalWork(l, u, 0, w));
        QVERIFY(c.work < naive);
        QVERIFY(c.work < 0.9 * diagonalWork(l, u, 0, w));
        QCOMPARE(Morph(shapeL(), shapeU()).work(), c.work);
    }

    void workDoesNotDependOnSamples()
    {
        // Stretching is measured against the perimeter, not the sample spacing, so a finer
        // resampling finds the same correspondence at about the same work (and still beats naive).
        const double coarse = Morph(shapeL(), shapeU(), MorphDef{96, 1.0, 1.0}).work();
        const Morph fine(shapeL(), shapeU(), MorphDef{256, 1.0, 1.0});
        QVERIFY2(std::abs(fine.work() - coarse) < 0.05 * coarse,
                 qPrintable(QString("work %1 at 96 samples, %2 at 256").arg(coarse).arg(fine.work())));
        QVERIFY(fine.at(0.0).parts[0].outer.points.size() >= 256);
        normalized(fine.at(0.5));
    }

    void twoPartsMatchByPosition()
    {
        // Target: the same layout three times larger and shifted, the parts swapped in order.
        const Shape src{{PolygonWithHoles{rect(0, 0, 1, 1), {}}, PolygonWithHoles{rect(4, 0, 5, 1), {}}}};
        const Shape dst{{PolygonWithHoles{Ring{{Point(112, 0), Point(115, 0), Point(113.5, 3)}}, {}},
                         PolygonWithHoles{Ring{{Point(100, 0), Point(103, 0), Point(101.5, 3)}}, {}}}};
        const Morph m(src, dst);
        const ShapeSampler left(one(rect(0, 0, 1, 1))), right(one(rect(4, 0, 5, 1)));
        const Point inLeft = m.carry(m.anchor(Point(101.5, 1)), 0.0);
        const Point inRight = m.carry(m.anchor(Point(113.5, 1)), 0.0);
        QVERIFY(left.contains(inLeft));
        QVERIFY(right.contains(inRight));
        QCOMPARE(m.at(0.5).parts.size(), std::size_t(2));
    }

    void ringWithHole()
    {
        const Shape src = one(rect(-2, -2, 2, 2), {rect(-1, -1, 1, 1)});
        const Shape dst = letterO();
        const Morph m(src, dst);
        for (int k = 0; k <= 10; ++k) {
            const Shape b = m.at(0.1 * k);
            QCOMPARE(b.parts.size(), std::size_t(1));
            QCOMPARE(b.parts[0].holes.size(), std::size_t(1));
            QVERIFY(area(normalized(b)) > 0.0);
        }
        const ShapeSampler from(src);
        for (const Point& p : ShapeSampler(dst).sample(500, SamplingMethod::UniformRandom, 5)) {
            const Point s = m.carry(m.anchor(p), 0.0);
            QVERIFY(from.contains(s) || from.distanceToBoundary(s) < 1e-5);
        }
    }

    void onePartToTwoGrowsFromAPoint()
    {
        const Shape src = one(rect(-1, -1, 1, 1));
        // The big left part is nearer the source's place in the normalised frames (-0.25 vs 0.44).
        const Shape dst{
            {PolygonWithHoles{rect(-5, -2, -1, 2), {}}, PolygonWithHoles{rect(2, -0.5, 3, 0.5), {}}}};
        const Morph m(src, dst);
        QCOMPARE(m.at(0.0).parts.size(), std::size_t(1));
        QCOMPARE(m.at(0.5).parts.size(), std::size_t(2));
        QCOMPARE(m.at(1.0).parts.size(), std::size_t(2));
        // The small part grows from the centroid of the source (the nearest part on the other side).
        QVERIFY(m.carry(m.anchor(Point(2.5, 0.2)), 0.0).norm() < 1e-5);
        // The big one morphs from the square.
        const ShapeSampler from(src);
        QVERIFY(from.contains(m.carry(m.anchor(Point(-3, 1)), 0.0)));
        for (const PolygonWithHoles& part : m.at(0.5).parts)
            QVERIFY(std::abs(signedArea(part.outer)) > 0.0);

        // And back: the small part shrinks to the centroid of the square, it is gone at t = 1.
        const Morph back(dst, src);
        QCOMPARE(back.at(0.0).parts.size(), std::size_t(2));
        QCOMPARE(back.at(1.0).parts.size(), std::size_t(1));
        QVERIFY(normalized(back.at(0.7)).parts.size() == 2);
    }

    void holeAppearsFromAPoint()
    {
        const Morph m(one(rect(-2, -2, 2, 2)), one(rect(-2, -2, 2, 2), {rect(0, 0, 1, 1)}));
        QCOMPARE(m.at(0.0).parts[0].holes.size(), std::size_t(0));
        QCOMPARE(m.at(0.5).parts[0].holes.size(), std::size_t(1));
        QCOMPARE(m.at(1.0).parts[0].holes.size(), std::size_t(1));
        normalized(m.at(0.5));
    }

    void touchingRingsInTheTarget()
    {
        // A hole whose corner touches the outer boundary (validation accepts it; glyphs have them).
        const Shape dst = one(rect(0, 0, 4, 4), {Ring{{Point(2, 0), Point(1, 2), Point(3, 2)}}});
        const Morph m(one(rect(0, 0, 4, 4)), dst);
        const ShapeSampler target(dst), from(one(rect(0, 0, 4, 4)));
        for (const Point& p : target.sample(2000, SamplingMethod::UniformRandom, 4)) {
            const MorphAnchor a = m.anchor(p);
            QVERIFY((m.carry(a, 1.0) - p).norm() < 1e-5);
            const Point s = m.carry(a, 0.0);
            QVERIFY(from.contains(s) || from.distanceToBoundary(s) < 1e-5);
        }
    }

    void invalidShapesThrow()
    {
        const Shape bowTie = one(Ring{{Point(0, 0), Point(1, 1), Point(1, 0), Point(0, 1)}});
        try {
            Morph(bowTie, square());
            QFAIL("no ShapeError for an invalid source");
        } catch (const ShapeError& e) {
            QVERIFY2(QString(e.what()).startsWith("source: part 0 outer"), e.what());
        }
        try {
            Morph(square(), Shape{});
            QFAIL("no ShapeError for an empty target");
        } catch (const ShapeError& e) {
            QVERIFY2(QString(e.what()).startsWith("target:"), e.what());
        }
        QVERIFY_THROWS_EXCEPTION(ShapeError, Morph(square(), triangle(), MorphDef{4, 1.0, 1.0}));
        QVERIFY_THROWS_EXCEPTION(ShapeError, Morph(square(), triangle(), MorphDef{96, -1.0, 1.0}));
    }

    void deterministic()
    {
        const Morph a(letterB(), letter8()), b(letterB(), letter8());
        const Shape sa = a.at(0.37), sb = b.at(0.37);
        QCOMPARE(sa.parts.size(), sb.parts.size());
        for (std::size_t p = 0; p < sa.parts.size(); ++p)
            QVERIFY(sa.parts[p].outer.points == sb.parts[p].outer.points);
        const MorphAnchor x = a.anchor(Point(1, 1)), y = b.anchor(Point(1, 1));
        QCOMPARE(x.triangle, y.triangle);
        QVERIFY(a.carry(x, 0.2) == b.carry(y, 0.2));
    }
};

QTEST_GUILESS_MAIN(TestMorph)
#include "test_morph.moc"
