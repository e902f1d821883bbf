// The farm's chunk plan: consecutive chunks that cover the range exactly once, the last one
// shorter; no plan for a range that is not one; the chunk manifests' names.

#include "render/farm_plan.h"

#include <QRegularExpression>
#include <QTest>
#include <limits>

using namespace ks::render;

Q_DECLARE_METATYPE(std::vector<FrameChunk>)

class TestFarmPlan : public QObject
{
    Q_OBJECT

private slots:
    void chunks_data()
    {
        QTest::addColumn<qint64>("first");
        QTest::addColumn<qint64>("last");
        QTest::addColumn<qint64>("size");
        QTest::addColumn<std::vector<FrameChunk>>("expected");
        QTest::newRow("even") << qint64(0) << qint64(59) << qint64(20)
                              << std::vector<FrameChunk>{{0, 19}, {20, 39}, {40, 59}};
        QTest::newRow("shorter last") << qint64(100) << qint64(107) << qint64(3)
                                      << std::vector<FrameChunk>{{100, 102}, {103, 105}, {106, 107}};
        QTest::newRow("one frame each")
            << qint64(5) << qint64(7) << qint64(1) << std::vector<FrameChunk>{{5, 5}, {6, 6}, {7, 7}};
        QTest::newRow("one chunk") << qint64(10) << qint64(12) << qint64(50)
                                   << std::vector<FrameChunk>{{10, 12}};
        QTest::newRow("one frame") << qint64(42) << qint64(42) << qint64(20)
                                   << std::vector<FrameChunk>{{42, 42}};
        // A chunk size near the integer limit must not overflow first + size.
        QTest::newRow("huge chunk") << qint64(3) << qint64(9) << std::numeric_limits<qint64>::max()
                                    << std::vector<FrameChunk>{{3, 9}};
        QTest::newRow("reversed") << qint64(9) << qint64(3) << qint64(2) << std::vector<FrameChunk>{};
        QTest::newRow("negative") << qint64(-1) << qint64(3) << qint64(2) << std::vector<FrameChunk>{};
        QTest::newRow("empty chunks") << qint64(0) << qint64(3) << qint64(0) << std::vector<FrameChunk>{};
    }

    void chunks()
    {
        QFETCH(qint64, first);
        QFETCH(qint64, last);
        QFETCH(qint64, size);
        QFETCH(std::vector<FrameChunk>, expected);
        const std::vector<FrameChunk> chunks = planChunks({first, last, size});
        QCOMPARE(chunks.size(), expected.size());
        for (std::size_t i = 0; i < chunks.size(); ++i) {
            QCOMPARE(chunks[i].first, expected[i].first);
            QCOMPARE(chunks[i].last, expected[i].last);
        }
    }

    void everyFrameOnce()
    {
        for (std::int64_t size = 1; size <= 25; ++size) {
            const std::vector<FrameChunk> chunks = planChunks({17, 117, size});
            std::int64_t next = 17;
            for (const FrameChunk& c : chunks) {
                QCOMPARE(c.first, next);
                QVERIFY(c.last >= c.first);
                QVERIFY(c.last - c.first + 1 <= size);
                if (&c != &chunks.back())
                    QCOMPARE(c.last - c.first + 1, size);
                next = c.last + 1;
            }
            QCOMPARE(next, std::int64_t(118));
        }
    }

    void manifestNames()
    {
        QCOMPARE(chunkManifestName({100, 119}), QStringLiteral("manifest-0100-0119.json"));
        QCOMPARE(chunkManifestName({0, 7}), QStringLiteral("manifest-0000-0007.json"));
        QCOMPARE(chunkManifestName({9990, 12000}), QStringLiteral("manifest-9990-12000.json"));
        // The pattern farm finish lists them with matches every name, and not the shot's manifest.
        const QRegularExpression pattern(
            QRegularExpression::wildcardToRegularExpression(chunkManifestPattern()));
        QVERIFY(pattern.match(chunkManifestName({9990, 12000})).hasMatch());
        QVERIFY(!pattern.match(QStringLiteral("manifest.json")).hasMatch());
    }
};

QTEST_GUILESS_MAIN(TestFarmPlan)
#include "test_farm_plan.moc"
