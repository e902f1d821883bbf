// The smoothness figure (KeyframeDiagnostics::velocityChangeP99) in large worlds is taken over a
// fixed sample of chunks (core/sim/integrator.h, smoothnessChunkStride): the test recomputes every
// particle's per-step |dv| / |v| from the world's own velocities and checks the sample's count
// exactly, its 99th percentile against the whole population's, and that any thread count and
// either integration path (fused or pass-based) gives the same figures.

#include "sim_scenes.h"

#include "sim/world.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

using namespace ks;
using namespace ks::sim;

namespace {

constexpr std::size_t kChunk = 512;       // the engine's chunk (integrator.h)
constexpr int kTravelSteps = 24;          // all well before the keyframe's arrival
constexpr std::int64_t kArrival = 60;

// The documented rule: the widest power-of-two stride, at most 64, that still samples 16,384
// particles a step.
std::size_t strideFor(std::size_t particles)
{
    std::size_t stride = 1;
    while (stride < 64 && particles / kChunk / (2 * stride) * kChunk >= 16384)
        stride *= 2;
    return stride;
}

struct Figures
{
    std::uint64_t sampledMoving = 0;  // particle-steps of the sampled chunks with |v| >= 1e-3
    std::vector<double> all;          // |dv| / |v| of every moving particle-step
    std::vector<double> sampled;      // the same, sampled chunks only
};

double percentile99(std::vector<double> v)
{
    const auto k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

// Steps the world kTravelSteps times and measures every particle's velocity change.
Figures measure(World& w)
{
    Figures f;
    const std::size_t stride = strideFor(w.particles().size());
    for (int s = 0; s < kTravelSteps; ++s) {
        const std::vector<float> ox(w.particles().vx().begin(), w.particles().vx().end());
        const std::vector<float> oy(w.particles().vy().begin(), w.particles().vy().end());
        const std::vector<float> oz(w.particles().vz().begin(), w.particles().vz().end());
        w.step();
        const auto& p = w.particles();
        for (std::size_t i = 0; i < p.size(); ++i) {
            const double s2 = double(ox[i]) * ox[i] + double(oy[i]) * oy[i] + double(oz[i]) * oz[i];
            if (s2 < 1e-6)
                continue;
            const double dx = p.vx()[i] - ox[i], dy = p.vy()[i] - oy[i], dz = p.vz()[i] - oz[i];
            const double ratio = std::sqrt((dx * dx + dy * dy + dz * dz) / s2);
            f.all.push_back(ratio);
            if ((i / kChunk) % stride == 0) {
                f.sampled.push_back(ratio);
                ++f.sampledMoving;
            }
        }
    }
    return f;
}

} // namespace

class TestSmoothnessSample : public QObject
{
    Q_OBJECT

private slots:
    void smallWorldCountsEveryParticle();
    void largeWorldSamplesChunks_data();
    void largeWorldSamplesChunks();
};

void TestSmoothnessSample::smallWorldCountsEveryParticle()
{
    const SceneDef def = testing::benchScene(20000, 1, kArrival);
    World w(def);
    QCOMPARE(strideFor(20000), std::size_t(1)); // under 32,768: every chunk
    const Figures f = measure(w);
    const KeyframeDiagnostics* d = w.keyframeDiagnostics(1);
    QVERIFY(d != nullptr);
    QCOMPARE(d->velocitySamples, std::uint64_t(f.all.size()));
    QVERIFY(f.all.size() > 400000);
}

void TestSmoothnessSample::largeWorldSamplesChunks_data()
{
    QTest::addColumn<int>("particles");
    QTest::newRow("50k: every 2nd chunk") << 50000;
    QTest::newRow("100k: every 4th chunk") << 100000;
    QTest::newRow("300k: every 16th chunk") << 300000;
}

void TestSmoothnessSample::largeWorldSamplesChunks()
{
    QFETCH(int, particles);
    const SceneDef def = testing::benchScene(std::uint64_t(particles), 1, kArrival);
    World one(def, {1});
    const Figures f = measure(one);
    const KeyframeDiagnostics* d = one.keyframeDiagnostics(1);
    QVERIFY(d != nullptr);
    QVERIFY(strideFor(std::size_t(particles)) > 1);
    // Exactly the sampled chunks' moving particle-steps, and at least 16,384 particles a step.
    QCOMPARE(d->velocitySamples, f.sampledMoving);
    QVERIFY(f.sampledMoving >= std::uint64_t(16384) * kTravelSteps * 9 / 10);
    QVERIFY(f.sampledMoving < f.all.size());

    // The reported figure is the upper edge of the bin holding the sample's 99th percentile (16
    // bins an octave, each at most 6.25 % of its lower edge): at or above the sample's exact value
    // and within one bin of it. The sample's value is within 3 % of the whole population's.
    const double sample99 = percentile99(f.sampled);
    const double all99 = percentile99(f.all);
    qInfo("p99 |dv|/|v|: reported %.6g, sample %.6g, all particles %.6g (%zu of %zu particle-steps)",
          d->velocityChangeP99, sample99, all99, f.sampled.size(), f.all.size());
    QVERIFY(d->velocityChangeP99 >= sample99 * (1.0 - 1e-6));
    QVERIFY(d->velocityChangeP99 <= sample99 * 1.0625 * (1.0 + 1e-6));
    QVERIFY(std::abs(sample99 - all99) <= 0.03 * all99);

    // Any thread count, fused kernel or passes: the same sample, the same figures.
    for (const auto& [threads, fused] : {std::pair{2, true}, std::pair{3, true}, std::pair{2, false}}) {
        World w(def, {threads, fused});
        w.advanceTo(kTravelSteps);
        QCOMPARE(w.stateHash(), one.stateHash());
        QCOMPARE(w.keyframeDiagnostics(1)->velocitySamples, d->velocitySamples);
        QCOMPARE(w.keyframeDiagnostics(1)->velocityChangeP99, d->velocityChangeP99);
    }
}

QTEST_GUILESS_MAIN(TestSmoothnessSample)
#include "test_smoothness_sample.moc"
