// sim::Animation (issue 25): constant, linear and Bézier segments, evaluated as a function of time.
#include "sim/animation.h"

#include <QTest>

#include <cmath>

using ks::sim::Animation;
using ks::sim::AnimationKey;
using ks::sim::Interpolation;

namespace {

AnimationKey key(double t, double v, Interpolation i = Interpolation::Linear)
{
    AnimationKey k;
    k.time = t;
    k.value = {v, 0.0, 0.0, 0.0};
    k.interpolation = i;
    return k;
}

double bezier(double p0, double p1, double p2, double p3, double u)
{
    const double w = 1.0 - u;
    return w * w * w * p0 + 3 * w * w * u * p1 + 3 * w * u * u * p2 + u * u * u * p3;
}

// The parameter at which the cubic's abscissa reaches x, by plain bisection (independent of the
// engine's Newton solver).
double bisect(double x0, double x1, double x2, double x3, double x)
{
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (bezier(x0, x1, x2, x3, mid) < x ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

class TestAnimation : public QObject
{
    Q_OBJECT

private slots:
    void linearFollowsTheLine()
    {
        Animation a;
        a.keys = {key(0, 0), key(60, 3)};
        for (int f = -5; f <= 65; ++f) {
            const double expected = std::clamp(3.0 * f / 60.0, 0.0, 3.0);
            QVERIFY2(std::abs(a.evaluate1(f) - expected) < 1e-12, qPrintable(QString::number(f)));
        }
        QCOMPARE(a.evaluate1(30.5), 3.0 * 30.5 / 60.0);
    }

    void vectorsKeyAllComponentsTogether()
    {
        Animation a;
        a.components = 3;
        AnimationKey k0 = key(0, 0), k1 = key(10, 0);
        k0.value = {1, 2, 3, 0};
        k1.value = {11, -2, 3, 0};
        a.keys = {k0, k1};
        const auto v = a.evaluate(5);
        QCOMPARE(v[0], 6.0);
        QCOMPARE(v[1], 0.0);
        QCOMPARE(v[2], 3.0);
    }

    void constantHoldsUntilTheNextKey()
    {
        Animation a;
        a.keys = {key(0, 1, Interpolation::Constant), key(10, 5, Interpolation::Constant), key(20, 2)};
        QCOMPARE(a.evaluate1(-1), 1.0);
        QCOMPARE(a.evaluate1(0), 1.0);
        QCOMPARE(a.evaluate1(9.999), 1.0);
        QCOMPARE(a.evaluate1(10), 5.0);
        QCOMPARE(a.evaluate1(19.5), 5.0);
        QCOMPARE(a.evaluate1(20), 2.0);
        QCOMPARE(a.evaluate1(1000), 2.0);
    }

    void singleKeyIsConstant()
    {
        Animation a;
        a.keys = {key(7, 4)};
        QCOMPARE(a.evaluate1(0), 4.0);
        QCOMPARE(a.evaluate1(100), 4.0);
    }

    // Handles at a third of the segment make the abscissa linear in u: the curve is then the
    // analytic cubic y(t / 60) itself.
    void bezierEaseMatchesTheAnalyticCubic()
    {
        Animation a;
        AnimationKey k0 = key(0, 0, Interpolation::Bezier), k1 = key(60, 3);
        k0.out = {20.0, {0.0, 0, 0, 0}};   // ease out of the first key (flat)
        k1.in = {-20.0, {0.5, 0, 0, 0}};   // arrive with a slope
        a.keys = {k0, k1};
        for (int i = 0; i < 20; ++i) {
            const double t = 60.0 * (i + 0.5) / 20.0;
            const double expected = bezier(0.0, 0.0, 3.5, 3.0, t / 60.0);
            QVERIFY2(std::abs(a.evaluate1(t) - expected) < 1e-9,
                     qPrintable(QStringLiteral("t %1: %2 vs %3").arg(t).arg(a.evaluate1(t)).arg(expected)));
        }
    }

    // The After Effects ease (handles of 40% and 60% influence, flat): x(u) is not linear; the
    // value at t is the cubic at the parameter solving x(u) = t.
    void bezierEaseInOutIsSolvedForTime()
    {
        Animation a;
        AnimationKey k0 = key(0, 0, Interpolation::Bezier), k1 = key(60, 3);
        k0.out = {24.0, {}};
        k1.in = {-36.0, {}};
        a.keys = {k0, k1};
        for (int i = 0; i < 20; ++i) {
            const double t = 60.0 * (i + 0.5) / 20.0;
            const double u = bisect(0.0, 24.0, 24.0, 60.0, t);
            const double expected = bezier(0.0, 0.0, 3.0, 3.0, u);
            QVERIFY2(std::abs(a.evaluate1(t) - expected) < 1e-9,
                     qPrintable(QStringLiteral("t %1: %2 vs %3").arg(t).arg(a.evaluate1(t)).arg(expected)));
        }
        // An ease in-out: slow at both ends, monotone.
        double previous = -1.0;
        for (int f = 0; f <= 60; ++f) {
            const double v = a.evaluate1(f);
            QVERIFY(v >= previous);
            previous = v;
        }
        QVERIFY(a.evaluate1(3) < 3.0 * 3.0 / 60.0); // below the straight line near the start
    }

    // A handle longer than its segment is clamped to it (its tangent kept): the curve stays a
    // function of time, equal to the one with the clamped handle.
    void longHandlesAreClampedToTheSegment()
    {
        Animation longer, clamped;
        AnimationKey k0 = key(0, 0, Interpolation::Bezier), k1 = key(10, 1);
        k0.out = {50.0, {5.0, 0, 0, 0}};
        k1.in = {-30.0, {-3.0, 0, 0, 0}};
        longer.keys = {k0, k1};
        k0.out = {10.0, {1.0, 0, 0, 0}};
        k1.in = {-10.0, {-1.0, 0, 0, 0}};
        clamped.keys = {k0, k1};
        QVERIFY(!longer.validate(-100, 100));
        for (int i = 0; i <= 100; ++i) {
            const double t = i * 0.1;
            QVERIFY(std::isfinite(longer.evaluate1(t)));
            QCOMPARE(longer.evaluate1(t), clamped.evaluate1(t));
        }
    }

    // The integral (an emitter's count at a keyed rate) is exact for every segment kind.
    void integralsAreExact()
    {
        Animation a;
        AnimationKey k0 = key(0, 1, Interpolation::Constant), k1 = key(10, 2), k2 = key(20, 4, Interpolation::Bezier),
                     k3 = key(40, 0);
        k2.out = {6.0, {3.0, 0, 0, 0}};
        k3.in = {-12.0, {1.0, 0, 0, 0}};
        a.keys = {k0, k1, k2, k3};
        // Reference: the midpoint rule with a fine step on evaluate().
        auto numeric = [&](double lo, double hi) {
            const int n = 200000;
            double sum = 0.0;
            for (int i = 0; i < n; ++i)
                sum += a.evaluate1(lo + (hi - lo) * (i + 0.5) / n);
            return sum * (hi - lo) / n;
        };
        QVERIFY(std::abs(a.integral(0, 10) - 10.0) < 1e-12);
        QVERIFY(std::abs(a.integral(10, 20) - 30.0) < 1e-12);
        for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{{-5, 0}, {0, 50}, {3, 27.5}, {21, 39}, {25, 60}}) {
            const double exact = a.integral(lo, hi), approx = numeric(lo, hi);
            QVERIFY2(std::abs(exact - approx) < 1e-6 * std::max(1.0, std::abs(exact)),
                     qPrintable(QStringLiteral("[%1, %2]: %3 vs %4").arg(lo).arg(hi).arg(exact).arg(approx)));
        }
        QCOMPARE(a.lowerBound(), 0.0);
        a.keys[3].in = {-12.0, {-5.0, 0, 0, 0}}; // the control value 0 - 5 lies below 0
        QCOMPARE(a.lowerBound(), -5.0);
    }

    void solverIsExactAtTheEnds()
    {
        QCOMPARE(ks::sim::solveBezierParameter(0, 10, 10, 10, 0), 0.0);
        QCOMPARE(ks::sim::solveBezierParameter(0, 10, 10, 10, 10), 1.0);
        // Stationary abscissa at the middle (handles of full length): still solved.
        const double u = ks::sim::solveBezierParameter(0, 10, 0, 10, 5);
        QVERIFY(std::abs(bezier(0, 10, 0, 10, u) - 5) < 1e-9);
    }

    void validationNamesTheKey()
    {
        Animation a;
        a.keys = {key(0, 0), key(10, 1), key(10, 2)};
        auto p = a.validate(0, 5);
        QVERIFY(p);
        QCOMPARE(p->key, 2);
        QCOMPARE(p->field, std::string("frame"));

        a.keys = {key(0, 0), key(10, 7)};
        p = a.validate(0, 5);
        QVERIFY(p);
        QCOMPARE(p->key, 1);
        QCOMPARE(p->field, std::string("value"));

        a.keys = {key(0, 0), key(10, 5)};
        QVERIFY(!a.validate(0, 5));
        p = a.validate(0, 5, false, true);
        QVERIFY(p);

        a.keys = {key(0, 0, Interpolation::Bezier), key(10, 1)};
        a.keys[0].out.time = -1.0;
        p = a.validate(0, 5);
        QVERIFY(p);
        QCOMPARE(p->field, std::string("out"));
        a.keys[0].out.time = 1.0;
        a.keys[1].in.time = 1.0;
        p = a.validate(0, 5);
        QVERIFY(p);
        QCOMPARE(p->key, 1);
        QCOMPARE(p->field, std::string("in"));

        a.keys = {key(0, std::nan(""))};
        QVERIFY(a.validate(0, 5));
        a.keys.clear();
        QVERIFY(a.validate(0, 5));
    }

    void insertKeyKeepsTimeOrder()
    {
        Animation a;
        a.insertKey(key(10, 1));
        a.insertKey(key(0, 0));
        QCOMPARE(a.insertKey(key(5, 2)), std::size_t(1));
        QCOMPARE(a.insertKey(key(5, 3)), std::size_t(1));
        QCOMPARE(a.keys.size(), std::size_t(3));
        QCOMPARE(a.keys[1].value[0], 3.0);
        QCOMPARE(a.keyAt(10).value(), std::size_t(2));
        QVERIFY(!a.keyAt(11));
        const Animation steps = a.scaledTime(4.0);
        QCOMPARE(steps.keys[2].time, 40.0);
        QCOMPARE(steps.evaluate1(20.0), a.evaluate1(5.0));
    }
};

QTEST_GUILESS_MAIN(TestAnimation)
#include "test_animation.moc"
