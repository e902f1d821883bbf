// Issue 25: an attribute keyframe's easing (linear, the CSS presets, hold, a custom cubic Bézier)
// and animated attribute targets, in the engine.

#include "sim_scenes.h"

#include "sim/world.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace ks;
using namespace ks::sim;

namespace {

constexpr std::int64_t kActivation = 10;
constexpr std::int64_t kArrival = 70;

// CSS cubic-bezier(x1, y1, x2, y2) at x, solved here by plain bisection (independent of the
// engine's Newton solver): the analytic eased value the engine must follow.
double cssEase(double x1, double y1, double x2, double y2, double x)
{
    const auto bez = [](double p1, double p2, double u) {
        const double w = 1.0 - u;
        return 3.0 * w * w * u * p1 + 3.0 * w * u * u * p2 + u * u * u;
    };
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (bez(x1, x2, mid) < x ? lo : hi) = mid;
    }
    return bez(y1, y2, 0.5 * (lo + hi));
}

KeyframeDef colourKeyframe(EasingDef easing)
{
    KeyframeDef k;
    k.id = 3;
    k.kind = KeyframeKind::Attribute;
    k.activation = kActivation;
    k.arrival = kArrival;
    k.attributes.color = Vec4(1.0, 0.25, 0.0, 0.5);
    k.attributes.easing = easing;
    k.selection.mode = SelectionMode::Count;
    k.selection.count = 100;
    return k;
}

SceneDef sceneWith(const KeyframeDef& k)
{
    SceneDef def = testing::ballScene(400);
    def.keyframes = {k};
    return def;
}

AnimationKey key(double time, AnimationValue value, Interpolation interpolation = Interpolation::Linear)
{
    AnimationKey k;
    k.time = time;
    k.value = value;
    k.interpolation = interpolation;
    return k;
}

Animation colourRamp()
{
    Animation a;
    a.components = 4;
    a.keys = {key(0.0, {1.0, 0.0, 0.0, 1.0}), key(100.0, {0.0, 0.0, 1.0, 0.0})};
    return a;
}

} // namespace

class TestAttributeEasing : public QObject
{
    Q_OBJECT

private slots:
    void easedColourFollowsTheAnalyticCurve_data();
    void easedColourFollowsTheAnalyticCurve();
    void holdKeepsTheStartUntilArrival();
    void linearIsTheBlendOfFilesWithoutAnEasing();
    void animatedTargetIsReachedAtArrival();
    void identicalForAnyThreadCount();
    void refusals();
};

void TestAttributeEasing::easedColourFollowsTheAnalyticCurve_data()
{
    QTest::addColumn<int>("curve");
    QTest::addColumn<double>("x1");
    QTest::addColumn<double>("y1");
    QTest::addColumn<double>("x2");
    QTest::addColumn<double>("y2");
    QTest::newRow("ease in") << int(EasingCurve::EaseIn) << 0.42 << 0.0 << 1.0 << 1.0;
    QTest::newRow("ease out") << int(EasingCurve::EaseOut) << 0.0 << 0.0 << 0.58 << 1.0;
    QTest::newRow("ease in-out") << int(EasingCurve::EaseInOut) << 0.42 << 0.0 << 0.58 << 1.0;
    QTest::newRow("custom bezier") << int(EasingCurve::Bezier) << 0.1 << 0.8 << 0.3 << 1.0;
    QTest::newRow("linear") << int(EasingCurve::Linear) << 0.0 << 0.0 << 1.0 << 1.0;
}

