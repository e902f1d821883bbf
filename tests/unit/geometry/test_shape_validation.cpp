#include "geometry/shape_error.h"
#include "geometry/shape_validation.h"
#include "geometry_test_shapes.h"

#include <QTest>
#include <limits>

using namespace ks::geometry;
using namespace ks::geometry::test;

namespace {

QString errorOf(const Shape& s)
{
    try {
        normalized(s);
    } catch (const ShapeError& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

} // namespace

class TestShapeValidation : public QObject
{
    Q_OBJECT

private slots:
    void orientationIsNormalised()
    {
        Shape s{{PolygonWithHoles{rect(0, 0, 4, 4), {rect(1, 1, 2, 2)}}}};
        std::reverse(s.parts[0].outer.points.begin(), s.parts[0].outer.points.end()); // now CW
        const Shape n = normalized(s);
        QVERIFY(signedArea(n.parts[0].outer) > 0.0);
        QVERIFY(signedArea(n.parts[0].holes[0]) < 0.0);
        QCOMPARE(area(n), 15.0);
    }

    void duplicateAndCollinearVerticesAreDropped()
    {
        Ring r{{Point(0, 0), Point(0, 0), Point(2, 0), Point(4, 0), Point(4, 4), Point(4, 4), Point(0, 4),
                Point(0, 0)}};
        const Shape n = normalized(Shape{{PolygonWithHoles{r, {}}}});
        QCOMPARE(n.parts[0].outer.points.size(), std::size_t(4));
        QCOMPARE(area(n), 16.0);
    }

    void errors_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<QString>("expected");
        QTest::newRow("no parts") << 0 << "shape has no parts";
        QTest::newRow("too few vertices") << 1 << "part 0 outer: has 2 distinct vertices";
        QTest::newRow("zero area") << 2 << "part 0 outer: zero area";
        QTest::newRow("non-finite") << 3 << "part 0 hole 0: vertex 2 has a non-finite coordinate";
        QTest::newRow("self-intersection") << 4 << "part 1 outer: self-intersection near (1, 1)";
        QTest::newRow("hole outside") << 5 << "part 0 hole 0: lies outside its outer boundary";
        QTest::newRow("hole crosses outer") << 6 << "part 0 hole 0 crosses part 0 outer near (4, ";
        QTest::newRow("hole in hole") << 7 << "part 0 hole 1: lies inside hole 0";
        QTest::newRow("parts overlap") << 8 << "part 1 overlaps part 0";
        QTest::newRow("parts cross") << 9 << "part 0 outer crosses part 1 outer";
    }

    void errors()
    {
        QFETCH(int, kind);
        QFETCH(QString, expected);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        Shape s;
        switch (kind) {
        case 1:
            s = Shape{{PolygonWithHoles{Ring{{Point(0, 0), Point(1, 1), Point(1, 1)}}, {}}}};
            break;
        case 2:
            s = Shape{{PolygonWithHoles{Ring{{Point(0, 0), Point(1, 1), Point(2, 2)}}, {}}}};
            break;
        case 3:
            s = Shape{
                {PolygonWithHoles{rect(0, 0, 4, 4), {Ring{{Point(1, 1), Point(2, 1), Point(nan, 2)}}}}}};
            break;
        case 4:
            s = Shape{{PolygonWithHoles{rect(10, 10, 11, 11), {}},
                       PolygonWithHoles{Ring{{Point(0, 0), Point(2, 2), Point(2, 0), Point(0, 2)}}, {}}}};
            break;
        case 5:
            s = Shape{{PolygonWithHoles{rect(0, 0, 4, 4), {rect(5, 5, 6, 6)}}}};
            break;
        case 6:
            s = Shape{{PolygonWithHoles{rect(0, 0, 4, 4), {rect(3, 1, 5, 2)}}}};
            break;
        case 7:
            s = Shape{{PolygonWithHoles{rect(0, 0, 10, 10), {rect(1, 1, 9, 9), rect(3, 3, 4, 4)}}}};
            break;
        case 8:
            s = Shape{{PolygonWithHoles{rect(0, 0, 10, 10), {}}, PolygonWithHoles{rect(2, 2, 3, 3), {}}}};
            break;
        case 9:
            s = Shape{{PolygonWithHoles{rect(0, 0, 10, 10), {}}, PolygonWithHoles{rect(5, 5, 15, 15), {}}}};
            break;
        default:
            break;
        }
        const QString message = errorOf(s);
        QVERIFY2(message.startsWith(expected), qPrintable("got: " + message));
    }

    void touchingRingsAndIslandsAreAccepted()
    {
        // A hole whose corner touches the outer boundary, and an island inside a hole.
        Shape touching{{PolygonWithHoles{rect(0, 0, 4, 4), {Ring{{Point(0, 2), Point(2, 1), Point(2, 3)}}}}}};
        QCOMPARE(area(normalized(touching)), 16.0 - 2.0);
        QCOMPARE(normalized(ringWithIsland()).parts.size(), std::size_t(2));
    }
};

QTEST_GUILESS_MAIN(TestShapeValidation)
#include "test_shape_validation.moc"
