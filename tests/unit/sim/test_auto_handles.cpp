// sim/auto_handles.h: the automatic ("auto clamped") Bézier handles that new camera keys get.
#include "sim/auto_handles.h"

#include <QTest>

#include <cmath>
#include <vector>

using ks::sim::Animation;
using ks::sim::AnimationKey;
using ks::sim::Interpolation;

namespace {

/// A one-component Bézier animation through (times[i], values[i]) with automatic handles.
Animation smooth(const std::vector<double>& times, const std::vector<double>& values)
{
    Animation a;
    for (std::size_t i = 0; i < times.size(); ++i) {
        AnimationKey k;
        k.time = times[i];
        k.value = {values[i], 0.0, 0.0, 0.0};
        k.interpolation = Interpolation::Bezier;
        a.keys.push_back(k);
    }
    std::vector<double> all(times.begin(), times.end());
    ks::sim::refreshAutoHandles(a, all);
    return a;
}

/// The curve sampled every `step` between its first and last key.
std::vector<double> samples(const Animation& a, double step)
{
    std::vector<double> out;
    for (double t = a.keys.front().time; t <= a.keys.back().time; t += step)
        out.push_back(a.evaluate1(t));
    return out;
}

} // namespace

class TestAutoHandles : public QObject
{
    Q_OBJECT

private slots:
    void monotoneKeysGiveAMonotoneCurve()
    {
        // Uneven spacing and uneven rises: a plain Catmull-Rom tangent at the frame-100 key
        // (10 / 101 per frame over a 100-frame segment) would dip below 0 before it.
        const std::vector<std::vector<double>> times{{0, 100, 101}, {0, 1, 100}, {0, 10, 20, 30, 60}, {0, 3, 50, 52, 90}};
        const std::vector<std::vector<double>> values{{0, 0.1, 10}, {0, 10, 10.1}, {0, 1, 8, 8.5, 20}, {5, 4, -3, -3.2, -40}};
        for (std::size_t c = 0; c < times.size(); ++c) {
            const Animation a = smooth(times[c], values[c]);
            const std::vector<double> v = samples(a, 0.05);
            const bool rising = values[c].back() > values[c].front();
            for (std::size_t i = 1; i < v.size(); ++i)
                QVERIFY2(rising ? v[i] >= v[i - 1] - 1e-12 : v[i] <= v[i - 1] + 1e-12,
                         qPrintable(QStringLiteral("case %1, sample %2: %3 then %4").arg(c).arg(i).arg(v[i - 1]).arg(v[i])));
            // It passes through the keys, and is smooth there: the same slope on both sides.
            for (std::size_t k = 1; k + 1 < a.keys.size(); ++k) {
                const AnimationKey& key = a.keys[k];
                QCOMPARE(a.evaluate1(key.time), key.value[0]);
                QVERIFY(std::abs(key.in.value[0] / key.in.time - key.out.value[0] / key.out.time) < 1e-12);
                QVERIFY(key.out.value[0] != 0.0); // a monotone interior key is not flattened
            }
        }
    }

    void theTangentIsCatmullRomWhereThatCannotOvershoot()
    {
        const Animation a = smooth({0, 10, 20}, {0, 1, 3});
        // (3 - 0) / 20 per frame, handles a third of each segment.
        QCOMPARE(a.keys[1].out.time, 10.0 / 3.0);
        QCOMPARE(a.keys[1].in.time, -10.0 / 3.0);
        QVERIFY(std::abs(a.keys[1].out.value[0] - 0.15 * 10.0 / 3.0) < 1e-12);
        QVERIFY(std::abs(a.keys[1].in.value[0] + 0.15 * 10.0 / 3.0) < 1e-12);
    }

    void aKeyBetweenEqualValuesOrAtAPeakIsFlat()
    {
        const Animation plateau = smooth({0, 10, 20}, {2, 2, 2});
        QCOMPARE(plateau.keys[1].in.value[0], 0.0);
        QCOMPARE(plateau.keys[1].out.value[0], 0.0);
        for (const double v : samples(plateau, 0.1))
            QCOMPARE(v, 2.0);
        const Animation peak = smooth({0, 10, 30}, {0, 5, 1});
        QCOMPARE(peak.keys[1].out.value[0], 0.0);
        for (const double v : samples(peak, 0.1))
            QVERIFY(v <= 5.0 + 1e-12 && v >= -1e-12); // no overshoot past the peak or below the ends
        // A key next to an equal value: flat too, so the hold stays a hold.
        const Animation hold = smooth({0, 10, 20}, {0, 4, 4});
        QCOMPARE(hold.keys[1].out.value[0], 0.0);
        for (const double v : samples(hold, 0.1))
            QVERIFY(v <= 4.0 + 1e-12);
        // The first and last keys ease in and out.
        QCOMPARE(peak.keys.front().out.value[0], 0.0);
        QCOMPARE(peak.keys.back().in.value[0], 0.0);
        QCOMPARE(peak.keys.front().in.time, 0.0);
        QCOMPARE(peak.keys.back().out.time, 0.0);
    }

    void eachComponentIsLimitedOnItsOwn()
    {
        Animation a;
        a.components = 3;
        const double t[3] = {0, 10, 20};
        const double v[3][3] = {{0, 0, 0}, {1, 5, 1}, {2, 0, 1}};
        for (int i = 0; i < 3; ++i) {
            AnimationKey k;
            k.time = t[i];
            k.value = {v[i][0], v[i][1], v[i][2], 0.0};
            k.interpolation = Interpolation::Bezier;
            a.keys.push_back(k);
        }
        const std::vector<double> all{0, 10, 20};
        ks::sim::refreshAutoHandles(a, all);
        QVERIFY(a.keys[1].out.value[0] > 0.0); // rising: Catmull-Rom
        QCOMPARE(a.keys[1].out.value[1], 0.0); // peak
        QCOMPARE(a.keys[1].out.value[2], 0.0); // then a hold
    }

    void onlyAutomaticHandlesFollowTheirNeighbours()
    {
        Animation a = smooth({0, 10, 20}, {0, 1, 3});
        QVERIFY(ks::sim::hasAutoHandles(a, 0) && ks::sim::hasAutoHandles(a, 1) && ks::sim::hasAutoHandles(a, 2));
        a.keys[2].in.value[0] = -0.5; // the user drags the last key's handle
        QVERIFY(!ks::sim::hasAutoHandles(a, 2));
        const std::vector<double> automatic = ks::sim::autoHandleTimes(a);
        QCOMPARE(automatic, (std::vector<double>{0, 10}));
        AnimationKey added;
        added.time = 40;
        added.value = {2, 0, 0, 0};
        added.interpolation = Interpolation::Bezier;
        a.insertKey(added);
        std::vector<double> refresh = automatic;
        refresh.push_back(40);
        ks::sim::refreshAutoHandles(a, refresh);
        QCOMPARE(a.keys[2].in.value[0], -0.5); // kept: edited
        QCOMPARE(a.keys[2].out.time, 0.0);     // both of its handles kept
        QVERIFY(ks::sim::hasAutoHandles(a, 3));
        // A key the user made linear is no longer automatic.
        a.keys[1].interpolation = Interpolation::Linear;
        QVERIFY(!ks::sim::hasAutoHandles(a, 1));
        // The automatic handles survive rounding to what a file holds.
        Animation b = smooth({0, 7, 19}, {0.1, 1.7, 3.3});
        b.keys[1].out.value[0] += 1e-13;
        QVERIFY(ks::sim::hasAutoHandles(b, 1));
    }
};

QTEST_GUILESS_MAIN(TestAutoHandles)
#include "test_auto_handles.moc"
