// Position, attribute and density keyframes (paper §3-§5, DESIGN §3.1-3.2).

#include "sim_scenes.h"

#include "geometry/sampling.h"
#include "sim/weight.h"
#include "sim/world.h"

#include <QtTest>

#include <cmath>

using namespace ks;
using namespace ks::sim;

namespace {

double dist(const ParticleBuffer& p, std::size_t i, float x, float y, float z)
{
    return std::sqrt(double(p.x()[i] - x) * (p.x()[i] - x) + double(p.y()[i] - y) * (p.y()[i] - y)
                     + double(p.z()[i] - z) * (p.z()[i] - z));
}

geometry::Shape square(double cx, double cy, double half)
{
    geometry::Shape s;
    geometry::PolygonWithHoles part;
    part.outer.points = {{cx - half, cy - half}, {cx + half, cy - half}, {cx + half, cy + half}, {cx - half, cy + half}};
    s.parts.push_back(part);
    return s;
}

} // namespace

class TestSimKeyframes : public QObject
{
    Q_OBJECT

private slots:
    void exactArrivalUnderForces_data();
    void exactArrivalUnderForces();
    void weightIsZeroOnLastStep();
    void unselectedParticlesUntouched();
    void holdKeepsFormThenReleaseReturnsToPhysics();
    void reformFromSnapshot();
    void colourKeyframeReachesValueAtArrival();
    void targetPointColours();
    void shapeTargetFillsShape();
    void densityCountsExact_data();
    void densityCountsExact();
    void densityWithoutForcesMovesAsCentreOfMass();
    void overlappingSelectionsLaterWins();
    void selectionModes();
    void velocityAndOpacityKeyframe();
    void disabledKeyframeDoesNothing();
    void arriveAtRest();
};

void TestSimKeyframes::exactArrivalUnderForces_data()
{
    QTest::addColumn<int>("weight");
    QTest::addColumn<double>("rMin");
    QTest::newRow("linear") << int(WeightFunction::Linear) << 0.0;
    QTest::newRow("ease") << int(WeightFunction::EaseInOut) << 0.3;
    QTest::newRow("constant") << int(WeightFunction::Constant) << 0.5;
    QTest::newRow("curve") << int(WeightFunction::Curve) << 0.1;
}

void TestSimKeyframes::exactArrivalUnderForces()
{
    QFETCH(int, weight);
    QFETCH(double, rMin);
    const std::uint64_t n = 3000;
    SceneDef def = testing::ballScene(n);
    def.forces = {testing::gravity(1), testing::wind(2), testing::turbulence(3, 3, 8.0)};
    KeyframeDef k = testing::pointsKeyframe(1, n, 20, 140, rMin);
    k.weight.function = WeightFunction(weight);
    k.weight.curve = {1.0, 0.2, 0.9, 0.4};
    def.keyframes = {k};
    World world(def);
    world.advanceTo(140);
    const auto& p = world.particles();
    const auto* t = world.keyframeTargets(1);
    QVERIFY(t);
    QCOMPARE(t->particles.size(), std::size_t(n));
    const double sceneSize = 6.0;
    double worst = 0.0;
    for (std::size_t c = 0; c < t->particles.size(); ++c)
        worst = std::max(worst, dist(p, t->particles[c], t->tx[c], t->ty[c], t->tz[c]));
    QVERIFY2(worst < 1e-5 * sceneSize, qPrintable(QString("worst miss %1").arg(worst)));
    // The forces really acted in between: the paths differ from the force-free ones.
    SceneDef calm = def;
    calm.forces.clear();
    World mid(def), still(calm);
    mid.advanceTo(80);
    still.advanceTo(80);
    double apart = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        apart += std::abs(mid.particles().y()[i] - still.particles().y()[i]);
    QVERIFY(apart / n > 0.05);
}

