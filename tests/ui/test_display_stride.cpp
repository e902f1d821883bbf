// The viewport's automatic display limit, against simulated displays: each paint costs a fixed
// part plus a part per drawn sprite (with noise where said), the way a GPU and software GL do. The
// stride it settles on keeps paints within budget, draws as many sprites as that allows, and does
// not flip once settled.
#include "display_stride.h"

#include <QtTest>
#include <cmath>
#include <cstdint>
#include <set>

using namespace ks;

namespace {

constexpr double kBudgetMs = 30.0;
constexpr std::size_t kMinDrawn = 3'000;

struct SimulatedDisplay
{
    double fixedMs = 0.0;
    double perSpriteMs = 0.0;
    double noise = 0.0; ///< relative, uniform in [-noise, noise]
    std::uint32_t state = 7u;

    double paint(std::size_t drawn)
    {
        state = state * 1664525u + 1013904223u;
        const double u = static_cast<double>(state >> 8) * 0x1.0p-24 * 2.0 - 1.0;
        return (fixedMs + perSpriteMs * static_cast<double>(drawn)) * (1.0 + noise * u);
    }
};

std::size_t drawnAt(std::size_t total, std::size_t stride)
{
    return (total + stride - 1) / stride;
}

/// Plays `paints` paints of a frame of `total` sprites; returns the strides of the last `tail`.
std::set<std::size_t> play(ui::DisplayStride& limit, SimulatedDisplay& display, std::size_t total, int paints,
                           int tail)
{
    std::set<std::size_t> seen;
    for (int i = 0; i < paints; ++i) {
        const std::size_t stride = limit.update(total);
        if (i >= paints - tail)
            seen.insert(stride);
        const std::size_t drawn = drawnAt(total, stride);
        limit.observe(drawn, display.paint(drawn));
    }
    return seen;
}

} // namespace

class TestDisplayStride : public QObject
{
    Q_OBJECT

private slots:
    void aGpuDrawsEverySprite()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        SimulatedDisplay gpu{1.0, 4e-6}; // a million sprites in 5 ms
        QCOMPARE(limit.update(1'000'000), std::size_t{1});
        const std::set<std::size_t> strides = play(limit, gpu, 1'000'000, 20, 20);
        QCOMPARE(strides, std::set<std::size_t>{1});
    }

    void softwareGlSettlesOnTheLargestSubsetWithinBudget()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        SimulatedDisplay llvmpipe{8.0, 1.5e-3}; // a million sprites in 1.5 s
        const std::set<std::size_t> strides = play(limit, llvmpipe, 1'000'000, 30, 10);
        QCOMPARE(strides.size(), std::size_t{1});
        const std::size_t stride = *strides.begin();
        // Within budget, and twice as many sprites would not be.
        QVERIFY(8.0 + 1.5e-3 * static_cast<double>(drawnAt(1'000'000, stride)) <= kBudgetMs);
        QVERIFY(8.0 + 1.5e-3 * static_cast<double>(drawnAt(1'000'000, stride / 2)) > kBudgetMs);
        // The fit found both parts of the cost.
        QVERIFY(std::abs(limit.fixedMs() - 8.0) < 0.5);
        QVERIFY(std::abs(limit.perSpriteMs() - 1.5e-3) < 1e-4);
    }

    void aNoisyDisplayDoesNotFlip()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        SimulatedDisplay noisy{10.0, 1e-3, 0.25};
        const std::set<std::size_t> strides = play(limit, noisy, 1'000'000, 60, 40);
        QVERIFY2(strides.size() <= 2, qPrintable(QString::number(strides.size())));
        // Even the worse of the strides it uses keeps the mean paint within budget.
        QVERIFY(10.0 + 1e-3 * static_cast<double>(drawnAt(1'000'000, *strides.begin())) <= kBudgetMs);
    }

    void aFixedCostOverBudgetStillShowsParticles()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        SimulatedDisplay slow{50.0, 1e-3}; // the window alone takes 50 ms
        const std::set<std::size_t> strides = play(limit, slow, 1'000'000, 30, 10);
        QCOMPARE(strides.size(), std::size_t{1});
        // The sprites get half the budget: 15 ms, 15,000 sprites.
        const std::size_t drawn = drawnAt(1'000'000, *strides.begin());
        QVERIFY2(drawn <= 15'000 && drawn > 7'500, qPrintable(QString::number(drawn)));
    }

    void aSubsetKeepsItsMinimumAndASmallFrameIsDrawnWhole()
    {
        ui::DisplayStride limit(kBudgetMs, 50'000);
        SimulatedDisplay llvmpipe{5.0, 1.5e-3};
        // 10M sprites: the budget would want 1 in 1024, the minimum allows 1 in 128 (78,125).
        play(limit, llvmpipe, 10'000'000, 20, 1);
        QCOMPARE(limit.stride(), std::size_t{128});
        // A frame the size of the minimum is drawn whole, however slow.
        const std::set<std::size_t> strides = play(limit, llvmpipe, 50'000, 20, 5);
        QCOMPARE(strides, std::set<std::size_t>{1});
    }

    void resetDrawsEverything()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        SimulatedDisplay llvmpipe{5.0, 1.5e-3};
        play(limit, llvmpipe, 1'000'000, 10, 1);
        QVERIFY(limit.stride() > 1);
        limit.reset();
        QCOMPARE(limit.stride(), std::size_t{1});
        QCOMPARE(limit.update(1'000'000), std::size_t{1});
    }

    void nonsenseTimesAreIgnored()
    {
        ui::DisplayStride limit(kBudgetMs, kMinDrawn);
        limit.observe(1000, std::nan(""));
        limit.observe(1000, -1.0);
        limit.observe(0, 100.0);
        QCOMPARE(limit.update(1'000'000), std::size_t{1});
    }
};

QTEST_MAIN(TestDisplayStride)
#include "test_display_stride.moc"
