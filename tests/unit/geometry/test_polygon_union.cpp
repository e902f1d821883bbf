// geometry::filledUnion: fill rules on self-crossing rings, unions of overlapping areas, clipping,
// and the segment limit and work budget that keep a hostile path from taking minutes.

#include "geometry/polygon_union.h"
#include "geometry/shape_error.h"

#include <QElapsedTimer>
#include <QtTest>

#include <cmath>

using namespace ks::geometry;

namespace {

Ring square(double x0, double y0, double side)
{
    return Ring{{{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}};
}

/// A star polygon: `n` vertices on a circle, each joined to the one `step` places on.
Ring star(int n, int step)
{
    Ring r;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * static_cast<double>((static_cast<long long>(i) * step) % n) / n;
        r.points.emplace_back(std::cos(a), std::sin(a));
    }
    return r;
}

Bounds noClip()
{
    return Bounds{};
}

} // namespace

class TestPolygonUnion : public QObject
{
    Q_OBJECT

private slots:
    void overlappingSquaresMerge()
    {
        const UnionResult u = filledUnion({FilledRings{{square(0, 0, 2)}}, FilledRings{{square(1, 1, 2)}}}, noClip());
        QCOMPARE(u.shape.parts.size(), std::size_t(1));
        QVERIFY(u.shape.parts[0].holes.empty());
        QCOMPARE(area(u.shape), 7.0);
        QVERIFY(!u.clipped);
    }

    void fillRulesOfAPentagram()
    {
        // {5/2}: the centre pentagon has winding 2 (filled by non-zero, empty by even-odd).
        const Ring pentagram = star(5, 2);
        const UnionResult nonZero = filledUnion({FilledRings{{pentagram}, FillRule::NonZero}}, noClip());
        const UnionResult evenOdd = filledUnion({FilledRings{{pentagram}, FillRule::EvenOdd}}, noClip());
        QCOMPARE(nonZero.shape.parts.size(), std::size_t(1));
        QVERIFY(nonZero.shape.parts[0].holes.empty());
        QVERIFY(area(evenOdd.shape) < area(nonZero.shape));
        // Even-odd leaves five triangles that touch the hole only at points.
        const double inner = area(nonZero.shape) - area(evenOdd.shape);
        QVERIFY(inner > 0.1);
    }

    void holeByEvenOddAndOppositeWinding()
    {
        Ring inner = square(1, 1, 1);
        const UnionResult evenOdd = filledUnion({FilledRings{{square(0, 0, 3), inner}, FillRule::EvenOdd}}, noClip());
        QCOMPARE(evenOdd.shape.parts.size(), std::size_t(1));
        QCOMPARE(evenOdd.shape.parts[0].holes.size(), std::size_t(1));
        QCOMPARE(area(evenOdd.shape), 8.0);
        // Same orientation under non-zero: winding 2 inside, no hole.
        const UnionResult sameWay = filledUnion({FilledRings{{square(0, 0, 3), inner}}}, noClip());
        QCOMPARE(area(sameWay.shape), 9.0);
        std::reverse(inner.points.begin(), inner.points.end());
        const UnionResult opposite = filledUnion({FilledRings{{square(0, 0, 3), inner}}}, noClip());
        QCOMPARE(area(opposite.shape), 8.0);
    }

    void clipsToTheRectangle()
    {
        Bounds clip;
        clip.min = {0, 0};
        clip.max = {1, 1};
        clip.empty = false;
        const UnionResult u = filledUnion({FilledRings{{square(0.5, 0.5, 1)}}}, clip);
        QVERIFY(u.clipped);
        QCOMPARE(area(u.shape), 0.25);
        QVERIFY(!filledUnion({FilledRings{{square(0.25, 0.25, 0.5)}}}, clip).clipped);
    }

    void workIsBounded()
    {
        // 3001 chords, each crossing about two thirds of the others: ~3M crossings, far beyond the
        // work budget; the sweep stops once it is spent and the input is refused.
        QElapsedTimer timer;
        timer.start();
        QString message;
        try {
            filledUnion({FilledRings{{star(3001, 1001)}, FillRule::EvenOdd}}, noClip());
        } catch (const ShapeError& e) {
            message = QString::fromUtf8(e.what());
        }
        qInfo("refused in %lld ms: %s", static_cast<long long>(timer.elapsed()), qPrintable(message));
        QVERIFY2(message.contains(QString::number(kMaxUnionWork)), qPrintable(message));
        QVERIFY(!message.contains('\n'));
    }

    void segmentLimit()
    {
        // One segment over the documented limit: refused before any sweep, naming the limit.
        Ring circle;
        const std::size_t n = kMaxUnionSegments + 1;
        for (std::size_t i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
            circle.points.emplace_back(std::cos(a), std::sin(a));
        }
        QString message;
        try {
            filledUnion({FilledRings{{circle}}}, noClip());
        } catch (const ShapeError& e) {
            message = QString::fromUtf8(e.what());
        }
        QVERIFY2(message.contains(QString::number(kMaxUnionSegments)), qPrintable(message));
    }

    void manyCrossingsWithinTheBudget()
    {
        // 151 chords, ~7k crossings, and 301 chords, ~30k: both fill, even-odd and nonzero.
        const UnionResult u = filledUnion({FilledRings{{star(151, 51)}, FillRule::EvenOdd}}, noClip());
        QVERIFY(area(u.shape) > 0.1);
        const UnionResult v = filledUnion({FilledRings{{star(301, 100)}, FillRule::NonZero}}, noClip());
        // Nonzero fills the whole star polygon: every point inside the inner circle is wound.
        QVERIFY(area(v.shape) > 0.5 * M_PI * 0.25);
    }

    void eachAreaKeepsItsOwnRule()
    {
        // All areas share one arrangement, but each is filled by its own winding and rule: the
        // even-odd hole of the first (inner square wound the same way) stays open although a
        // nonzero square elsewhere and a nonzero square over the hole's corner are in the union.
        const FilledRings holed{{square(0, 0, 3), square(1, 1, 1)}, FillRule::EvenOdd};
        const FilledRings far{{square(10, 10, 1)}, FillRule::NonZero};
        const FilledRings corner{{square(1.5, 1.5, 1)}, FillRule::NonZero};
        QCOMPARE(area(filledUnion({holed, far}, noClip()).shape), 8.0 + 1.0);
        // The corner square covers [1.5, 2.5]^2: a quarter of it is in the hole.
        QCOMPARE(area(filledUnion({holed, far, corner}, noClip()).shape), 8.0 + 1.0 + 0.25);
    }
};

QTEST_GUILESS_MAIN(TestPolygonUnion)
#include "test_polygon_union.moc"
