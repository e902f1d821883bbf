// Density keyframes into 3D volumes (issue 16): boxes, spheres and closed meshes as target areas.
// The counts inside each volume at arrival are the asked shares, the kd refinement splits along z
// when that is the longest axis, and the result is the same for any thread count. Inside tests
// here are the closed forms of the solids, not geometry::Volume.

#include "sim_scenes.h"
#include "solid_meshes.h"

#include "sim/validation_error.h"
#include "sim/world.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace ks;
using namespace ks::sim;

namespace {

DensityAreaDef boxArea(Vec3 c, Vec3 h, double fraction)
{
    DensityAreaDef a;
    geometry::VolumeDef v;
    v.kind = geometry::VolumeKind::Box;
    v.center = c;
    v.halfExtents = h;
    a.volume = v;
    a.fraction = fraction;
    return a;
}

DensityAreaDef sphereArea(Vec3 c, double r, std::uint64_t count)
{
    DensityAreaDef a;
    geometry::VolumeDef v;
    v.kind = geometry::VolumeKind::Sphere;
    v.center = c;
    v.radius = r;
    a.volume = v;
    a.count = count;
    return a;
}

DensityAreaDef octahedronArea(Vec3 c, double r, double fraction)
{
    DensityAreaDef a;
    geometry::VolumeDef v;
    v.kind = geometry::VolumeKind::Mesh;
    v.mesh = testing::octahedronMesh(c, r);
    a.volume = v;
    a.fraction = fraction;
    return a;
}

KeyframeDef densityKeyframe(std::vector<DensityAreaDef> areas)
{
    KeyframeDef k;
    k.id = 4;
    k.kind = KeyframeKind::Density;
    k.activation = 10;
    k.arrival = 100;
    k.hold.duration = 10;
    k.density.areas = std::move(areas);
    return k;
}

bool inBox(const ParticleBuffer& p, std::size_t i, Vec3 c, Vec3 h, double eps)
{
    return std::abs(p.x()[i] - c.x()) < h.x() + eps && std::abs(p.y()[i] - c.y()) < h.y() + eps
        && std::abs(p.z()[i] - c.z()) < h.z() + eps;
}

bool inSphere(const ParticleBuffer& p, std::size_t i, Vec3 c, double r, double eps)
{
    return (Vec3(p.x()[i], p.y()[i], p.z()[i]) - c).norm() < r + eps;
}

bool inOctahedron(const ParticleBuffer& p, std::size_t i, Vec3 c, double r, double eps)
{
    return (Vec3(p.x()[i], p.y()[i], p.z()[i]) - c).cwiseAbs().sum() < r + eps;
}

} // namespace

class TestDensityVolumes : public QObject
{
    Q_OBJECT

private slots:
    void countsInsideEachVolumeAtArrival_data();
    void countsInsideEachVolumeAtArrival();
    void refinementSplitsAlongZ();
    void sameForAnyThreadCount();
    void badVolumesNameTheField();
};

void TestDensityVolumes::countsInsideEachVolumeAtArrival_data()
{
    QTest::addColumn<int>("method");
    QTest::addColumn<bool>("turbulent");
    QTest::newRow("centre of mass, turbulence") << int(DensityMethod::CenterOfMass) << true;
    QTest::newRow("centre of mass, no forces") << int(DensityMethod::CenterOfMass) << false;
    QTest::newRow("random destination, turbulence") << int(DensityMethod::RandomDestination) << true;
}

void TestDensityVolumes::countsInsideEachVolumeAtArrival()
{
    QFETCH(int, method);
    QFETCH(bool, turbulent);
    const std::uint64_t n = 3000;
    SceneDef def = testing::ballScene(n);
    if (turbulent)
        def.forces = {testing::gravity(1), testing::turbulence(2, 2, 10.0)};
    // A box in front of the plane, a sphere behind it, an octahedron above: shares 0.4, 600
    // particles (0.2) and 0.3; the remaining 10 % stay free.
    const Vec3 bc(-3.0, 0.0, 2.0), bh(0.8, 0.5, 1.2), sc(3.0, 0.5, -2.5), oc(0.0, 3.0, 1.0);
    KeyframeDef k = densityKeyframe({boxArea(bc, bh, 0.4), sphereArea(sc, 0.9, 600), octahedronArea(oc, 1.1, 0.3)});
    k.density.method = DensityMethod(method);
    def.keyframes = {k};
    World w(def, {2});
    w.advanceTo(100);
    const auto& p = w.particles();
    std::size_t inB = 0, inS = 0, inO = 0;
    for (std::size_t i = 0; i < n; ++i) {
        inB += inBox(p, i, bc, bh, 1e-4);
        inS += inSphere(p, i, sc, 0.9, 1e-4);
        inO += inOctahedron(p, i, oc, 1.1, 1e-4);
    }
    // Free particles of a turbulent ball may drift into a volume: at most a handful.
    const std::size_t slack = turbulent ? 30 : 0;
    QVERIFY2(inB >= 1200 && inB <= 1200 + slack, qPrintable(QString::number(inB)));
    QVERIFY2(inS >= 600 && inS <= 600 + slack, qPrintable(QString::number(inS)));
    QVERIFY2(inO >= 900 && inO <= 900 + slack, qPrintable(QString::number(inO)));
    // The driven particles themselves: each in its own volume, on its own point, filling it in 3D.
    const KeyframeTargets* t = w.keyframeTargets(4);
    QCOMPARE(t->particles.size(), std::size_t(2700));
    double zLo = 1e9, zHi = -1e9;
    for (std::size_t c = 0; c < t->particles.size(); ++c) {
        const std::uint32_t i = t->particles[c];
        const bool inside = t->area[c] == 0 ? inBox(p, i, bc, bh, 1e-4)
                          : t->area[c] == 1 ? inSphere(p, i, sc, 0.9, 1e-4)
                                            : inOctahedron(p, i, oc, 1.1, 1e-4);
        QVERIFY(inside);
        QVERIFY((Vec3(p.x()[i], p.y()[i], p.z()[i]) - Vec3(t->tx[c], t->ty[c], t->tz[c])).norm() < 1e-4);
        if (t->area[c] == 0) {
            zLo = std::min(zLo, double(p.z()[i]));
            zHi = std::max(zHi, double(p.z()[i]));
        }
    }
    QVERIFY(zHi - zLo > 2.0 * bh.z() * 0.95); // the box is filled through its depth
}

