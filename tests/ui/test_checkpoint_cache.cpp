// The checkpoint cache keeps states every K frames within its budget, thins evenly, and drops
// exactly the states an edit can have changed.
#include "checkpoint_cache.h"

#include <QtTest>

using namespace ks;

namespace {

sim::WorldState stateAt(int frame, std::size_t particles)
{
    sim::WorldState s;
    s.step = frame * 4;
    s.particles.resize(particles);
    return s;
}

} // namespace

class TestCheckpointCache : public QObject
{
    Q_OBJECT

private slots:
    void storesOnTheIntervalGrid();
    void thinsEvenlyWhenOverBudget();
    void invalidationKeepsEarlierStates();
};

void TestCheckpointCache::storesOnTheIntervalGrid()
{
    ui::CheckpointCache cache(std::size_t(1) << 30, 5);
    QVERIFY(cache.wants(0));
    QVERIFY(!cache.wants(3));
    for (int f = 0; f <= 40; ++f)
        if (cache.wants(f))
            cache.insert(f, stateAt(f, 100));
    QCOMPARE(cache.frames(), (std::vector<int>{0, 5, 10, 15, 20, 25, 30, 35, 40}));
    int at = -1;
    const sim::WorldState* s = cache.nearestAtOrBefore(23, &at);
    QVERIFY(s);
    QCOMPARE(at, 20);
    QCOMPARE(s->step, std::int64_t(80));
    QVERIFY(!cache.nearestAtOrBefore(-1));
    QVERIFY(!cache.wants(20));
}

void TestCheckpointCache::thinsEvenlyWhenOverBudget()
{
    const std::size_t one = stateAt(0, 1000).bytes() + sizeof(sim::WorldState);
    ui::CheckpointCache cache(one * 6, 1);
    for (int f = 0; f <= 20; ++f)
        if (cache.wants(f))
            cache.insert(f, stateAt(f, 1000));
    QVERIFY(cache.bytes() <= cache.budget());
    // 21 states into room for 6: K went 1 -> 2 -> 4, then the new grid filled up to frame 20.
    QCOMPARE(cache.interval(), 4);
    QCOMPARE(cache.baseInterval(), 1);
    QCOMPARE(cache.frames(), (std::vector<int>{0, 4, 8, 12, 16, 20}));
    cache.setBudget(one / 2);
    QCOMPARE(cache.count(), 0);
    QCOMPARE(cache.bytes(), std::size_t(0));
}

void TestCheckpointCache::invalidationKeepsEarlierStates()
{
    ui::CheckpointCache cache(std::size_t(1) << 30, 10);
    for (int f = 0; f <= 100; f += 10)
        cache.insert(f, stateAt(f, 10));
    cache.invalidateFromStep(41 * 4); // an edit first acting at frame 41
    QCOMPARE(cache.frames(), (std::vector<int>{0, 10, 20, 30, 40}));
    cache.invalidateFromStep(40 * 4); // the state taken at the first affected step goes too
    QCOMPARE(cache.frames(), (std::vector<int>{0, 10, 20, 30}));
}

QTEST_GUILESS_MAIN(TestCheckpointCache)
#include "test_checkpoint_cache.moc"
