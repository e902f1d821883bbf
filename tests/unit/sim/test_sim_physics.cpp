// Free physics: integrator, forces, sources and emission, curl noise.

#include "sim_scenes.h"

#include "sim/curl_noise.h"
#include "sim/world.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace ks;
using namespace ks::sim;

class TestSimPhysics : public QObject
{
    Q_OBJECT

private slots:
    void ballisticPath();
    void dragSlowsDown();
    void attractorPullsVortexSwirls();
    void regionAndWindowLimitForce();
    void sourcesShapes();
    void emissionRate();
    void pointsSourceColours();
    void cosTurnsAccurate();
    void curlNoiseDivergenceFree();
    void bytesPerParticle();
};

void TestSimPhysics::ballisticPath()
{
    SceneDef def;
    def.grid = {30, 4};
    SourceDef s;
    s.id = 1;
    s.shape = SourceShape::Points;
    s.points = {{0.0, 1.0, 0.0}};
    s.velocity = {2.0, 5.0, -1.0};
    def.sources = {s};
    def.forces = {testing::gravity(1, 9.81)};
    World w(def);
    const double h = w.stepSeconds();
    const int steps = 120;
    w.advanceTo(steps);
    const auto& p = w.particles();
    // Semi-implicit Euler under constant g: x_k = x0 + k h v0 + h^2 g k (k + 1) / 2 exactly,
    // and within h (v0 + g t / 2) ... O(h) of the continuous parabola.
    const double t = steps * h;
    const double k = steps;
    QVERIFY(std::abs(p.x()[0] - (0.0 + 2.0 * t)) < 1e-4);
    QVERIFY(std::abs(p.y()[0] - (1.0 + k * h * 5.0 - 9.81 * h * h * k * (k + 1) / 2)) < 1e-4);
    QVERIFY(std::abs(p.y()[0] - (1.0 + 5.0 * t - 0.5 * 9.81 * t * t)) < 9.81 * t * h);
    QVERIFY(std::abs(p.z()[0] - (-1.0 * t)) < 1e-4);
    QVERIFY(std::abs(p.vy()[0] - (5.0 - 9.81 * t)) < 1e-4);
    QVERIFY(std::abs(p.age[0] - t) < 1e-4);
}

void TestSimPhysics::dragSlowsDown()
{
    SceneDef def = testing::ballScene(100);
    def.sources[0].velocity = {3.0, 0.0, 0.0};
    def.sources[0].velocityJitter = 0.0;
    ForceDef d = testing::drag(1, 1.0);
    d.quadratic = 0.0;
    def.forces = {d};
    World w(def);
    w.advanceTo(120); // 1 s: v = 3 (1 - h)^120 ~ 3 e^-1
    const double expect = 3.0 * std::pow(1.0 - w.stepSeconds(), 120);
    QVERIFY(std::abs(w.particles().vx()[0] - expect) < 1e-4);
}

void TestSimPhysics::attractorPullsVortexSwirls()
{
    SceneDef def;
    SourceDef s;
    s.id = 1;
    s.shape = SourceShape::Points;
    s.points = {{2.0, 0.0, 0.0}};
    def.sources = {s};
    ForceDef a;
    a.kind = ForceKind::Attractor;
    a.strength = 3.0;
    a.center = {0.0, 0.0, 0.0};
    def.forces = {a};
    World w(def);
    w.step();
    QVERIFY(w.particles().vx()[0] < 0.0f);
    def.forces[0].strength = -3.0;
    World r(def);
    r.step();
    QVERIFY(r.particles().vx()[0] > 0.0f);
    ForceDef v;
    v.kind = ForceKind::Vortex;
    v.strength = 5.0;
    v.axis = {0.0, 0.0, 1.0};
    def.forces = {v};
    World sw(def);
    sw.step();
    QVERIFY(sw.particles().vy()[0] > 0.0f); // counter-clockwise about +z
    QCOMPARE(sw.particles().vz()[0], 0.0f);
}

void TestSimPhysics::regionAndWindowLimitForce()
{
    SceneDef def;
    SourceDef s;
    s.id = 1;
    s.shape = SourceShape::Points;
    s.points = {{0.0, 0.0, 0.0}, {5.0, 0.0, 0.0}};
    def.sources = {s};
    ForceDef g = testing::gravity(1);
    g.region.kind = RegionKind::Sphere;
    g.region.radius = 1.0;
    g.windowStart = 2;
    g.windowEnd = 4;
    def.forces = {g};
    World w(def);
    w.advanceTo(2);
    QCOMPARE(w.particles().vy()[0], 0.0f);
    w.advanceTo(4);
    QVERIFY(w.particles().vy()[0] < 0.0f);
    QCOMPARE(w.particles().vy()[1], 0.0f);
    const float v4 = w.particles().vy()[0];
    w.advanceTo(8);
    QCOMPARE(w.particles().vy()[0], v4);
}

