// Obstacles in 3D (issue 16): spheres, boxes and closed meshes. Free particles never end inside
// one and bounce off along the surface normal (restitution, friction); travelling particles are
// counted where the solid really is in 3D, and plausibility's hc steers them around it. Inside
// tests here are the closed forms of the solids, not geometry::Volume.

#include "sim_scenes.h"
#include "solid_meshes.h"

#include "sim/validation_error.h"
#include "sim/world.h"

#include <QtTest>

#include <cmath>

using namespace ks;
using namespace ks::sim;

namespace {

ObstacleDef sphere(Vec3 c, double r, double restitution = 0.5, double friction = 0.2)
{
    ObstacleDef o;
    o.id = 1;
    o.name = "ball";
    o.kind = ObstacleKind::Sphere;
    o.center = c;
    o.radius = r;
    o.restitution = restitution;
    o.friction = friction;
    return o;
}

ObstacleDef box(Vec3 c, Vec3 h, double restitution = 0.5, double friction = 0.2)
{
    ObstacleDef o = sphere(c, 0.1, restitution, friction);
    o.name = "crate";
    o.kind = ObstacleKind::Box;
    o.halfExtents = h;
    return o;
}

ObstacleDef octahedron(Vec3 c, double r, double restitution = 0.5, double friction = 0.2)
{
    ObstacleDef o = sphere(c, 0.1, restitution, friction);
    o.name = "gem";
    o.kind = ObstacleKind::Mesh;
    o.mesh = testing::octahedronMesh(c, r);
    return o;
}

// Depth of p inside the solid (> 0 inside), by its closed form.
double depth(const ObstacleDef& o, const Vec3& p)
{
    switch (o.kind) {
    case ObstacleKind::Sphere:
        return o.radius - (p - o.center).norm();
    case ObstacleKind::Box:
        return (o.halfExtents - (p - o.center).cwiseAbs()).minCoeff();
    case ObstacleKind::Mesh: {
        const double r = o.mesh.vertices[0].x() - o.center.x();
        return (r - (p - o.center).cwiseAbs().sum()) / std::sqrt(3.0);
    }
    default:
        return -1.0;
    }
}

SceneDef single(Vec3 pos, Vec3 vel)
{
    SceneDef def;
    def.grid = {30, 4};
    SourceDef s;
    s.id = 1;
    s.shape = SourceShape::Points;
    s.points = {pos};
    s.velocity = vel;
    def.sources = {s};
    return def;
}

// Runs one particle until its velocity first changes; that is the contact.
bool firstContact(World& w, const Vec3& v0, Vec3& x, Vec3& v)
{
    for (int s = 0; s < 120; ++s) {
        w.step();
        const auto& p = w.particles();
        v = Vec3(p.vx()[0], p.vy()[0], p.vz()[0]);
        x = Vec3(p.x()[0], p.y()[0], p.z()[0]);
        if ((v - v0).norm() > 1e-6)
            return true;
    }
    return false;
}

// The obstacle scene of the plausibility tests turned on its side: a ball at (-2, 0, 0) sent to a
// small cloud at (2, 0, 0) with a wind along +z that pushes the paths into a solid above the
// straight line in z (and only in z: seen from the front, the solid covers the line).
SceneDef windIntoSolid(std::uint64_t n, const ObstacleDef& solid)
{
    SceneDef def = testing::ballScene(n);
    def.sources[0].center = {-2.0, 0.0, 0.0};
    def.sources[0].radius = 0.3;
    def.sources[0].velocityJitter = 0.05;
    def.forces = {testing::wind(1, {0.0, 0.0, 8.0})};
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 120, 0.0);
    for (auto& q : k.target.points)
        q = {2.0 + 0.1 * (q.x() - 3.0), 0.1 * (q.y() - 2.0), 0.0};
    def.keyframes = {k};
    def.obstacles = {solid};
    return def;
}

} // namespace

class TestObstacles3d : public QObject
{
    Q_OBJECT

private slots:
    void freeParticlesNeverInside_data();
    void freeParticlesNeverInside();
    void boxFaceBounce();
    void meshFaceBounce();
    void sphereBounce();
    void solidsAreSolidOnlyWhereTheyAre();
    void plausibilityAvoidsSolids();
    void badObstaclesNameTheField();
};

void TestObstacles3d::freeParticlesNeverInside_data()
{
    QTest::addColumn<int>("which");
    QTest::newRow("sphere") << 0;
    QTest::newRow("box") << 1;
    QTest::newRow("mesh") << 2;
}