void TestSimKeyframes::weightIsZeroOnLastStep()
{
    for (auto f : {WeightFunction::Linear, WeightFunction::EaseInOut, WeightFunction::Constant, WeightFunction::Curve}) {
        WeightDef w;
        w.function = f;
        w.curve = {1.0, 1.0, 1.0};
        // Taken at the END of the step: on the last step u = (tn - t0) / (tn - t0) = 1.
        QCOMPARE(weightAt(w, 1.0), 0.0);
        QVERIFY(weightAt(w, 0.999) > 0.0 || f == WeightFunction::Linear);
    }
    WeightDef lin;
    QCOMPARE(weightAt(lin, 0.25), 0.75); // the paper's s = dt / (tn - t0)

    // Behaviourally: with s = 0 on the last step the final position does not depend on F. Two
    // worlds that differ only in a force switched on for the very last step land identically.
    SceneDef def = testing::ballScene(200);
    def.keyframes = {testing::pointsKeyframe(1, 200, 0, 40)};
    SceneDef kicked = def;
    ForceDef wind = testing::wind(9, {50.0, 0.0, 0.0});
    wind.windowStart = 39;
    wind.windowEnd = 40;
    kicked.forces = {wind};
    World a(def), b(kicked);
    a.advanceTo(40);
    b.advanceTo(40);
    for (std::size_t i = 0; i < 200; ++i)
        QVERIFY(std::abs(a.particles().x()[i] - b.particles().x()[i]) < 1e-5f);
}

void TestSimKeyframes::unselectedParticlesUntouched()
{
    const std::uint64_t n = 2000;
    SceneDef free = testing::ballScene(n);
    free.forces = {testing::gravity(1), testing::turbulence(2)};
    SceneDef keyed = free;
    KeyframeDef k = testing::pointsKeyframe(1, n, 10, 90);
    k.selection.mode = SelectionMode::Fraction;
    k.selection.fraction = 0.4;
    keyed.keyframes = {k};
    World a(free), b(keyed);
    a.advanceTo(120);
    b.advanceTo(120);
    const auto* t = b.keyframeTargets(1);
    QCOMPARE(t->particles.size(), std::size_t(800));
    std::vector<char> selected(n, 0);
    for (auto i : t->particles)
        selected[i] = 1;
    std::size_t same = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (selected[i])
            continue;
        QCOMPARE(b.particles().x()[i], a.particles().x()[i]);
        QCOMPARE(b.particles().vy()[i], a.particles().vy()[i]);
        ++same;
    }
    QCOMPARE(same, std::size_t(1200));
}

void TestSimKeyframes::holdKeepsFormThenReleaseReturnsToPhysics()
{
    const std::uint64_t n = 500;
    SceneDef def = testing::ballScene(n);
    def.forces = {testing::gravity(1), testing::turbulence(2)};
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 60);
    k.hold.duration = 120;
    k.hold.stiffness = 400.0;
    k.hold.jitter = 0.5;
    k.release.kick = {0.0, 2.0, 0.0};
    def.keyframes = {k};
    World w(def);
    w.advanceTo(60);
    const auto t = *w.keyframeTargets(1);
    QCOMPARE(t.phase, KeyframePhase::Hold);
    double worst = 0.0, moved = 0.0;
    const std::vector<float> x60(w.particles().x().begin(), w.particles().x().end());
    for (int s = 0; s < 120; ++s) {
        w.step();
        for (std::size_t c = 0; c < n; ++c)
            worst = std::max(worst, dist(w.particles(), t.particles[c], t.tx[c], t.ty[c], t.tz[c]));
    }
    for (std::size_t i = 0; i < n; ++i)
        moved += std::abs(w.particles().x()[i] - x60[i]);
    QVERIFY2(worst < 0.01, qPrintable(QString("hold drift %1").arg(worst)));
    QVERIFY(moved > 0.0); // the jitter keeps it alive
    QCOMPARE(w.keyframeTargets(1)->phase, KeyframePhase::Done);
    // Released with the kick: upward at first, then gravity takes over.
    double vy = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        vy += w.particles().vy()[i];
    QVERIFY(vy / n > 1.5);
    const std::vector<float> y0(w.particles().y().begin(), w.particles().y().end());
    w.advanceTo(180 + 120);
    double fall = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        fall += w.particles().y()[i] - y0[i];
    QVERIFY(fall / n < -1.0);
}

