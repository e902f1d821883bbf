// Determinism (1 vs N threads, checkpoints) and validation of bad parameters.

#include "sim_scenes.h"

#include "sim/world.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace ks;
using namespace ks::sim;

namespace {

// Everything at once: emission over time, several forces with a region, a position keyframe
// with hold + jittered release, a snapshot reform, an attribute keyframe and a density keyframe.
SceneDef busyScene()
{
    const std::uint64_t n = 6000;
    SceneDef def = testing::ballScene(n, 11);
    SourceDef stream = def.sources[0];
    stream.id = 2;
    stream.emission = EmissionMode::Rate;
    stream.rate = 3000.0;
    stream.count = 3000;
    stream.center = {-3.0, 0.0, 0.0};
    def.sources.push_back(stream);
    ForceDef vortex;
    vortex.id = 7;
    vortex.kind = ForceKind::Vortex;
    vortex.strength = 2.0;
    vortex.region.kind = RegionKind::Sphere;
    vortex.region.radius = 2.0;
    ForceDef lift;
    lift.id = 8;
    lift.kind = ForceKind::Buoyancy;
    lift.direction = {0.0, 1.0, 0.0};
    lift.strength = 3.0;
    def.forces = {testing::gravity(1), testing::drag(2), testing::turbulence(3, 2), vortex, lift};
    KeyframeDef form = testing::pointsKeyframe(1, n, 10, 70, 0.3);
    form.selection.mode = SelectionMode::Group;
    form.selection.group = 1;
    form.hold.duration = 20;
    form.hold.jitter = 0.3;
    form.release.kickJitter = 1.0;
    KeyframeDef reform;
    reform.id = 2;
    reform.activation = 100;
    reform.arrival = 150;
    reform.target.kind = TargetKind::Snapshot;
    reform.target.snapshotStep = 5;
    KeyframeDef tint;
    tint.id = 3;
    tint.kind = KeyframeKind::Attribute;
    tint.activation = 20;
    tint.arrival = 60;
    tint.attributes.color = Vec4(1.0, 0.5, 0.0, 0.8);
    tint.selection.mode = SelectionMode::Fraction;
    tint.selection.fraction = 0.3;
    KeyframeDef dens;
    dens.id = 4;
    dens.kind = KeyframeKind::Density;
    dens.activation = 155;
    dens.arrival = 200;
    dens.selection.mode = SelectionMode::Group;
    dens.selection.group = 2;
    DensityAreaDef area;
    geometry::PolygonWithHoles sq;
    sq.outer.points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
    area.shape.parts = {sq};
    area.fraction = 1.0;
    dens.density.areas = {area};
    def.keyframes = {form, reform, tint, dens};
    return def;
}

void expectError(const SceneDef& def, const char* message)
{
    try {
        World w(def);
        QFAIL(qPrintable(QString("no error, expected: %1").arg(message)));
    } catch (const ValidationError& e) {
        QCOMPARE(QString::fromStdString(e.what()), QString::fromLatin1(message));
    }
}

} // namespace

class TestSimDeterminism : public QObject
{
    Q_OBJECT

private slots:
    void oneVsTwoThreads();
    void fusedKernelEqualsPassBased_data();
    void fusedKernelEqualsPassBased();
    void saveRestoreEqualsStraightRun();
    void advanceToPastResimulates();
    void rejectsBadParameters();
    void neverNaN();
};

void TestSimDeterminism::oneVsTwoThreads()
{
    const SceneDef def = busyScene();
    World one(def, {1});
    World two(def, {2});
    World three(def, {3});
    for (std::int64_t s : {15, 65, 95, 160, 210}) {
        one.advanceTo(s);
        two.advanceTo(s);
        three.advanceTo(s);
        QCOMPARE(two.stateHash(), one.stateHash());
        QCOMPARE(three.stateHash(), one.stateHash());
    }
    QVERIFY(one.particles() == two.particles());
    QCOMPARE(one.particles().size(), std::size_t(9000));
}

void TestSimDeterminism::fusedKernelEqualsPassBased_data()
{
    // Scenes the fused kernel takes (fused_kernel.h): drag and one-octave turbulence in either list
    // order, half the particles keyframed (free and driven lanes in one chunk), release to free
    // chunks after arrival, and plausibility (candidate lanes fused, detours on the real step).
    QTest::addColumn<int>("variant");
    QTest::newRow("drag, turbulence") << 0;
    QTest::newRow("turbulence, drag; half keyframed") << 1;
    QTest::newRow("plausibility with detours") << 2;
}

void TestSimDeterminism::fusedKernelEqualsPassBased()
{
    QFETCH(int, variant);
    SceneDef def = testing::benchScene(5000, 1, 120);
    if (variant == 1) {
        def.forces = {testing::turbulence(3, 1), testing::gravity(1), testing::drag(2)};
        def.keyframes[0].selection.mode = SelectionMode::Fraction;
        def.keyframes[0].selection.fraction = 0.5;
    }
    if (variant == 2) {
        auto& pd = def.keyframes[0].plausibility;
        pd.enabled = true;
        pd.window = 8;
        pd.maxAttempts = 4;
        pd.cadence = 3;
        pd.detour = 0.5;
    }
    for (const int threads : {1, 3}) {
        World fused(def, {threads, true});
        World passes(def, {threads, false});
        for (int s = 1; s <= 160; ++s) {
            fused.step();
            passes.step();
            if (s % 40 == 0)
                QCOMPARE(fused.stateHash(), passes.stateHash());
        }
    }
}

