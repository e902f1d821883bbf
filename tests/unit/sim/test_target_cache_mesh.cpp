// The target cache for mesh targets: a world built again with the same mesh target (an extruded
// shape here, which the document hands to the sim as a mesh) finds its mesh samples and its 3D
// assignment in the cache, every frame bit-identical to a world without a cache; an edit of the
// mesh, the fill, the count or the seed misses, an edit that leaves the target alone hits.

#include "geometry/extrusion.h"
#include "sim/target_cache.h"
#include "sim/world.h"
#include "sim_scenes.h"

#include <QTest>

using namespace ks;
using namespace ks::sim;

namespace {

constexpr std::int64_t kPastActivation = 240; // howdyScene activates at step 220

/// howdyScene with its five blocks extruded: a closed mesh target, as the document builds one.
SceneDef extrudedHowdy(std::uint64_t n)
{
    SceneDef def = testing::howdyScene(n);
    TargetDef& t = def.keyframes[0].target;
    t.kind = TargetKind::Mesh;
    t.mesh = geometry::extrude(t.shape, 0.4);
    t.shape = {};
    return def;
}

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

class TestTargetCacheMesh : public QObject
{
    Q_OBJECT

private slots:
    void sameMeshTargetHitsAndMatchesTheUncachedBits_data()
    {
        QTest::addColumn<int>("fill");
        QTest::newRow("surface") << int(geometry::MeshFill::Surface);
        QTest::newRow("volume") << int(geometry::MeshFill::Volume);
    }
    void sameMeshTargetHitsAndMatchesTheUncachedBits()
    {
        QFETCH(int, fill);
        SceneDef def = extrudedHowdy(3000);
        def.keyframes[0].target.fill = static_cast<geometry::MeshFill>(fill);
        const std::uint64_t plain = hashAfter(def, nullptr);
        auto cache = std::make_shared<TargetCache>();
        QCOMPARE(hashAfter(def, cache), plain);
        const TargetCache::Stats first = cache->stats();
        QCOMPARE(first.meshSampleMisses, std::size_t{1});
        QCOMPARE(first.assign3dMisses, std::size_t{1});
        QCOMPARE(first.meshSampleHits + first.assign3dHits, std::size_t{0});

        // Extruded again, as the document does on every edit, and built with another thread count:
        // found, not computed, and the same bits.
        def.keyframes[0].target.mesh =
            geometry::extrude(testing::howdyScene(1).keyframes[0].target.shape, 0.4);
        QCOMPARE(hashAfter(def, cache, 1), plain);
        const TargetCache::Stats second = cache->stats();
        QCOMPARE(second.meshSampleHits, std::size_t{1});
        QCOMPARE(second.assign3dHits, std::size_t{1});
        QCOMPARE(second.meshSampleMisses, std::size_t{1});
        QCOMPARE(second.assign3dMisses, std::size_t{1});
        // No planar entries for a mesh target.
        QCOMPARE(second.sampleMisses + second.assignMisses, std::size_t{0});
    }

    void anEditThatLeavesTheTargetAloneHits_data()
    {
        QTest::addColumn<int>("edit");
        QTest::newRow("source colour") << 0;
        QTest::newRow("hold duration") << 1;
        QTest::newRow("arrival") << 2;
        QTest::newRow("target colours") << 3;
    }
    void anEditThatLeavesTheTargetAloneHits()
    {
        QFETCH(int, edit);
        SceneDef def = extrudedHowdy(2000);
        auto cache = std::make_shared<TargetCache>();
        hashAfter(def, cache);
        KeyframeDef& k = def.keyframes[0];
        if (edit == 0) {
            def.sources[0].color = {0.3, 0.5, 0.9, 0.2};
        } else if (edit == 1) {
            k.hold.duration += 60;
        } else if (edit == 2) {
            k.arrival += 40;
        } else {
            // A raster painting the destinations after sampling: not part of the samples' key.
            k.target.shapeColors.width = 1;
            k.target.shapeColors.height = 1;
            k.target.shapeColors.pixels = {{230, 50, 25, 255}};
        }
        QCOMPARE(hashAfter(def, cache), hashAfter(def, nullptr));
        const TargetCache::Stats s = cache->stats();
        QCOMPARE(s.meshSampleHits, std::size_t{1});
        QCOMPARE(s.meshSampleMisses, std::size_t{1});
        QCOMPARE(s.assign3dHits, std::size_t{1});
        QCOMPARE(s.assign3dMisses, std::size_t{1});
    }