void TestSimKeyframes::reformFromSnapshot()
{
    const std::uint64_t n = 1500;
    SceneDef def = testing::ballScene(n);
    def.forces = {testing::gravity(1), testing::turbulence(2, 2)};
    KeyframeDef k;
    k.id = 5;
    k.activation = 90;
    k.arrival = 180;
    k.rMin = 0.5;
    k.target.kind = TargetKind::Snapshot;
    k.target.snapshotStep = 0;
    def.keyframes = {k};
    World w(def);
    const ParticleBuffer& p = w.particles();
    const std::vector<float> x0(p.x().begin(), p.x().end()), y0(p.y().begin(), p.y().end()), z0(p.z().begin(), p.z().end());
    w.advanceTo(90);
    double away = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        away = std::max(away, dist(w.particles(), i, x0[i], y0[i], z0[i]));
    QVERIFY(away > 1.0); // dissolved
    w.advanceTo(180);
    double worst = 0.0;
    for (std::size_t i = 0; i < n; ++i)
        worst = std::max(worst, dist(w.particles(), i, x0[i], y0[i], z0[i]));
    QVERIFY2(worst < 1e-5, qPrintable(QString("reform miss %1").arg(worst)));
}

void TestSimKeyframes::colourKeyframeReachesValueAtArrival()
{
    SceneDef def = testing::ballScene(400);
    KeyframeDef k;
    k.id = 3;
    k.kind = KeyframeKind::Attribute;
    k.activation = 10;
    k.arrival = 70;
    k.weight.function = WeightFunction::EaseInOut;
    k.attributes.color = Vec4(1.0, 0.25, 0.0, 0.5);
    k.attributes.size = 3.0;
    k.selection.mode = SelectionMode::Count;
    k.selection.count = 100;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(40);
    const auto* t = w.keyframeTargets(3);
    QCOMPARE(t->particles.size(), std::size_t(100));
    const float midR = w.particles().r()[t->particles[0]];
    QVERIFY(midR > 0.8f && midR < 1.0f); // part way
    w.advanceTo(70);
    const auto& p = w.particles();
    for (auto i : t->particles) {
        QCOMPARE(p.r()[i], 1.0f);
        QCOMPARE(p.g()[i], 0.25f);
        QCOMPARE(p.b()[i], 0.0f);
        QCOMPARE(p.a()[i], 0.5f);
        QCOMPARE(p.sizes[i], 3.0f);
    }
    std::size_t untouched = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        untouched += p.g()[i] == 0.8f ? 1 : 0;
    QCOMPARE(untouched, std::size_t(300));
}

void TestSimKeyframes::targetPointColours()
{
    const std::uint64_t n = 300;
    SceneDef def = testing::ballScene(n);
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 30);
    for (std::uint64_t i = 0; i < n; ++i)
        k.target.colors.push_back(Vec4(double(i % 7) / 7.0, 0.5, 1.0, 1.0));
    k.target.pairing = PointPairing::Assign;
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(30);
    const auto* t = w.keyframeTargets(1);
    QCOMPARE(t->tr.size(), std::size_t(n));
    for (std::size_t c = 0; c < n; ++c) {
        const auto i = t->particles[c];
        QCOMPARE(w.particles().r()[i], t->tr[c]);
        QVERIFY(dist(w.particles(), i, t->tx[c], t->ty[c], t->tz[c]) < 1e-5);
    }
}

