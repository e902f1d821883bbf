// The target cache across re-simulations: a world built again with the same target finds its
// samples (and, when the particles arrive the same way, its assignment) in the cache instead of
// computing them, and every frame is bit-identical to a world without a cache; an edit of the
// shape, the count or the seed misses; the budget bounds what is held.

#include "sim/target_cache.h"
#include "sim/world.h"
#include "sim_scenes.h"

#include <QTest>

using namespace ks;
using namespace ks::sim;

namespace {

constexpr std::int64_t kPastActivation = 240; // howdyScene activates at step 220

std::uint64_t hashAfter(const SceneDef& def, std::shared_ptr<TargetCache> cache, int threads = 2)
{
    WorldOptions options;
    options.threads = threads;
    options.targets = std::move(cache);
    World world(def, options);
    for (std::int64_t s = 0; s < kPastActivation; ++s)
        world.step();
    return world.stateHash();
}

} // namespace

class TestTargetCache : public QObject
{
    Q_OBJECT

private slots:
    void sameSceneHitsAndMatchesTheUncachedBits()
    {
        const SceneDef def = testing::howdyScene(3000);
        const std::uint64_t plain = hashAfter(def, nullptr);
        auto cache = std::make_shared<TargetCache>();
        QCOMPARE(hashAfter(def, cache), plain);
        const TargetCache::Stats first = cache->stats();
        QCOMPARE(first.sampleMisses, std::size_t{1});
        QCOMPARE(first.assignMisses, std::size_t{1});
        QCOMPARE(first.sampleHits + first.assignHits, std::size_t{0});

        // Built again (as the editor does after an edit that changes nothing the target needs):
        // found, not computed, and the same bits for another thread count too.
        QCOMPARE(hashAfter(def, cache, 1), plain);
        const TargetCache::Stats second = cache->stats();
        QCOMPARE(second.sampleHits, std::size_t{1});
        QCOMPARE(second.assignHits, std::size_t{1});
        QCOMPARE(second.sampleMisses, std::size_t{1});
        QCOMPARE(second.samplerMisses, std::size_t{1});
    }

    void anEditOfThePhysicsKeepsTheSamplesOnly()
    {
        SceneDef def = testing::howdyScene(3000);
        auto cache = std::make_shared<TargetCache>();
        hashAfter(def, cache);
        // Stronger turbulence: the particles arrive elsewhere, so the assignment is new, but the
        // destinations are the same shape's samples.
        def.forces[0].strength *= 1.5;
        QCOMPARE(hashAfter(def, cache), hashAfter(def, nullptr));
        const TargetCache::Stats s = cache->stats();
        QCOMPARE(s.sampleHits, std::size_t{1});
        QCOMPARE(s.assignHits, std::size_t{0});
        QCOMPARE(s.assignMisses, std::size_t{2});
    }

    void anEditOfTheTargetMisses_data()
    {
        QTest::addColumn<int>("edit");
        QTest::newRow("shape moved") << 0;
        QTest::newRow("selection seed") << 1;
        QTest::newRow("sampling method") << 2;
    }
    void anEditOfTheTargetMisses()
    {
        QFETCH(int, edit);
        SceneDef def = testing::howdyScene(2000);
        auto cache = std::make_shared<TargetCache>();
        hashAfter(def, cache);
        KeyframeDef& k = def.keyframes[0];
        if (edit == 0)
            k.target.shape.parts[0].outer.points[0].x() += 0.01;
        else if (edit == 1)
            k.selection.seed += 1;
        else
            k.target.sampling = geometry::SamplingMethod::BlueNoise;
        QCOMPARE(hashAfter(def, cache), hashAfter(def, nullptr));
        const TargetCache::Stats s = cache->stats();
        QCOMPARE(s.sampleHits, std::size_t{0});
        QCOMPARE(s.sampleMisses, std::size_t{2});
        // Only a new shape needs a new triangulation.
        QCOMPARE(s.samplerMisses, static_cast<std::size_t>(edit == 0 ? 2 : 1));
    }

    void theBudgetBoundsWhatIsHeld()
    {
        const SceneDef def = testing::howdyScene(2000);
        auto cache = std::make_shared<TargetCache>(1); // one byte: only the newest entry stays
        const std::uint64_t plain = hashAfter(def, nullptr);
        QCOMPARE(hashAfter(def, cache), plain);
        QCOMPARE(cache->stats().entries, std::size_t{1});
        QCOMPARE(hashAfter(def, cache), plain);
        QCOMPARE(cache->stats().entries, std::size_t{1});

        auto roomy = std::make_shared<TargetCache>();
        hashAfter(def, roomy);
        const TargetCache::Stats s = roomy->stats();
        QCOMPARE(s.entries, std::size_t{3}); // the sampler, the samples and the assignment
        // 2000 samples and 2 x 2000 assignment points at 16 bytes, the permutation at 4, and the
        // shape and its triangles: tens of kilobytes, counted.
        QVERIFY2(s.bytes > 2000 * 16 * 3 && s.bytes < 400'000, qPrintable(QString::number(s.bytes)));
    }
};

QTEST_GUILESS_MAIN(TestTargetCache)
#include "test_target_cache.moc"