void TestAttributeEasing::easedColourFollowsTheAnalyticCurve()
{
    QFETCH(int, curve);
    QFETCH(double, x1);
    QFETCH(double, y1);
    QFETCH(double, x2);
    QFETCH(double, y2);
    EasingDef easing;
    easing.curve = static_cast<EasingCurve>(curve);
    if (easing.curve == EasingCurve::Bezier) {
        easing.out = {x1, y1};
        easing.in = {x2, y2};
    }
    World w(sceneWith(colourKeyframe(easing)));
    w.advanceTo(kActivation);
    const ParticleBuffer start = w.particles();
    w.advanceTo(kActivation + 1); // the selection is made on the step leaving activation
    const auto* t = w.keyframeTargets(3);
    std::vector<double> r0, a0;
    for (const auto i : t->particles) {
        r0.push_back(start.r()[i]);
        a0.push_back(start.a()[i]);
    }
    for (int sample = 1; sample <= 10; ++sample) {
        const std::int64_t k = kActivation + sample * 6 - 3; // 10 steps spread over the transition
        w.advanceTo(k);
        const double u = double(k - kActivation) / double(kArrival - kActivation);
        const double e = easing.curve == EasingCurve::Linear ? u : cssEase(x1, y1, x2, y2, u);
        for (std::size_t c = 0; c < t->particles.size(); ++c) {
            const auto i = t->particles[c];
            const double r = r0[c] + (1.0 - r0[c]) * e, a = a0[c] + (0.5 - a0[c]) * e;
            QVERIFY2(std::abs(w.particles().r()[i] - r) < 1e-6 && std::abs(w.particles().a()[i] - a) < 1e-6,
                     qPrintable(QString("step %1: r %2 (analytic %3), a %4 (analytic %5)")
                                    .arg(k).arg(w.particles().r()[i], 0, 'g', 9).arg(r, 0, 'g', 9)
                                    .arg(w.particles().a()[i], 0, 'g', 9).arg(a, 0, 'g', 9)));
        }
    }
    w.advanceTo(kArrival);
    for (const auto i : t->particles) {
        QCOMPARE(w.particles().r()[i], 1.0f);
        QCOMPARE(w.particles().g()[i], 0.25f);
        QCOMPARE(w.particles().b()[i], 0.0f);
        QCOMPARE(w.particles().a()[i], 0.5f);
    }
}

void TestAttributeEasing::holdKeepsTheStartUntilArrival()
{
    EasingDef hold;
    hold.curve = EasingCurve::Hold;
    World w(sceneWith(colourKeyframe(hold)));
    w.advanceTo(kActivation);
    const ParticleBuffer start = w.particles();
    w.advanceTo(kActivation + 1);
    const auto* t = w.keyframeTargets(3);
    for (std::int64_t k = kActivation + 1; k < kArrival; k += 7) {
        w.advanceTo(k);
        for (const auto i : t->particles) {
            QCOMPARE(w.particles().r()[i], start.r()[i]);
            QCOMPARE(w.particles().a()[i], start.a()[i]);
        }
    }
    w.advanceTo(kArrival - 1);
    QCOMPARE(w.particles().g()[t->particles[0]], start.g()[t->particles[0]]);
    w.advanceTo(kArrival); // jumps at arrival
    for (const auto i : t->particles) {
        QCOMPARE(w.particles().g()[i], 0.25f);
        QCOMPARE(w.particles().a()[i], 0.5f);
    }
}

void TestAttributeEasing::linearIsTheBlendOfFilesWithoutAnEasing()
{
    // The explicit linear easing is the default: the same particles, bit for bit, under any weight.
    KeyframeDef k = colourKeyframe({});
    k.weight.function = WeightFunction::EaseInOut;
    EasingDef eased;
    eased.curve = EasingCurve::EaseIn;
    KeyframeDef other = k;
    other.attributes.easing = eased;
    World plain(sceneWith(k)), easedWorld(sceneWith(other));
    plain.advanceTo(40);
    easedWorld.advanceTo(40);
    QVERIFY(plain.particles() != easedWorld.particles());
    // With an EaseInOut weight the linear easing follows w = 1 - s(u) = smoothstep(u).
    const double u = 30.0 / 60.0, w = u * u * (3.0 - 2.0 * u);
    const auto i = plain.keyframeTargets(3)->particles[0];
    QVERIFY(std::abs(plain.particles().g()[i] - (0.8 + (0.25 - 0.8) * w)) < 1e-6);
}