void TestSimKeyframes::shapeTargetFillsShape()
{
    const std::uint64_t n = 800;
    SceneDef def = testing::ballScene(n);
    def.forces = {testing::gravity(1), testing::turbulence(2)};
    KeyframeDef k;
    k.id = 1;
    k.activation = 0;
    k.arrival = 90;
    k.target.kind = TargetKind::Shape;
    k.target.shape = square(4.0, 1.0, 1.5);
    k.target.sampling = geometry::SamplingMethod::BlueNoise;
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(90);
    const auto& p = w.particles();
    for (std::size_t i = 0; i < n; ++i) {
        QVERIFY(std::abs(p.x()[i] - 4.0f) <= 1.5f + 1e-4f);
        QVERIFY(std::abs(p.y()[i] - 1.0f) <= 1.5f + 1e-4f);
        QVERIFY(std::abs(p.z()[i]) < 1e-5f);
    }
}

void TestSimKeyframes::densityCountsExact_data()
{
    QTest::addColumn<int>("method");
    QTest::addColumn<bool>("turbulent");
    QTest::newRow("centre of mass, turbulence") << int(DensityMethod::CenterOfMass) << true;
    QTest::newRow("centre of mass, no forces") << int(DensityMethod::CenterOfMass) << false;
    QTest::newRow("random destination, turbulence") << int(DensityMethod::RandomDestination) << true;
    QTest::newRow("random destination, no forces") << int(DensityMethod::RandomDestination) << false;
}

void TestSimKeyframes::densityCountsExact()
{
    QFETCH(int, method);
    QFETCH(bool, turbulent);
    const std::uint64_t n = 2000;
    SceneDef def = testing::ballScene(n);
    if (turbulent)
        def.forces = {testing::gravity(1), testing::turbulence(2, 2, 10.0)};
    KeyframeDef k;
    k.id = 4;
    k.kind = KeyframeKind::Density;
    k.activation = 10;
    k.arrival = 100;
    k.hold.duration = 10;
    k.density.method = DensityMethod(method);
    DensityAreaDef a1, a2;
    a1.shape = square(-4.0, 0.0, 1.0);
    a1.count = 700;
    a2.shape = square(4.0, 2.0, 0.5);
    a2.fraction = 0.25;
    k.density.areas = {a1, a2};
    def.keyframes = {k};
    World w(def);
    w.advanceTo(100);
    const geometry::ShapeSampler s1(a1.shape), s2(a2.shape);
    std::size_t in1 = 0, in2 = 0;
    const auto& p = w.particles();
    for (std::size_t i = 0; i < n; ++i) {
        const geometry::Point q(p.x()[i], p.y()[i]);
        in1 += s1.contains(q) && std::abs(p.z()[i]) < 1e-4f ? 1 : 0;
        in2 += s2.contains(q) && std::abs(p.z()[i]) < 1e-4f ? 1 : 0;
    }
    QCOMPARE(in1, std::size_t(700));
    QCOMPARE(in2, std::size_t(500));
    // Each particle is on its own sampled point (lockstep kd refinement at full depth).
    const auto* t = w.keyframeTargets(4);
    for (std::size_t c = 0; c < t->particles.size(); ++c)
        QVERIFY(dist(p, t->particles[c], t->tx[c], t->ty[c], t->tz[c]) < 1e-4);

    // Not enough particles: a clear error naming the field.
    SceneDef greedy = def;
    greedy.keyframes[0].density.areas[0].count = 5000;
    World g(greedy);
    try {
        g.advanceTo(20);
        QFAIL("expected a ValidationError");
    } catch (const ValidationError& e) {
        QCOMPARE(e.field(), std::string("keyframes[0].density.areas"));
    }
}

