// Plausibility testing of keyframed paths (paper §6, DESIGN §3.4, issue 6): candidate paths that
// differ by r_i (and a detour), scored g = g(d) g(p) g(v); diagnostics; determinism; checkpoints.

#include "sim_scenes.h"

#include "geometry/morph.h"
#include "geometry/sampling.h"
#include "sim/world.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ks;
using namespace ks::sim;

namespace {

// The largest distance of a keyframe's particles from their destinations.
double worstMiss(const World& w, std::uint32_t keyframe)
{
    const auto* t = w.keyframeTargets(keyframe);
    const auto& p = w.particles();
    double worst = 0.0;
    for (std::size_t c = 0; c < t->particles.size(); ++c) {
        const std::uint32_t i = t->particles[c];
        const double dx = double(p.x()[i]) - t->tx[c], dy = double(p.y()[i]) - t->ty[c], dz = double(p.z()[i]) - t->tz[c];
        worst = std::max(worst, std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    return worst;
}

// A ball of particles at (-2, 0) sent to a small cloud at (2, 0); a wind pushes the paths up into
// a rock that stands above the straight line (which itself stays clear of it).
SceneDef obstacleScene(std::uint64_t n)
{
    SceneDef def = testing::ballScene(n);
    def.sources[0].center = {-2.0, 0.0, 0.0};
    def.sources[0].radius = 0.3;
    def.sources[0].velocityJitter = 0.05;
    def.forces = {testing::wind(1, {0.0, 8.0, 0.0})};
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 120, 0.0);
    for (auto& q : k.target.points)
        q = {2.0 + 0.1 * (q.x() - 3.0), 0.1 * (q.y() - 2.0), 0.0};
    def.keyframes = {k};
    ObstacleDef o;
    o.id = 1;
    o.name = "rock";
    o.kind = ObstacleKind::Circle;
    o.center = {0.0, 0.8, 0.0};
    o.radius = 0.45;
    def.obstacles = {o};
    return def;
}

// Paper figure 9: a square of smoke morphing into a triangle (morphSource = the square), under
// turbulence; the square and the triangle are 2 apart.
SceneDef morphScene(std::uint64_t n)
{
    SceneDef def = testing::ballScene(n);
    def.sources[0].shape = SourceShape::Rectangle;
    def.sources[0].center = {-1.0, 0.0, 0.0};
    def.sources[0].halfExtents = {0.5, 0.5, 0.0};
    def.sources[0].velocityJitter = 0.0;
    def.forces = {testing::turbulence(1, 2, 3.0), testing::drag(2, 0.5)};
    KeyframeDef k;
    k.id = 1;
    k.name = "square to triangle";
    k.kind = KeyframeKind::Position;
    k.activation = 0;
    k.arrival = 120;
    k.rMin = 0.0;
    k.target.kind = TargetKind::Shape;
    geometry::PolygonWithHoles tri;
    tri.outer.points = {{0.4, -0.5}, {1.6, -0.5}, {1.0, 0.6}};
    k.target.shape.parts = {tri};
    k.target.morphSource = testing::rectangleShape(-1.5, -0.5, -0.5, 0.5);
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    def.keyframes = {k};
    return def;
}

// The fraction of the keyframe's particles inside B(u) or within `band` of it, at u = 1/4, 1/2, 3/4
// (the worst of the three).
double fractionNearMorph(const SceneDef& def, double band)
{
    const KeyframeDef& k = def.keyframes[0];
    const geometry::Morph morph(*k.target.morphSource, k.target.shape, k.target.morph);
    World w(def);
    double worst = 1.0;
    for (const std::int64_t step : {30, 60, 90}) {
        w.advanceTo(step);
        const geometry::ShapeSampler b(morph.at(double(step - k.activation) / double(k.arrival - k.activation)));
        const auto* t = w.keyframeTargets(k.id);
        std::size_t near = 0;
        for (const std::uint32_t i : t->particles) {
            const geometry::Point q(w.particles().x()[i], w.particles().y()[i]);
            near += b.contains(q) || b.distanceToBoundary(q) <= band;
        }
        worst = std::min(worst, double(near) / double(t->particles.size()));
    }
    return worst;
}

} // namespace

class TestPlausibility : public QObject
{
    Q_OBJECT

private slots:
    void howdySmootherAndExact();
    void diagnosticsWithoutPlausibility();
    void obstacleAvoided();
    void oneAttemptFollowsTheCurrentPath();
    void exactArrivalUnderTurbulence_data();
    void exactArrivalUnderTurbulence();
    void sameForAnyThreadCount();
    void checkpointMidTravel();
    void badDefsNameTheField();
    void morphKeepsParticlesNearB();
};

void TestPlausibility::morphKeepsParticlesNearB()
{
    // Issue 6: with hs (k) on, >= 95% of the keyframed particles lie within 0.05 of the shape size
    // of B(t)'s interior at sampled times.
    SceneDef def = morphScene(2000);
    const double size = std::hypot(1.2, 1.1); // the triangle's bounds diagonal
    const double off = fractionNearMorph(def, 0.05 * size);
    auto& pd = def.keyframes[0].plausibility;
    pd.enabled = true;
    // Not the defaults: hs has to bend the paths (large detours, many candidates) and outweigh
    // g(v), which prefers the straight ones (k = 10: 48%; k = 200, detour 40, window 20: 92%).
    pd.window = 20;
    pd.cadence = 5;
    pd.maxAttempts = 16;
    pd.k = 500.0;
    pd.detour = 40.0;
    const double on = fractionNearMorph(def, 0.05 * size);
    qInfo("near B(t) (worst of t = 1/4, 1/2, 3/4): %.1f%% without plausibility, %.1f%% with", 100.0 * off, 100.0 * on);
    QVERIFY(on >= 0.95);
    QVERIFY(on > off);
    World w(def);
    w.advanceTo(47);
    const WorldState mid = w.saveState();
    w.advanceTo(120);
    QVERIFY(worstMiss(w, 1) < 1e-5);
    // A restored world rebuilds the morph and the anchors and continues bit-identically.
    World r(def, {2});
    r.restoreState(mid);
    r.advanceTo(120);
    QCOMPARE(r.stateHash(), w.stateHash());
}

void TestPlausibility::howdySmootherAndExact()
{
    // Issue 6: on the howdy scene the 99th percentile of |dv|/|v| drops by >= 30% with the DEFAULT
    // PlausibilityDef, and every keyframed particle still arrives exactly.
    SceneDef def = testing::howdyScene(3000);
    World off(def);
    off.advanceTo(520);
    const KeyframeDiagnostics offD = *off.keyframeDiagnostics(6);
    def.keyframes[0].plausibility = PlausibilityDef{};
    def.keyframes[0].plausibility.enabled = true;
    World on(def);
    on.advanceTo(520);
    const KeyframeDiagnostics onD = *on.keyframeDiagnostics(6);
    qInfo("p99 |dv|/|v|: off %g, on %g (%.1f%% lower); on: mean g %g, min g %g, acceptance %g, attempts %g",
          offD.velocityChangeP99, onD.velocityChangeP99, 100.0 * (1.0 - onD.velocityChangeP99 / offD.velocityChangeP99),
          onD.meanG, onD.minG, onD.acceptanceRate, onD.meanAttempts);
    QVERIFY(offD.velocitySamples > 100000);
    QVERIFY(onD.velocityChangeP99 <= 0.7 * offD.velocityChangeP99);
    QVERIFY2(worstMiss(on, 6) < 1e-5, qPrintable(QString("worst miss %1").arg(worstMiss(on, 6))));
    QVERIFY(worstMiss(off, 6) < 1e-5);
    // Every field is filled and consistent.
    QCOMPARE(onD.keyframeId, 6u);
    QVERIFY(onD.evaluations >= 3000 * 10); // (520 - 220) / 30 evaluations per particle
    QVERIFY(onD.candidates > onD.evaluations);
    QVERIFY(onD.candidates <= 4 * onD.evaluations);
    QVERIFY(onD.replacements > 0 && onD.replacements < onD.candidates - onD.evaluations);
    QVERIFY(onD.meanG > 0.0 && onD.meanG <= 1.0);
    QVERIFY(onD.minG >= 0.0 && onD.minG <= onD.meanG);
    QVERIFY(onD.meanAttempts > 1.0 && onD.meanAttempts <= 4.0);
    QCOMPARE(onD.maxAttemptsUsed, 4);
    QCOMPARE(onD.acceptanceRate, double(onD.replacements) / double(onD.candidates - onD.evaluations));
    QCOMPARE(onD.velocitySamples, offD.velocitySamples);
    QCOMPARE(onD.obstacleEntries, std::uint64_t(0));
}

void TestPlausibility::diagnosticsWithoutPlausibility()
{
    SceneDef def = testing::benchScene(2000, 1, 100);
    World w(def);
    QVERIFY(w.keyframeDiagnostics(1));
    QVERIFY(!w.keyframeDiagnostics(77));
    QCOMPARE(w.keyframeDiagnostics(1)->velocitySamples, std::uint64_t(0));
    w.advanceTo(50);
    const KeyframeDiagnostics d = *w.keyframeDiagnostics(1);
    QCOMPARE(d.evaluations, std::uint64_t(0));
    QCOMPARE(d.meanG, 0.0);
    QCOMPARE(d.acceptanceRate, 0.0);
    QVERIFY(d.velocitySamples > 90000 && d.velocitySamples <= 100000); // driven particles x 50 steps
    QVERIFY(d.velocityChangeP99 > 0.0 && std::isfinite(d.velocityChangeP99));
}

void TestPlausibility::obstacleAvoided()
{
    // Issue 6: with plausibility and hc on, no keyframed particle ends a step inside the rock;
    // without, some do (same scene).
    SceneDef def = obstacleScene(1000);
    World off(def);
    off.advanceTo(120);
    const std::uint64_t offEntries = off.keyframeDiagnostics(1)->obstacleEntries;
    auto& pd = def.keyframes[0].plausibility;
    pd.enabled = true;
    pd.maxAttempts = 16;
    pd.cadence = 10;
    World on(def);
    on.advanceTo(120);
    const KeyframeDiagnostics d = *on.keyframeDiagnostics(1);
    qInfo("particle-steps inside the rock: %llu without plausibility, %llu with (min g %g)",
          (unsigned long long)offEntries, (unsigned long long)d.obstacleEntries, d.minG);
    QVERIFY(offEntries > 1000);
    QCOMPARE(d.obstacleEntries, std::uint64_t(0));
    QVERIFY(worstMiss(on, 1) < 1e-5);
    // Without hc the search still prefers calm paths (less wind): reported, not asserted.
    pd.viability = false;
    World blind(def);
    blind.advanceTo(120);
    qInfo("without hc: %llu", (unsigned long long)blind.keyframeDiagnostics(1)->obstacleEntries);
}

void TestPlausibility::oneAttemptFollowsTheCurrentPath()
{
    // The first candidate is the current path simulated with the real step's math: with one
    // attempt nothing can replace it, so the particles move exactly as without plausibility.
    SceneDef def = testing::benchScene(1500, 2, 60);
    World off(def);
    def.keyframes[0].plausibility.enabled = true;
    def.keyframes[0].plausibility.maxAttempts = 1;
    def.keyframes[0].plausibility.window = 8;
    def.keyframes[0].plausibility.cadence = 1;
    World on(def);
    off.advanceTo(60);
    on.advanceTo(60);
    QVERIFY(std::ranges::equal(on.particles().x(), off.particles().x()));
    QVERIFY(std::ranges::equal(on.particles().vy(), off.particles().vy()));
    QCOMPARE(on.keyframeDiagnostics(1)->evaluations, std::uint64_t(1500 * 60));
    QCOMPARE(on.keyframeDiagnostics(1)->replacements, std::uint64_t(0));
}

void TestPlausibility::exactArrivalUnderTurbulence_data()
{
    QTest::addColumn<int>("window");
    QTest::addColumn<int>("cadence");
    QTest::addColumn<double>("detour");
    QTest::newRow("8 steps, every step") << 8 << 1 << 0.0;
    QTest::newRow("whole path, detour") << 0 << 7 << 3.0;
    QTest::newRow("40 steps, detour") << 40 << 3 << 1.0;
}

void TestPlausibility::exactArrivalUnderTurbulence()
{
    QFETCH(int, window);
    QFETCH(int, cadence);
    QFETCH(double, detour);
    const std::uint64_t n = 2000;
    SceneDef def = testing::ballScene(n);
    def.forces = {testing::gravity(1), testing::wind(2), testing::turbulence(3, 3, 8.0)};
    KeyframeDef k = testing::pointsKeyframe(1, n, 20, 140, 0.2);
    k.arriveAtRest = cadence == 3;
    k.plausibility.enabled = true;
    k.plausibility.window = window;
    k.plausibility.cadence = cadence;
    k.plausibility.detour = detour;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(140);
    QVERIFY2(worstMiss(w, 1) < 6e-5, qPrintable(QString("worst miss %1").arg(worstMiss(w, 1))));
    QVERIFY(w.keyframeDiagnostics(1)->replacements > 0);
    for (const float v : w.particles().vx())
        QVERIFY(std::isfinite(v));
}

void TestPlausibility::sameForAnyThreadCount()
{
    SceneDef def = testing::howdyScene(2500);
    def.keyframes[0].plausibility.enabled = true;
    def.keyframes[0].plausibility.cadence = 5;
    def.obstacles = {obstacleScene(1).obstacles[0]};
    def.obstacles[0].center = {0.0, 0.2, 0.0};
    std::uint64_t hashes[3] = {};
    KeyframeDiagnostics diags[3];
    for (int t = 1; t <= 3; ++t) {
        World w(def, {t});
        w.advanceTo(330);
        hashes[t - 1] = w.stateHash();
        diags[t - 1] = *w.keyframeDiagnostics(6);
    }
    QCOMPARE(hashes[1], hashes[0]);
    QCOMPARE(hashes[2], hashes[0]);
    QCOMPARE(diags[1].meanG, diags[0].meanG);
    QCOMPARE(diags[2].replacements, diags[0].replacements);
    QCOMPARE(diags[2].velocityChangeP99, diags[0].velocityChangeP99);
    QVERIFY(diags[0].replacements > 0);
}

void TestPlausibility::checkpointMidTravel()
{
    SceneDef def = testing::howdyScene(1500);
    def.keyframes[0].plausibility.enabled = true;
    def.keyframes[0].plausibility.window = 16;
    def.keyframes[0].plausibility.cadence = 4;
    World a(def);
    a.advanceTo(301); // mid travel, between two evaluations
    const WorldState mid = a.saveState();
    QCOMPARE(mid.pathR.size(), a.particles().size());
    a.advanceTo(560);
    World b(def, {2});
    b.restoreState(mid);
    QCOMPARE(b.keyframeDiagnostics(6)->evaluations, mid.stats[0].evaluations);
    b.advanceTo(560);
    QCOMPARE(b.stateHash(), a.stateHash());
    QCOMPARE(b.keyframeDiagnostics(6)->meanG, a.keyframeDiagnostics(6)->meanG);
    QCOMPARE(b.keyframeDiagnostics(6)->velocityChangeP99, a.keyframeDiagnostics(6)->velocityChangeP99);
    // A checkpoint without path choices or statistics (one relabelled for an edited scene) still loads.
    WorldState bare = mid;
    bare.stats.clear();
    bare.pathR.clear();
    bare.pathDx.clear();
    bare.pathDy.clear();
    bare.pathDz.clear();
    World c(def);
    c.restoreState(bare);
    QCOMPARE(c.keyframeDiagnostics(6)->evaluations, std::uint64_t(0));
    c.advanceTo(520);
    QVERIFY(worstMiss(c, 6) < 1e-5);
    WorldState broken = mid;
    broken.pathDx.pop_back();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, c.restoreState(broken));
}

