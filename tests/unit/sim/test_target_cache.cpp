// The target cache across re-simulations: a world built again with the same target finds its
// samples (and, when the particles arrive the same way, its assignment) in the cache instead of
// computing them, and every frame is bit-identical to a world without a cache; an edit of the
// shape, the count or the seed misses; the budget bounds what is held. A morph keyframe's morph is
// built once for all the worlds of its (source, target, morph settings).

#include "sim/target_cache.h"
#include "sim/world.h"
#include "sim/world_state.h"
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

/// howdyScene morphing from a block left of the text, with plausibility judging the paths against
/// the morph's B(t) (so the morph's anchors decide the bits).
SceneDef morphingHowdy(std::uint64_t n)
{
    SceneDef def = testing::howdyScene(n);
    KeyframeDef& k = def.keyframes[0];
    k.target.morphSource = testing::rectangleShape(-2.5, -0.6, -1.7, 0.6);
    k.plausibility.enabled = true;
    k.plausibility.window = 8;
    k.plausibility.cadence = 10;
    return def;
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

    void aMorphIsBuiltOnceForItsKey_data()
    {
        QTest::addColumn<int>("edit");
        QTest::addColumn<bool>("hits");
        QTest::newRow("none") << 0 << true;
        QTest::newRow("source colour") << 1 << true;
        QTest::newRow("morph samples") << 2 << false;
        QTest::newRow("morph source moved") << 3 << false;
        QTest::newRow("bend weight") << 4 << false;
    }
    void aMorphIsBuiltOnceForItsKey()
    {
        QFETCH(int, edit);
        QFETCH(bool, hits);
        SceneDef def = morphingHowdy(1500);
        auto cache = std::make_shared<TargetCache>();
        const std::uint64_t plain = hashAfter(def, nullptr);
        QCOMPARE(hashAfter(def, cache), plain);
        QCOMPARE(cache->stats().morphMisses, std::size_t{1});
        QCOMPARE(cache->stats().morphHits, std::size_t{0});
        TargetDef& t = def.keyframes[0].target;
        if (edit == 1)
            def.sources[0].color = {0.3, 0.5, 0.9, 0.2};
        else if (edit == 2)
            t.morph.samples = 64;
        else if (edit == 3)
            t.morphSource->parts[0].outer.points[1].x() += 0.05;
        else if (edit == 4)
            t.morph.bendWeight = 2.0;
        QCOMPARE(hashAfter(def, cache, 1), hashAfter(def, nullptr));
        const TargetCache::Stats s = cache->stats();
        QCOMPARE(s.morphHits, std::size_t{hits ? 1u : 0u});
        QCOMPARE(s.morphMisses, std::size_t{hits ? 1u : 2u});
    }

    void aRestoredWorldFindsItsMorph()
    {
        // The editor's cold jump: a new World restored from a checkpoint taken after activation
        // prepares the morph again; with the cache it finds it, and plays on to the same bits.
        const SceneDef def = morphingHowdy(1500);
        auto cache = std::make_shared<TargetCache>();
        WorldOptions options;
        options.targets = cache;
        World first(def, options);
        for (std::int64_t s = 0; s < kPastActivation; ++s)
            first.step();
        const WorldState checkpoint = first.saveState();
        for (int s = 0; s < 20; ++s)
            first.step();
        World second(def, options);
        second.restoreState(checkpoint);
        for (int s = 0; s < 20; ++s)
            second.step();
        QCOMPARE(second.stateHash(), first.stateHash());
        QCOMPARE(cache->stats().morphMisses, std::size_t{1});
        QCOMPARE(cache->stats().morphHits, std::size_t{1});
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
