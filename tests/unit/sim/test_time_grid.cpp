#include "sim/time_grid.h"

#include <QTest>

#include <cmath>
#include <limits>

using ks::sim::TimeGrid;

class TestTimeGrid : public QObject
{
    Q_OBJECT

private slots:
    void stepLengthIsOneOverFpsTimesSubsteps()
    {
        const TimeGrid grid{24, 5};
        QCOMPARE(grid.stepSeconds(), 1.0 / 120.0);
        QCOMPARE(grid.frameToStep(10), std::int64_t(50));
        QCOMPARE(grid.stepToFrame(55), 11.0);
    }

    void framesOnTheGridMapToSteps()
    {
        const TimeGrid grid{30, 4};
        QCOMPARE(grid.stepOfFrame(12.0).value(), std::int64_t(48));
        QCOMPARE(grid.stepOfFrame(12.25).value(), std::int64_t(49));
        QCOMPARE(grid.stepOfFrame(-1.0).value(), std::int64_t(-4));
    }

    void framesOffTheGridAreRejected()
    {
        const TimeGrid grid{30, 4};
        QVERIFY(!grid.stepOfFrame(1.3).has_value());
        QVERIFY(!grid.stepOfFrame(std::numeric_limits<double>::quiet_NaN()).has_value());
        QVERIFY(!grid.stepOfFrame(std::numeric_limits<double>::infinity()).has_value());
        QVERIFY(!grid.stepOfFrame(1e300).has_value());
    }
};

QTEST_GUILESS_MAIN(TestTimeGrid)
#include "test_time_grid.moc"