void TestDensityVolumes::refinementSplitsAlongZ()
{
    // Particles on a thin line along z, at rest, no forces: a division moves rigidly under its common
    // a_key, so each split is made on the particles' starting z order. The box is deepest in z, so
    // the first splits are along z: the lower half of the particles by z ends on the lower half of
    // the points by z, and so on down the tree.
    SceneDef def;
    def.grid = {30, 4};
    SourceDef s;
    s.id = 1;
    s.shape = SourceShape::Points;
    const int n = 256;
    for (int i = 0; i < n; ++i)
        s.points.push_back({0.001 * std::sin(i * 1.7), 0.001 * std::cos(i * 2.3), -2.0 + 4.0 * i / (n - 1)});
    def.sources = {s};
    def.keyframes = {densityKeyframe({boxArea({4.0, 1.0, 0.0}, {0.3, 0.3, 3.0}, 1.0)})};
    World w(def);
    w.advanceTo(100);
    const auto& p = w.particles();
    std::vector<std::pair<float, float>> zz; // (start z, end z), particle i started at points[i]
    for (int i = 0; i < n; ++i)
        zz.push_back({static_cast<float>(s.points[static_cast<std::size_t>(i)].z()), p.z()[static_cast<std::size_t>(i)]});
    std::sort(zz.begin(), zz.end());
    // The halves and the quarters by starting z end in z ranges that follow each other (deeper
    // groups are near neighbours whose order the last steps' re-splits may exchange).
    for (const int groups : {2, 4}) {
        float prevMax = -1e9f;
        for (int g = 0; g < groups; ++g) {
            float lo = 1e9f, hi = -1e9f;
            for (int i = g * n / groups; i < (g + 1) * n / groups; ++i) {
                lo = std::min(lo, zz[static_cast<std::size_t>(i)].second);
                hi = std::max(hi, zz[static_cast<std::size_t>(i)].second);
            }
            QVERIFY2(lo >= prevMax, qPrintable(QString("%1 groups, group %2: %3 < %4").arg(groups).arg(g).arg(lo).arg(prevMax)));
            prevMax = hi;
        }
    }
}

void TestDensityVolumes::sameForAnyThreadCount()
{
    SceneDef def = testing::ballScene(5000);
    def.forces = {testing::gravity(1), testing::turbulence(2, 2, 6.0)};
    def.keyframes = {densityKeyframe({boxArea({-3.0, 0.0, 1.0}, {0.5, 0.5, 1.5}, 0.5),
                                      octahedronArea({2.0, 1.0, -1.0}, 1.0, 0.5)})};
    std::uint64_t hash = 0;
    for (const int threads : {1, 2, 3}) {
        World w(def, {threads});
        w.advanceTo(110);
        if (threads == 1)
            hash = w.stateHash();
        QCOMPARE(w.stateHash(), hash);
    }
}

void TestDensityVolumes::badVolumesNameTheField()
{
    auto error = [](SceneDef def) -> QString {
        try {
            World w(std::move(def));
            w.advanceTo(20);
        } catch (const ValidationError& e) {
            return QString::fromStdString(e.what());
        }
        return {};
    };
    SceneDef def = testing::ballScene(500);
    def.keyframes = {densityKeyframe({boxArea({0, 0, 0}, {0.5, -1.0, 0.5}, 1.0)})};
    QVERIFY2(error(def).startsWith("keyframes[0].density.areas[0].volume.halfExtents.y"), qPrintable(error(def)));
    DensityAreaDef open = octahedronArea({0, 0, 0}, 1.0, 1.0);
    open.volume->mesh.closed = false;
    def.keyframes = {densityKeyframe({open})};
    QVERIFY2(error(def).startsWith("keyframes[0].density.areas[0].volume.mesh"), qPrintable(error(def)));
    open.volume->mesh.closed = true;
    open.volume->mesh.triangles.pop_back();
    def.keyframes = {densityKeyframe({open})};
    QVERIFY2(error(def).startsWith("keyframes[0].density.areas[0].volume"), qPrintable(error(def)));
}

QTEST_APPLESS_MAIN(TestDensityVolumes)
#include "test_density_volumes.moc"
