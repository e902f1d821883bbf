// Obstacles (issue 6): free particles bounce off circles and polygons (restitution, friction);
// keyframed particles in Travel are not pushed (exact arrival), plausibility's hc steers them.

#include "sim_scenes.h"

#include "sim/world.h"

#include <QtTest>

#include <cmath>

using namespace ks;
using namespace ks::sim;

namespace {

ObstacleDef circle(double x, double y, double r, double restitution = 0.5, double friction = 0.2)
{
    ObstacleDef o;
    o.id = 1;
    o.name = "disk";
    o.kind = ObstacleKind::Circle;
    o.center = {x, y, 0.0};
    o.radius = r;
    o.restitution = restitution;
    o.friction = friction;
    return o;
}

// A square of side 2 centred at (0, -1.5) with a square hole, clockwise outer ring on purpose (the
// pushed-out side must not depend on the ring's orientation).
ObstacleDef squareWithHole(double restitution, double friction)
{
    ObstacleDef o;
    o.id = 2;
    o.name = "block";
    o.kind = ObstacleKind::Polygon;
    geometry::PolygonWithHoles part;
    part.outer.points = {{-1.0, -0.5}, {1.0, -0.5}, {1.0, -2.5}, {-1.0, -2.5}};
    part.holes.push_back({{{-0.3, -1.8}, {0.3, -1.8}, {0.3, -1.2}, {-0.3, -1.2}}});
    o.shape.parts.push_back(part);
    o.restitution = restitution;
    o.friction = friction;
    return o;
}

bool insideCircle(const ObstacleDef& o, float x, float y)
{
    const double dx = x - o.center.x(), dy = y - o.center.y();
    return dx * dx + dy * dy < o.radius * o.radius;
}

bool insideBlock(float x, float y)
{
    const bool outer = x > -1.0f && x < 1.0f && y > -2.5f && y < -0.5f;
    const bool hole = x > -0.3f && x < 0.3f && y > -1.8f && y < -1.2f;
    return outer && !hole;
}

// One free particle at `pos` with velocity `vel`, no forces.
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

} // namespace

class TestObstacles : public QObject
{
    Q_OBJECT

private slots:
    void freeParticlesNeverInsideCircle();
    void freeParticlesNeverInsidePolygon();
    void circleBounceSplitsVelocity();
    void polygonBounceSplitsVelocity();
    void disabledObstacleIsIgnored();
    void travellingParticlesAreNotPushed();
    void badObstaclesNameTheField();
};

void TestObstacles::freeParticlesNeverInsideCircle()
{
    SceneDef def = testing::ballScene(3000);
    def.sources[0].center = {0.0, 3.0, 0.0};
    def.sources[0].radius = 0.8;
    def.forces = {testing::gravity(1), testing::turbulence(2, 2, 3.0)};
    def.obstacles = {circle(0.0, 0.0, 1.0)};
    World w(def, {2});
    std::size_t touched = 0;
    for (int s = 0; s < 240; ++s) {
        w.step();
        const auto& p = w.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            QVERIFY(!insideCircle(def.obstacles[0], p.x()[i], p.y()[i]));
            const double r = std::hypot(double(p.x()[i]), double(p.y()[i]));
            touched += r < 1.001;
        }
    }
    QVERIFY(touched > 1000); // the smoke really landed on it
}

void TestObstacles::freeParticlesNeverInsidePolygon()
{
    SceneDef def = testing::ballScene(3000);
    def.sources[0].center = {0.0, 1.5, 0.0};
    def.sources[0].radius = 0.8;
    def.forces = {testing::gravity(1)};
    def.obstacles = {squareWithHole(0.3, 0.1)};
    World w(def);
    std::size_t onTop = 0;
    for (int s = 0; s < 240; ++s) {
        w.step();
        const auto& p = w.particles();
        for (std::size_t i = 0; i < p.size(); ++i)
            QVERIFY2(!insideBlock(p.x()[i], p.y()[i]), qPrintable(QString("(%1, %2)").arg(p.x()[i]).arg(p.y()[i])));
    }
    for (std::size_t i = 0; i < w.particles().size(); ++i)
        onTop += std::abs(w.particles().x()[i]) < 1.0f && std::abs(w.particles().y()[i] + 0.5f) < 0.05f;
    QVERIFY(onTop > 300); // resting on the top face
    // Particles that start in the hole stay in it (the hole is not solid).
    SceneDef hole = single({0.0, -1.5, 0.0}, {0.4, 0.3, 0.0});
    hole.obstacles = {squareWithHole(1.0, 0.0)};
    World h(hole);
    for (int s = 0; s < 600; ++s) {
        h.step();
        QVERIFY(std::abs(h.particles().x()[0]) < 0.3f && std::abs(h.particles().y()[0] + 1.5f) < 0.3f);
    }
}