void TestSimKeyframes::densityWithoutForcesMovesAsCentreOfMass()
{
    // Paper §4, figure 5: with no external forces the group is planned as its centre of mass, so
    // while the kd-tree is still one division every particle gets the same a_key and the cloud
    // translates rigidly toward the target area.
    const std::uint64_t n = 1024; // 10 kd levels: one division for the first 10% of the way
    SceneDef def = testing::ballScene(n);
    def.sources[0].velocityJitter = 0.0;
    def.forces.clear();
    KeyframeDef k;
    k.id = 4;
    k.kind = KeyframeKind::Density;
    k.activation = 0;
    k.arrival = 200;
    DensityAreaDef area;
    area.shape = square(6.0, 3.0, 1.0);
    area.fraction = 1.0;
    k.density.areas = {area};
    def.keyframes = {k};
    World w(def);
    const ParticleBuffer start = w.particles();
    auto centre = [](const ParticleBuffer& p) {
        Eigen::Vector2d c(0.0, 0.0);
        for (std::size_t i = 0; i < p.size(); ++i)
            c += Eigen::Vector2d(p.x()[i], p.y()[i]);
        return Eigen::Vector2d(c / static_cast<double>(p.size()));
    };
    const Eigen::Vector2d c0 = centre(start);
    w.advanceTo(19);
    const ParticleBuffer& p = w.particles();
    const Eigen::Vector2d c1 = centre(p);
    QVERIFY((c1 - c0).norm() > 0.01); // on its way
    QVERIFY((Eigen::Vector2d(6.0, 3.0) - c1).norm() < (Eigen::Vector2d(6.0, 3.0) - c0).norm());
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d before(start.x()[i] - c0.x(), start.y()[i] - c0.y());
        const Eigen::Vector2d now(p.x()[i] - c1.x(), p.y()[i] - c1.y());
        QVERIFY2((now - before).norm() < 1e-4, "the cloud keeps its shape while it moves as one");
    }
}

void TestSimKeyframes::overlappingSelectionsLaterWins()
{
    const std::uint64_t n = 400;
    SceneDef def = testing::ballScene(n);
    KeyframeDef a = testing::pointsKeyframe(1, n, 0, 100);
    KeyframeDef b = testing::pointsKeyframe(2, n, 30, 60);
    b.selection.mode = SelectionMode::IdRange;
    b.selection.idFirst = 0;
    b.selection.idLast = 99;
    for (auto& q : b.target.points)
        q += Vec3(0.0, 10.0, 0.0);
    def.keyframes = {a, b};
    World w(def);
    w.advanceTo(60);
    QCOMPARE(w.keyframeTargets(1)->particles.size(), std::size_t(300)); // b took ids 0..99
    QCOMPARE(w.keyframeTargets(2)->particles.size(), std::size_t(100));
    const auto* tb = w.keyframeTargets(2);
    for (std::size_t c = 0; c < tb->particles.size(); ++c)
        QVERIFY(dist(w.particles(), tb->particles[c], tb->tx[c], tb->ty[c], tb->tz[c]) < 1e-5);
    w.advanceTo(100);
    const auto* ta = w.keyframeTargets(1);
    for (std::size_t c = 0; c < ta->particles.size(); ++c)
        QVERIFY(dist(w.particles(), ta->particles[c], ta->tx[c], ta->ty[c], ta->tz[c]) < 1e-5);
}

void TestSimKeyframes::selectionModes()
{
    SceneDef def = testing::ballScene(1000);
    SourceDef second = def.sources[0];
    second.id = 2;
    second.count = 200;
    second.center = {10.0, 0.0, 0.0};
    def.sources.push_back(second);
    auto count = [&](SelectionDef s) {
        SceneDef d = def;
        KeyframeDef k = testing::pointsKeyframe(1, 1200, 0, 10);
        k.selection = s;
        d.keyframes = {k};
        World w(d);
        w.step();
        return w.keyframeTargets(1)->particles.size();
    };
    SelectionDef s;
    QCOMPARE(count(s), std::size_t(1200));
    s.mode = SelectionMode::Count;
    s.count = 77;
    QCOMPARE(count(s), std::size_t(77));
    s.mode = SelectionMode::Group;
    s.group = 2;
    QCOMPARE(count(s), std::size_t(200));
    s.fraction = 0.5;
    QCOMPARE(count(s), std::size_t(100));
    s = {};
    s.mode = SelectionMode::Region;
    s.region.kind = RegionKind::Sphere;
    s.region.center = {10.0, 0.0, 0.0};
    s.region.radius = 1.5;
    QCOMPARE(count(s), std::size_t(200));
    s = {};
    s.mode = SelectionMode::IdRange;
    s.idFirst = 10;
    s.idLast = 19;
    QCOMPARE(count(s), std::size_t(10));
}