    void anEditOfTheTargetMisses_data()
    {
        QTest::addColumn<int>("edit");
        // New vertex colours give the same points in new colours: the assignment of the points is
        // found again.
        QTest::addColumn<bool>("samePoints");
        QTest::newRow("mesh vertex moved") << 0 << false;
        QTest::newRow("mesh vertex colours") << 1 << true;
        QTest::newRow("fill") << 2 << false;
        QTest::newRow("count") << 3 << false;
        QTest::newRow("selection seed") << 4 << false;
        QTest::newRow("scene seed") << 5 << false;
    }
    void anEditOfTheTargetMisses()
    {
        QFETCH(int, edit);
        QFETCH(bool, samePoints);
        SceneDef def = extrudedHowdy(2000);
        auto cache = std::make_shared<TargetCache>();
        hashAfter(def, cache);
        KeyframeDef& k = def.keyframes[0];
        geometry::Mesh& mesh = k.target.mesh;
        if (edit == 0)
            mesh.vertices[0].z() += 0.01;
        else if (edit == 1)
            mesh.colors.assign(mesh.vertices.size(), {1.0, 0.5, 0.25, 1.0});
        else if (edit == 2)
            k.target.fill = geometry::MeshFill::Volume;
        else if (edit == 3)
            k.selection.fraction = 0.75;
        else if (edit == 4)
            k.selection.seed += 1;
        else
            def.seed += 1;
        QCOMPARE(hashAfter(def, cache), hashAfter(def, nullptr));
        const TargetCache::Stats s = cache->stats();
        QCOMPARE(s.meshSampleHits, std::size_t{0});
        QCOMPARE(s.meshSampleMisses, std::size_t{2});
        QCOMPARE(s.assign3dHits, std::size_t{samePoints ? 1u : 0u});
        QCOMPARE(s.assign3dMisses, std::size_t{samePoints ? 1u : 2u});
    }

    void meshEntriesCountAgainstTheBudget()
    {
        const SceneDef def = extrudedHowdy(2000);
        auto tight = std::make_shared<TargetCache>(1); // one byte: only the newest entry stays
        const std::uint64_t plain = hashAfter(def, nullptr);
        QCOMPARE(hashAfter(def, tight), plain);
        QCOMPARE(tight->stats().entries, std::size_t{1});
        QCOMPARE(hashAfter(def, tight), plain);
        QCOMPARE(tight->stats().entries, std::size_t{1});

        auto roomy = std::make_shared<TargetCache>();
        hashAfter(def, roomy);
        const TargetCache::Stats s = roomy->stats();
        QCOMPARE(s.entries, std::size_t{2}); // the samples and the assignment
        // 2000 samples and 2 x 2000 assignment points at 24 bytes, the permutation at 4, and the
        // mesh (its vertices and triangles) in the samples' key: counted.
        const std::size_t meshBytes = def.keyframes[0].target.mesh.vertices.size() * 24 +
                                      def.keyframes[0].target.mesh.triangles.size() * 12;
        QVERIFY2(s.bytes >= 2000 * 24 * 3 + 2000 * 4 + meshBytes && s.bytes < 400'000,
                 qPrintable(QString::number(s.bytes)));
    }
};

QTEST_GUILESS_MAIN(TestTargetCacheMesh)
#include "test_target_cache_mesh.moc"