void TestObstacles3d::freeParticlesNeverInside()
{
    QFETCH(int, which);
    const ObstacleDef o = which == 0 ? sphere({0.0, 0.0, 0.3}, 1.0)
                        : which == 1 ? box({0.0, 0.0, 0.3}, {1.0, 0.6, 0.8})
                                     : octahedron({0.0, 0.0, 0.3}, 1.2);
    SceneDef def = testing::ballScene(3000);
    def.sources[0].center = {0.0, 3.0, 0.0};
    def.sources[0].radius = 0.8;
    def.forces = {testing::gravity(1), testing::turbulence(2, 2, 3.0)};
    def.obstacles = {o};
    World w(def, {2});
    std::size_t touched = 0;
    for (int s = 0; s < 240; ++s) {
        w.step();
        const auto& p = w.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double d = depth(o, Vec3(p.x()[i], p.y()[i], p.z()[i]));
            QVERIFY2(d < 1e-6, qPrintable(QString("step %1 particle %2 depth %3").arg(s).arg(i).arg(d)));
            touched += d > -2e-3;
        }
    }
    QVERIFY2(touched > 1000, qPrintable(QString::number(touched))); // the smoke really landed on it
}

void TestObstacles3d::boxFaceBounce()
{
    // Onto the +z face from in front: v_z reverses times restitution, v_x and v_y keep
    // (1 - friction); the particle sits just outside the face.
    for (const double e : {0.0, 0.4, 1.0}) {
        const double f = 0.25;
        const Vec3 v0(0.3, -0.2, -3.0);
        SceneDef def = single({0.1, 0.2, 1.5}, v0);
        def.obstacles = {box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, e, f)};
        World w(def);
        Vec3 x, v;
        QVERIFY(firstContact(w, v0, x, v));
        QVERIFY2(x.z() > 1.0 && x.z() < 1.001, qPrintable(QString::number(x.z())));
        QVERIFY(std::abs(v.z() - 3.0 * e) < 1e-5);
        QVERIFY(std::abs(v.x() - 0.3 * (1.0 - f)) < 1e-5);
        QVERIFY(std::abs(v.y() + 0.2 * (1.0 - f)) < 1e-5);
    }
    // Onto the -x face.
    const Vec3 v0(2.5, 0.4, 0.1);
    SceneDef def = single({-2.0, 0.3, -0.2}, v0);
    def.obstacles = {box({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, 0.5, 0.1)};
    World w(def);
    Vec3 x, v;
    QVERIFY(firstContact(w, v0, x, v));
    QVERIFY(x.x() < -1.0 && x.x() > -1.001);
    QVERIFY((v - Vec3(-1.25, 0.36, 0.09)).norm() < 1e-5);
}