void TestPlausibility::badDefsNameTheField()
{
    auto expect = [](SceneDef def, const char* field) {
        try {
            World::validate(def);
        } catch (const ValidationError& e) {
            QVERIFY2(QString(e.what()).contains(field), e.what());
            return;
        }
        QFAIL(qPrintable(QString("no error for %1").arg(field)));
    };
    const SceneDef good = [] {
        SceneDef d = testing::benchScene(10, 1, 100);
        d.keyframes[0].plausibility.enabled = true;
        return d;
    }();
    World::validate(good);
    SceneDef d = good;
    d.keyframes[0].plausibility.window = -1;
    expect(d, "keyframes[0].plausibility.window");
    d = good;
    d.keyframes[0].plausibility.cadence = 0;
    expect(d, "keyframes[0].plausibility.cadence");
    d = good;
    d.keyframes[0].plausibility.maxAttempts = 65;
    expect(d, "keyframes[0].plausibility.maxAttempts");
    d = good;
    d.keyframes[0].plausibility.threshold = 0.0;
    expect(d, "keyframes[0].plausibility.threshold");
    d = good;
    d.keyframes[0].plausibility.level = 1.5;
    expect(d, "keyframes[0].plausibility.level");
    d = good;
    d.keyframes[0].plausibility.sigmaD = std::nan("");
    expect(d, "keyframes[0].plausibility.sigmaD");
    d = good;
    d.keyframes[0].plausibility.k = -1.0;
    expect(d, "keyframes[0].plausibility.k");
    d = good;
    d.keyframes[0].plausibility.c = -1.0;
    expect(d, "keyframes[0].plausibility.c");
    d = good;
    d.keyframes[0].plausibility.detour = std::numeric_limits<double>::infinity();
    expect(d, "keyframes[0].plausibility.detour");
    d = good;
    d.keyframes[0].target.morphSource = testing::rectangleShape(0, 0, 1, 1);
    expect(d, "keyframes[0].target.morphSource");
    d = good;
    d.keyframes[0].target.kind = TargetKind::Shape;
    d.keyframes[0].target.shape = testing::rectangleShape(0, 0, 1, 1);
    d.keyframes[0].target.morphSource = geometry::Shape{};
    expect(d, "keyframes[0].target.morphSource");
    d.keyframes[0].target.morphSource = testing::rectangleShape(0, 0, 1, 1);
    d.keyframes[0].target.morph.samples = 3;
    expect(d, "keyframes[0].target.morph.samples");
    d.keyframes[0].target.morph.samples = 64;
    d.keyframes[0].target.morph.bendWeight = -1.0;
    expect(d, "keyframes[0].target.morph.bendWeight");
}

QTEST_GUILESS_MAIN(TestPlausibility)
#include "test_plausibility.moc"
