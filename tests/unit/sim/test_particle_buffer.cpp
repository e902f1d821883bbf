#include "sim/particle_buffer.h"

#include <QTest>

#include <cstdint>

using ks::sim::ComponentBlock;
using ks::sim::ParticleBuffer;

namespace {

/// Fills component c, entry i with a value unique to (c, i).
template <std::size_t K>
void fill(ComponentBlock<K>& block)
{
    for (std::size_t c = 0; c < K; ++c)
        for (std::size_t i = 0; i < block.size(); ++i)
            block[c][i] = static_cast<float>(c * 100000 + i);
}

template <std::size_t K>
bool holdsFill(const ComponentBlock<K>& block, std::size_t n)
{
    for (std::size_t c = 0; c < K; ++c)
        for (std::size_t i = 0; i < n; ++i)
            if (block[c][i] != static_cast<float>(c * 100000 + i))
                return false;
    return true;
}

/// Every component at c * stride() floats from data(), the stride covering the entries.
template <std::size_t K>
bool laidOut(const ComponentBlock<K>& block)
{
    for (std::size_t c = 0; c < K; ++c)
        if (block[c].data() != block.data() + c * block.stride() || block[c].size() != block.size())
            return false;
    return block.stride() >= block.size();
}

std::uintptr_t address(const float* p)
{
    return reinterpret_cast<std::uintptr_t>(p);
}

} // namespace

class TestParticleBuffer : public QObject
{
    Q_OBJECT

private slots:
    void componentsShareOneBlockAtAFixedStride()
    {
        ComponentBlock<3> small;
        small.resize(10);
        QVERIFY(laidOut(small));
        QCOMPARE(small.stride() % 16, std::size_t(0)); // each component on a cache line
        QCOMPARE(address(small.data()) % 64, std::uintptr_t(0));

        ComponentBlock<4> large;
        large.resize(100000);
        QVERIFY(laidOut(large));
        QCOMPARE(large.stride() % 1024, std::size_t(0)); // each component on a page
        QCOMPARE(address(large.data()) % 4096, std::uintptr_t(0));
    }

    void growingKeepsTheEntriesAndTheLayout()
    {
        ComponentBlock<3> block;
        for (const std::size_t n : {1, 17, 900, 5000, 70000, 70001}) {
            const std::size_t before = block.size();
            block.resize(n);
            QVERIFY(laidOut(block));
            QVERIFY(holdsFill(block, before));
            for (std::size_t c = 0; c < 3; ++c)
                for (std::size_t i = before; i < n; ++i)
                    QCOMPARE(block[c][i], 0.0f); // new entries are zero
            fill(block);
        }
        block.reserve(300000);
        QCOMPARE(block.size(), std::size_t(70001));
        QVERIFY(block.capacity() >= 300000);
        QVERIFY(laidOut(block));
        QVERIFY(holdsFill(block, 70001));
    }

    void shrinkingThenGrowingZeroesTheNewEntries()
    {
        ComponentBlock<4> block;
        block.resize(64);
        fill(block);
        block.resize(8);
        block.resize(64);
        QVERIFY(holdsFill(block, 8));
        for (std::size_t c = 0; c < 4; ++c)
            for (std::size_t i = 8; i < 64; ++i)
                QCOMPARE(block[c][i], 0.0f);
        block.clear();
        QVERIFY(block.empty());
        QCOMPARE(block[3].size(), std::size_t(0));
    }

    void copiesAreEqualIndependentAndCompact()
    {
        ComponentBlock<3> block;
        block.resize(3000);
        block.resize(5000); // geometric growth: more room than entries
        fill(block);
        block.resize(4000);
        const ComponentBlock<3> copy = block;
        QVERIFY(copy == block);
        QVERIFY(laidOut(copy));
        QVERIFY(copy.stride() < block.stride()); // only the entries, rounded
        QVERIFY(copy.data() != block.data());
        block[2][3999] = -1.0f;
        QVERIFY(!(copy == block));
        QVERIFY(holdsFill(copy, 4000));

        ComponentBlock<3> moved = std::move(block);
        QCOMPARE(moved.size(), std::size_t(4000));
        QCOMPARE(moved[2][3999], -1.0f);
        QVERIFY(block.empty()); // a moved-from block is empty
        ComponentBlock<3> assigned;
        assigned = copy;
        QVERIFY(assigned == copy);
        assigned = std::move(moved);
        QCOMPARE(assigned[2][3999], -1.0f);
    }

    void equalityComparesTheEntriesNotTheRoom()
    {
        ComponentBlock<3> grown;
        grown.resize(100);
        grown.reserve(50000);
        ComponentBlock<3> exact;
        exact.resize(100);
        QVERIFY(grown.stride() != exact.stride());
        QVERIFY(grown == exact);
        exact.resize(101);
        QVERIFY(!(grown == exact));
    }

    void theBufferResizesEveryArrayTogether()
    {
        ParticleBuffer p;
        p.resize(2500);
        QVERIFY(p.consistent());
        QCOMPARE(p.x().size(), std::size_t(2500));
        QCOMPARE(p.a().size(), std::size_t(2500));
        QCOMPARE(p.vz().data(), p.velocity.data() + 2 * p.velocity.stride());
        QCOMPARE(p.b().data(), p.colour.data() + 2 * p.colour.stride());
        p.y()[7] = 3.0f;
        QCOMPARE(p.position[1][7], 3.0f);
        const ParticleBuffer copy = p;
        QVERIFY(copy == p);
        p.sizes.pop_back();
        QVERIFY(!p.consistent());
        p.clear();
        QVERIFY(p.empty());
        QVERIFY(p.consistent());
    }
};

QTEST_GUILESS_MAIN(TestParticleBuffer)
#include "test_particle_buffer.moc"