void TestSimPhysics::sourcesShapes()
{
    SceneDef def;
    SourceDef ball;
    ball.id = 1;
    ball.count = 2000;
    ball.radius = 2.0;
    ball.center = {1.0, 1.0, 1.0};
    SourceDef disk = ball;
    disk.id = 2;
    disk.shape = SourceShape::Disk;
    SourceDef rect = ball;
    rect.id = 3;
    rect.shape = SourceShape::Rectangle;
    rect.halfExtents = {3.0, 1.0, 0.0};
    def.sources = {ball, disk, rect};
    World w(def);
    const auto& p = w.particles();
    QCOMPARE(p.size(), std::size_t(6000));
    double meanR = 0.0;
    for (std::size_t i = 0; i < 6000; ++i) {
        const double dx = p.x()[i] - 1.0, dy = p.y()[i] - 1.0, dz = p.z()[i] - 1.0;
        const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (i < 2000) {
            QVERIFY(r <= 2.0 + 1e-5);
            meanR += r;
        } else if (i < 4000) {
            QVERIFY(r <= 2.0 + 1e-5);
            QCOMPARE(p.z()[i], 1.0f);
        } else {
            QVERIFY(std::abs(dx) <= 3.0 + 1e-5 && std::abs(dy) <= 1.0 + 1e-5);
            QCOMPARE(p.z()[i], 1.0f);
        }
        QCOMPARE(p.id[i], std::uint32_t(i));
        QCOMPARE(p.group[i], std::uint32_t(1 + i / 2000));
    }
    // Uniform in a ball: mean radius 3/4 R.
    QVERIFY(std::abs(meanR / 2000 - 1.5) < 0.03);
}

void TestSimPhysics::emissionRate()
{
    SceneDef def = testing::ballScene(500);
    def.sources[0].emission = EmissionMode::Rate;
    def.sources[0].rate = 240.0; // 2 per step at 120 steps/s
    def.sources[0].startStep = 10;
    World w(def);
    QCOMPARE(w.particles().size(), std::size_t(0));
    w.advanceTo(10);
    QCOMPARE(w.particles().size(), std::size_t(2));
    w.advanceTo(59);
    QCOMPARE(w.particles().size(), std::size_t(100));
    w.advanceTo(1000);
    QCOMPARE(w.particles().size(), std::size_t(500));
    // The newest particles are the youngest.
    QVERIFY(w.particles().age.front() > w.particles().age.back());
}

void TestSimPhysics::pointsSourceColours()
{
    SceneDef def;
    SourceDef s;
    s.id = 4;
    s.shape = SourceShape::Points;
    s.points = {{0, 0, 0}, {1, 0, 0}};
    s.pointColors = {{1, 0, 0, 1}, {0, 0, 1, 0.5}};
    def.sources = {s};
    World w(def);
    QCOMPARE(w.particles().r()[0], 1.0f);
    QCOMPARE(w.particles().b()[1], 1.0f);
    QCOMPARE(w.particles().a()[1], 0.5f);
}

void TestSimPhysics::cosTurnsAccurate()
{
    double worst = 0.0;
    for (int i = -200000; i <= 200000; ++i) {
        const float t = static_cast<float>(i) * 0.00037f;
        worst = std::max(worst, std::abs(double(cosTurns(t)) - std::cos(2.0 * std::numbers::pi * double(t))));
    }
    QVERIFY2(worst < 3e-6, qPrintable(QString::number(worst)));
}

void TestSimPhysics::curlNoiseDivergenceFree()
{
    CurlNoise noise(1.3, 3, 0.5, 42);
    noise.setTime(1.7);
    double div = 0.0, mag = 0.0;
    const double e = 1e-4;
    for (int i = 0; i < 200; ++i) {
        const double x = std::sin(i * 1.1) * 3, y = std::cos(i * 0.7) * 3, z = std::sin(i * 0.3);
        double a[3], b[3], c[3], d[3], f[3], g[3], m[3];
        noise.evaluate(x + e, y, z, a);
        noise.evaluate(x - e, y, z, b);
        noise.evaluate(x, y + e, z, c);
        noise.evaluate(x, y - e, z, d);
        noise.evaluate(x, y, z + e, f);
        noise.evaluate(x, y, z - e, g);
        noise.evaluate(x, y, z, m);
        div += std::abs((a[0] - b[0] + c[1] - d[1] + f[2] - g[2]) / (2 * e));
        mag += std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    }
    QVERIFY(mag / 200 > 0.3);
    QVERIFY2(div / 200 < 1e-5, qPrintable(QString::number(div / 200)));
    // The vectorised path matches the double evaluation.
    float x[3] = {0.3f, -1.2f, 2.5f}, y[3] = {0.1f, 0.9f, -0.4f}, z[3] = {0.0f, 0.2f, 1.0f};
    float ax[3] = {}, ay[3] = {}, az[3] = {};
    noise.accumulate(x, y, z, ax, ay, az, 3, 1.0f, nullptr);
    for (int i = 0; i < 3; ++i) {
        double r[3];
        noise.evaluate(x[i], y[i], z[i], r);
        QVERIFY(std::abs(ax[i] - r[0]) < 1e-4 && std::abs(ay[i] - r[1]) < 1e-4 && std::abs(az[i] - r[2]) < 1e-4);
    }
}

void TestSimPhysics::bytesPerParticle()
{
    QCOMPARE(ParticleBuffer::kBytesPerParticle, std::size_t(56));
}

QTEST_GUILESS_MAIN(TestSimPhysics)
#include "test_sim_physics.moc"