void TestSimDeterminism::saveRestoreEqualsStraightRun()
{
    const SceneDef def = busyScene();
    World straight(def);
    straight.advanceTo(210);
    for (std::int64_t at : {0, 3, 40, 75, 120, 180}) {
        World first(def);
        first.advanceTo(at);
        const WorldState state = first.saveState();
        QVERIFY(state.bytes() > 0);
        World resumed(def, {2});
        resumed.advanceTo(17);
        resumed.restoreState(state);
        QCOMPARE(resumed.currentStep(), at);
        QCOMPARE(resumed.stateHash(), first.stateHash());
        resumed.advanceTo(210);
        QCOMPARE(resumed.stateHash(), straight.stateHash());
    }
}

void TestSimDeterminism::advanceToPastResimulates()
{
    const SceneDef def = busyScene();
    World w(def);
    w.advanceTo(80);
    const auto h80 = w.stateHash();
    w.advanceTo(130);
    w.advanceTo(80);
    QCOMPARE(w.stateHash(), h80);
}

void TestSimDeterminism::rejectsBadParameters()
{
    SceneDef def = testing::ballScene(10);
    def.keyframes = {testing::pointsKeyframe(1, 10, 0, 30)};
    {
        SceneDef d = def;
        d.keyframes[0].activation = 12;
        d.keyframes[0].arrival = 12;
        expectError(d, "keyframes[0].arrival: must be after activation (12)");
    }
    {
        SceneDef d = def;
        d.keyframes.push_back(d.keyframes[0]);
        d.keyframes[1].id = 2;
        d.keyframes[1].hold.duration = -3;
        expectError(d, "keyframes[1].hold.duration: must be >= 0 (got -3)");
    }
    {
        SceneDef d = def;
        d.keyframes.push_back(d.keyframes[0]);
        expectError(d, "keyframes[1].id: is used twice (1)");
    }
    {
        SceneDef d = def;
        d.forces = {testing::gravity(1, std::numeric_limits<double>::quiet_NaN())};
        expectError(d, "forces[0].strength: must be a finite number (got nan)");
    }
    {
        SceneDef d = def;
        d.grid.substeps = 0;
        expectError(d, "grid.substeps: must be in [1, 1000] (got 0)");
    }
    {
        SceneDef d = def;
        d.sources[0].count = 1'000'000'000'000ULL;
        expectError(d, "sources[0].count: is absurd (1000000000000 > 100000000)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].rMin = 1.0;
        expectError(d, "keyframes[0].rMin: must be in [0, 1) (got 1)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].target.kind = TargetKind::Snapshot;
        d.keyframes[0].target.snapshotStep = 5;
        d.keyframes[0].activation = 2;
        expectError(d, "keyframes[0].target.snapshotStep: must be at or before activation (2)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].target.points[3].y() = std::numeric_limits<double>::infinity();
        expectError(d, "keyframes[0].target.points[3]: must be finite numbers");
    }
    {
        SceneDef d = def;
        d.forces = {testing::turbulence(1, 12)};
        expectError(d, "forces[0].octaves: must be in [1, 8] (got 12)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].hold.stiffness = 1e6;
        expectError(d, "keyframes[0].hold.stiffness: is too stiff for the time step (h * sqrt(stiffness) = 8.33333, must be < 1)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].selection.mode = SelectionMode::Group;
        d.keyframes[0].selection.group = 9;
        expectError(d, "keyframes[0].selection.group: names no source (9)");
    }
    {
        SceneDef d = def;
        d.keyframes[0].target.kind = TargetKind::Shape;
        geometry::PolygonWithHoles bow; // self-intersecting: rejected by the geometry at activation
        bow.outer.points = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
        d.keyframes[0].target.shape.parts = {bow};
        World w(d);
        for (int attempt = 0; attempt < 2; ++attempt) { // stays pending: the same error again
            try {
                w.step();
                QFAIL("expected a ValidationError");
            } catch (const ValidationError& e) {
                QCOMPARE(e.field(), std::string("keyframes[0].target.shape"));
            }
        }
        QCOMPARE(w.currentStep(), std::int64_t(0));
        QCOMPARE(w.keyframeTargets(1)->phase, KeyframePhase::Pending);
    }
}

void TestSimDeterminism::neverNaN()
{
    // Extreme but valid parameters: a huge attractor at a particle's position, strong turbulence.
    SceneDef def = testing::ballScene(500);
    ForceDef a;
    a.id = 5;
    a.kind = ForceKind::Attractor;
    a.strength = 1e4;
    a.falloff = 1e-6;
    def.forces = {a, testing::turbulence(2, 8, 1e3)};
    def.keyframes = {testing::pointsKeyframe(1, 500, 0, 2)};
    World w(def);
    w.advanceTo(200);
    for (const float v : w.particles().x())
        QVERIFY(std::isfinite(v));
}

QTEST_GUILESS_MAIN(TestSimDeterminism)
#include "test_sim_determinism.moc"