void TestObstacles3d::meshFaceBounce()
{
    // Onto the (+,+,+) face of an octahedron: n = (1,1,1)/sqrt(3), v = v_n n + v_t becomes
    // -e v_n n + (1 - f) v_t.
    const double e = 0.6, f = 0.3;
    const Vec3 n = Vec3(1, 1, 1).normalized();
    const Vec3 tangent = Vec3(1, -1, 0).normalized();
    const Vec3 v0 = -2.0 * n + 0.5 * tangent;
    SceneDef def = single(Vec3(1.0, 1.0, 1.0) * 0.8 - 0.1 * tangent, v0);
    def.obstacles = {octahedron({0.0, 0.0, 0.0}, 1.0, e, f)};
    World w(def);
    Vec3 x, v;
    QVERIFY(firstContact(w, v0, x, v));
    const double vn = v0.dot(n);
    const Vec3 expected = (1.0 - f) * (v0 - vn * n) - e * vn * n;
    QVERIFY2((v - expected).norm() < 1e-5, qPrintable(QString("v (%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z())));
    QVERIFY(std::abs(x.sum() - 1.0) < 1e-3 && x.sum() > 1.0); // on the face's plane, outside
}

void TestObstacles3d::sphereBounce()
{
    const double e = 0.5, f = 0.2;
    const Vec3 c(0.0, 0.0, 1.0), v0(0.5, 0.4, -3.0);
    SceneDef def = single({0.3, 0.2, 3.0}, v0);
    def.obstacles = {sphere(c, 1.0, e, f)};
    World w(def);
    Vec3 x, v;
    QVERIFY(firstContact(w, v0, x, v));
    const Vec3 n = (x - c).normalized();
    QVERIFY(std::abs((x - c).norm() - 1.0) < 1e-3);
    const double vn = v0.dot(n);
    QVERIFY(vn < 0.0);
    const Vec3 expected = (1.0 - f) * (v0 - vn * n) - e * vn * n;
    QVERIFY((v - expected).norm() < 1e-5);
}

void TestObstacles3d::solidsAreSolidOnlyWhereTheyAre()
{
    // A box on the straight line of a keyframe counts its travelling particles' entries; moved
    // 3 units back in z (the same rectangle seen from the front, where a prism would count them
    // all the same) it counts none.
    const std::uint64_t n = 500;
    SceneDef def = testing::ballScene(n);
    def.sources[0].center = {-2.0, 0.0, 0.0};
    def.sources[0].radius = 0.2;
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 120, 0.0);
    for (auto& q : k.target.points)
        q = {2.0 + 0.1 * (q.x() - 3.0), 0.1 * (q.y() - 2.0), 0.0};
    def.keyframes = {k};
    def.obstacles = {box({0.0, 0.0, 0.0}, {0.3, 0.4, 0.4})};
    World on(def);
    on.advanceTo(120);
    QVERIFY(on.keyframeDiagnostics(1)->obstacleEntries > 100);
    def.obstacles[0].center = {0.0, 0.0, -3.0};
    World behind(def);
    behind.advanceTo(120);
    QCOMPARE(behind.keyframeDiagnostics(1)->obstacleEntries, std::uint64_t(0));
    const auto* t = behind.keyframeTargets(1);
    for (std::size_t c = 0; c < t->particles.size(); ++c)
        QVERIFY(std::abs(behind.particles().z()[t->particles[c]] - t->tz[c]) < 1e-5f);
}

void TestObstacles3d::plausibilityAvoidsSolids()
{
    // hc in 3D: the wind along z pushes the paths into a sphere (or a mesh) above the line in z;
    // with plausibility no keyframed particle ends a step inside the sphere, and hardly any inside
    // the octahedron (its faces reach down toward the line: 19 of 3971 particle-steps remain).
    for (const ObstacleDef& o : {sphere({0.0, 0.0, 0.8}, 0.45), octahedron({0.0, 0.0, 0.8}, 0.6)}) {
        SceneDef def = windIntoSolid(1000, o);
        World off(def);
        off.advanceTo(120);
        const std::uint64_t offEntries = off.keyframeDiagnostics(1)->obstacleEntries;
        auto& pd = def.keyframes[0].plausibility;
        pd.enabled = true;
        pd.maxAttempts = 16;
        pd.cadence = 10;
        World on(def, {2});
        on.advanceTo(120);
        const std::uint64_t onEntries = on.keyframeDiagnostics(1)->obstacleEntries;
        qInfo("%s: particle-steps inside %llu without plausibility, %llu with", o.name.c_str(),
              (unsigned long long)offEntries, (unsigned long long)onEntries);
        QVERIFY(offEntries > 1000);
        if (o.kind == ObstacleKind::Sphere)
            QCOMPARE(onEntries, std::uint64_t(0));
        else
            QVERIFY(onEntries * 100 < offEntries);
    }
}

void TestObstacles3d::badObstaclesNameTheField()
{
    auto error = [](SceneDef def) -> QString {
        try {
            World w(std::move(def));
            w.step();
        } catch (const ValidationError& e) {
            return QString::fromStdString(e.what());
        }
        return {};
    };
    SceneDef def = testing::ballScene(10);
    def.obstacles = {sphere({0, 0, 0}, 0.0)};
    QVERIFY(error(def).startsWith("obstacles[0].radius"));
    def.obstacles = {box({0, 0, 0}, {1, 1, -1})};
    QVERIFY(error(def).startsWith("obstacles[0].halfExtents.z"));
    def.obstacles = {octahedron({0, 0, 0}, 1)};
    def.obstacles[0].mesh.closed = false;
    QVERIFY(error(def).startsWith("obstacles[0].mesh"));
    def.obstacles[0].mesh.closed = true;
    def.obstacles[0].mesh.triangles.pop_back();
    QVERIFY2(error(def).startsWith("obstacles[0].mesh: mesh is open"), qPrintable(error(def)));
    def.obstacles = {octahedron({0, 0, 0}, 1)};
    QVERIFY(error(def).isEmpty());
}

QTEST_GUILESS_MAIN(TestObstacles3d)
#include "test_obstacles_3d.moc"