void TestObstacles::circleBounceSplitsVelocity()
{
    const double e = 0.5, f = 0.2;
    const Vec3 v0(0.5, -3.0, 0.4);
    SceneDef def = single({0.3, 1.2, 0.0}, v0);
    def.obstacles = {circle(0.0, 0.0, 1.0, e, f)};
    World w(def);
    for (int s = 0; s < 60; ++s) {
        w.step();
        const auto& p = w.particles();
        const Vec3 v(p.vx()[0], p.vy()[0], p.vz()[0]);
        if ((v - v0).norm() < 1e-6)
            continue;
        // The first contact: pushed onto the circle, v split at the normal there.
        const Vec3 n = Vec3(p.x()[0], p.y()[0], 0.0).normalized();
        QVERIFY(std::abs(std::hypot(double(p.x()[0]), double(p.y()[0])) - 1.0) < 1e-3);
        const double vn = v0.dot(n);
        QVERIFY(vn < 0.0);
        const Vec3 expected = (1.0 - f) * (v0 - vn * n) - e * vn * n;
        QVERIFY2((v - expected).norm() < 1e-5, qPrintable(QString("v (%1, %2, %3)").arg(v.x()).arg(v.y()).arg(v.z())));
        return;
    }
    QFAIL("never touched the circle");
}

void TestObstacles::polygonBounceSplitsVelocity()
{
    // Straight down onto the top face: the normal is +y; v_y reverses x restitution, v_x and v_z
    // keep (1 - friction).
    for (const double e : {0.0, 0.3, 1.0}) {
        const double f = 0.25;
        SceneDef def = single({0.2, 0.0, 0.0}, {0.4, -2.0, 0.1});
        def.obstacles = {squareWithHole(e, f)};
        World w(def);
        bool hit = false;
        for (int s = 0; s < 60 && !hit; ++s) {
            w.step();
            const auto& p = w.particles();
            if (p.vy()[0] == -2.0f)
                continue;
            hit = true;
            QVERIFY(p.y()[0] > -0.5f && p.y()[0] < -0.499f);
            QVERIFY(std::abs(p.vy()[0] - 2.0 * e) < 1e-5);
            QVERIFY(std::abs(p.vx()[0] - 0.4 * (1.0 - f)) < 1e-5);
            QVERIFY(std::abs(p.vz()[0] - 0.1 * (1.0 - f)) < 1e-5);
        }
        QVERIFY(hit);
    }
}

void TestObstacles::disabledObstacleIsIgnored()
{
    SceneDef def = single({0.3, 1.2, 0.0}, {0.0, -3.0, 0.0});
    SceneDef none = def;
    def.obstacles = {circle(0.0, 0.0, 1.0)};
    def.obstacles[0].enabled = false;
    World a(def), b(none);
    a.advanceTo(60);
    b.advanceTo(60);
    QCOMPARE(a.stateHash(), b.stateHash());
}

void TestObstacles::travellingParticlesAreNotPushed()
{
    // A rock on the straight line: without plausibility, the keyframed particles pass through it
    // (counted in the diagnostics) and still arrive exactly; after the release, they collide.
    const std::uint64_t n = 500;
    SceneDef def = testing::ballScene(n);
    def.sources[0].center = {-2.0, 0.0, 0.0};
    def.sources[0].radius = 0.2;
    KeyframeDef k = testing::pointsKeyframe(1, n, 0, 120, 0.0);
    for (auto& q : k.target.points)
        q = {2.0 + 0.1 * (q.x() - 3.0), 0.1 * (q.y() - 2.0), 0.0};
    def.keyframes = {k};
    def.obstacles = {circle(0.0, 0.0, 0.4)};
    World w(def);
    w.advanceTo(120);
    QVERIFY(w.keyframeDiagnostics(1)->obstacleEntries > 100);
    const auto* t = w.keyframeTargets(1);
    for (std::size_t c = 0; c < t->particles.size(); ++c)
        QVERIFY(std::abs(w.particles().x()[t->particles[c]] - t->tx[c]) < 1e-5f);
}

void TestObstacles::badObstaclesNameTheField()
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
    SceneDef good = testing::ballScene(10);
    good.obstacles = {circle(0, 0, 1), squareWithHole(0.5, 0.5)};
    World::validate(good);
    SceneDef d = good;
    d.obstacles[0].radius = 0.0;
    expect(d, "obstacles[0].radius");
    d = good;
    d.obstacles[0].center = {std::nan(""), 0.0, 0.0};
    expect(d, "obstacles[0].center");
    d = good;
    d.obstacles[1].restitution = 1.5;
    expect(d, "obstacles[1].restitution");
    d = good;
    d.obstacles[1].friction = -0.1;
    expect(d, "obstacles[1].friction");
    d = good;
    d.obstacles[1].shape.parts[0].outer.points.resize(2);
    expect(d, "obstacles[1].shape.parts[0].outer");
    d = good;
    d.obstacles[1].shape = {};
    expect(d, "obstacles[1].shape");
    d = good;
    d.obstacles[1].id = 1;
    expect(d, "obstacles[1].id");
}

QTEST_GUILESS_MAIN(TestObstacles)
#include "test_obstacles.moc"