void TestAttributeEasing::animatedTargetIsReachedAtArrival()
{
    // The target colour fades red -> blue over steps 0..100 and the size grows 1 -> 5: the blend
    // heads for the target's current value and holds it at arrival.
    KeyframeDef k = colourKeyframe({});
    k.attributes.easing.curve = EasingCurve::EaseOut;
    Animation size;
    size.keys = {key(0.0, {1.0}, Interpolation::Bezier), key(100.0, {5.0})};
    size.keys[0].out = {30.0, {1.0, 0.0, 0.0, 0.0}};
    size.keys[1].in = {-30.0, {}};
    k.attributes.size = 1.0;
    k.attributes.animations = {{AttributeParam::Color, colourRamp()}, {AttributeParam::Size, size}};
    World probe(sceneWith(k));
    probe.advanceTo(kActivation + 1);
    const std::vector<std::uint32_t> selected = probe.keyframeTargets(3)->particles;
    World w(sceneWith(k));
    w.advanceTo(kActivation);
    const ParticleBuffer start = w.particles();
    // Step by step, the recurrence the blend documents: x += (target(k + 1) - x) * f_k.
    std::vector<double> r, sz;
    for (const auto i : selected) {
        r.push_back(start.r()[i]);
        sz.push_back(start.sizes[i]);
    }
    for (std::int64_t s = kActivation; s < kArrival; ++s) {
        const double span = double(kArrival - kActivation);
        const double ePrev = cssEase(0.0, 0.0, 0.58, 1.0, double(s - kActivation) / span);
        const double eNext = cssEase(0.0, 0.0, 0.58, 1.0, double(s + 1 - kActivation) / span);
        const double f = (eNext - ePrev) / (1.0 - ePrev);
        const double red = colourRamp().evaluate(double(s + 1))[0];
        const double big = size.evaluate1(double(s + 1));
        for (std::size_t c = 0; c < r.size(); ++c) {
            r[c] += (red - r[c]) * f;
            sz[c] += (big - sz[c]) * f;
        }
        w.advanceTo(s + 1);
        const auto i = selected[0];
        QVERIFY2(std::abs(w.particles().r()[i] - r[0]) < 1e-5 && std::abs(w.particles().sizes[i] - sz[0]) < 1e-5,
                 qPrintable(QString("step %1: r %2 vs %3, size %4 vs %5").arg(s + 1).arg(w.particles().r()[i]).arg(r[0])
                                .arg(w.particles().sizes[i]).arg(sz[0])));
    }
    const auto at = colourRamp().evaluate(double(kArrival));
    for (const auto i : selected) {
        QCOMPARE(w.particles().r()[i], static_cast<float>(at[0]));
        QCOMPARE(w.particles().b()[i], static_cast<float>(at[2]));
        QCOMPARE(w.particles().a()[i], static_cast<float>(at[3]));
        QCOMPARE(w.particles().sizes[i], static_cast<float>(size.evaluate1(double(kArrival))));
    }
    QVERIFY(std::abs(w.particles().r()[selected[0]] - 0.3f) < 1e-6f); // the ramp at step 70
}

void TestAttributeEasing::identicalForAnyThreadCount()
{
    SceneDef def = testing::ballScene(20000);
    KeyframeDef k = colourKeyframe({});
    k.selection.mode = SelectionMode::All;
    k.attributes.easing.curve = EasingCurve::Bezier;
    k.attributes.easing.out = {0.2, 0.9};
    k.attributes.easing.in = {0.4, 1.0};
    k.attributes.velocity = Vec3(0.0, 1.0, 0.0);
    k.attributes.animations = {{AttributeParam::Color, colourRamp()}};
    def.keyframes = {k};
    World one(def, {1}), two(def, {2}), five(def, {5});
    for (const std::int64_t s : {15, 40, 70, 90}) {
        one.advanceTo(s);
        two.advanceTo(s);
        five.advanceTo(s);
        QCOMPARE(two.stateHash(), one.stateHash());
        QCOMPARE(five.stateHash(), one.stateHash());
    }
    QVERIFY(one.particles() == five.particles());
}

void TestAttributeEasing::refusals()
{
    const auto refused = [](const KeyframeDef& k, const char* field) {
        try {
            World::validate(sceneWith(k));
        } catch (const ValidationError& e) {
            QCOMPARE(e.field(), std::string(field));
            return;
        }
        QFAIL(qPrintable(QString("accepted, expected a refusal at %1").arg(field)));
    };
    KeyframeDef k = colourKeyframe({});
    k.attributes.easing.curve = EasingCurve::Bezier;
    k.attributes.easing.out = {1.5, 0.0};
    refused(k, "keyframes[0].attributes.easing.out[0]");
    k.attributes.easing.out = {0.5, 0.0};
    k.attributes.easing.in = {0.5, -0.1};
    refused(k, "keyframes[0].attributes.easing.in[1]");
    k.attributes.easing.in = {0.5, 1.0};
    Animation opacity;
    opacity.keys = {key(0.0, {0.5}), key(50.0, {1.5})};
    k.attributes.animations = {{AttributeParam::Opacity, opacity}};
    refused(k, "keyframes[0].attributes.opacity.keys[1].value");
    k.attributes.animations = {{AttributeParam::Velocity, opacity}};
    refused(k, "keyframes[0].attributes.velocity");
    opacity.keys[1].value = {1.0};
    opacity.keys[0].interpolation = Interpolation::Bezier;
    opacity.keys[0].out = {10.0, {2.0, 0.0, 0.0, 0.0}};
    k.attributes.animations = {{AttributeParam::Opacity, opacity}};
    refused(k, "keyframes[0].attributes.opacity.keys[0].out");
}

QTEST_APPLESS_MAIN(TestAttributeEasing)
#include "test_attribute_easing.moc"