void TestSimKeyframes::velocityAndOpacityKeyframe()
{
    SceneDef def = testing::ballScene(300);
    def.forces = {testing::gravity(1)};
    KeyframeDef k;
    k.id = 8;
    k.kind = KeyframeKind::Attribute;
    k.activation = 5;
    k.arrival = 45;
    k.attributes.velocity = Vec3(0.0, 3.0, 0.0);
    k.attributes.opacity = 0.25;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(45);
    const auto& p = w.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
        QCOMPARE(p.vy()[i], 3.0f); // reached at tn despite gravity
        QCOMPARE(p.vx()[i], 0.0f);
        QCOMPARE(p.a()[i], 0.25f);
        QCOMPARE(p.r()[i], 0.8f); // colour untouched: only the opacity was keyed
    }
    w.step(); // after tn: free again, gravity acts
    QVERIFY(w.particles().vy()[0] < 3.0f);
}

void TestSimKeyframes::disabledKeyframeDoesNothing()
{
    SceneDef def = testing::ballScene(100);
    SceneDef off = def;
    off.keyframes = {testing::pointsKeyframe(1, 100, 0, 20)};
    off.keyframes[0].enabled = false;
    World a(def), b(off);
    a.advanceTo(30);
    b.advanceTo(30);
    QVERIFY(a.particles() == b.particles());
    QCOMPARE(b.keyframeTargets(1)->phase, KeyframePhase::Pending);
}

void TestSimKeyframes::arriveAtRest()
{
    const std::uint64_t n = 1000;
    SceneDef def = testing::ballScene(n);
    def.sources[0].velocity = {0.0, 4.0, 0.0};
    def.forces = {testing::gravity(1), testing::turbulence(2)};
    KeyframeDef k = testing::pointsKeyframe(1, n, 10, 130, 0.2);
    k.arriveAtRest = true;
    def.keyframes = {k};
    World w(def);
    w.advanceTo(130);
    const auto& p = w.particles();
    const auto* t = w.keyframeTargets(1);
    double worstX = 0.0, worstV = 0.0, plainV = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
        const auto i = t->particles[c];
        worstX = std::max(worstX, dist(p, i, t->tx[c], t->ty[c], t->tz[c]));
        worstV = std::max(worstV, std::sqrt(double(p.vx()[i]) * p.vx()[i] + double(p.vy()[i]) * p.vy()[i] + double(p.vz()[i]) * p.vz()[i]));
    }
    SceneDef plain = def;
    plain.keyframes[0].arriveAtRest = false;
    World q(plain);
    q.advanceTo(130);
    for (std::size_t i = 0; i < n; ++i)
        plainV = std::max(plainV, double(std::abs(q.particles().vy()[i])));
    QVERIFY2(worstX < 1e-5 * 6.0, qPrintable(QString::number(worstX)));
    // Only the forces of the second-to-last step (weighted by s ~ 1/N) remain in the velocity.
    QVERIFY2(worstV < 0.05, qPrintable(QString::number(worstV)));
    QVERIFY(plainV > 1.0); // without it the particles shoot through their targets
}

QTEST_GUILESS_MAIN(TestSimKeyframes)
#include "test_sim_keyframes.moc"
