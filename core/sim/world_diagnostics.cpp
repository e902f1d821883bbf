#include "sim/world_impl.h"

#include <bit>
#include <cmath>

namespace ks::sim {

namespace {

// The 99th percentile of a velocity histogram: the upper edge of the bin holding it.
double velocityP99(const std::vector<std::uint64_t>& hist, std::uint64_t total)
{
    if (total == 0)
        return 0.0;
    const auto want = static_cast<std::uint64_t>(std::ceil(0.99 * static_cast<double>(total)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < hist.size(); ++b) {
        seen += hist[b];
        if (seen >= want) {
            const std::uint32_t edge = (KeyframeStats::kVelocityBinBase + static_cast<std::uint32_t>(b) + 1)
                << KeyframeStats::kVelocityBinShift;
            return static_cast<double>(std::bit_cast<float>(edge));
        }
    }
    return 0.0;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Diagnostics: KeyframeStats (state) and the KeyframeDiagnostics derived from them

void World::Impl::resetStats()
{
    stats.assign(def.keyframes.size(), {});
    for (auto& st : stats)
        st.velocityHistogram.assign(KeyframeStats::kVelocityBins, 0);
}

void World::Impl::refreshDiagnostics()
{
    diag.resize(def.keyframes.size());
    for (std::size_t o = 0; o < diag.size(); ++o) {
        const KeyframeStats& st = stats[o];
        KeyframeDiagnostics& g = diag[o];
        g = {};
        g.keyframeId = def.keyframes[o].id;
        g.evaluations = st.evaluations;
        g.candidates = st.candidates;
        g.replacements = st.replacements;
        if (st.evaluations > 0) {
            g.meanG = st.gSum / static_cast<double>(st.evaluations);
            g.minG = st.gMin;
            g.meanAttempts = static_cast<double>(st.candidates) / static_cast<double>(st.evaluations);
        }
        g.maxAttemptsUsed = st.maxAttemptsUsed;
        if (st.candidates > st.evaluations)
            g.acceptanceRate = static_cast<double>(st.replacements) / static_cast<double>(st.candidates - st.evaluations);
        for (const std::uint64_t c : st.velocityHistogram)
            g.velocitySamples += c;
        g.velocityChangeP99 = velocityP99(st.velocityHistogram, g.velocitySamples);
        g.obstacleEntries = st.obstacleEntries;
    }
}

void World::Impl::mergeStats(const StatsSlice& slice)
{
    for (std::size_t o = 0; o < stats.size(); ++o) {
        stats[o].obstacleEntries += slice.obstacleEntries[o];
        const std::vector<std::uint64_t>& hist = slice.velocityHistogram[o];
        for (std::size_t bin = 0; bin < hist.size(); ++bin)
            stats[o].velocityHistogram[bin] += hist[bin];
        const std::vector<std::uint32_t>& counts = slice.binCounts[o];
        for (std::size_t copy = 0; copy < counts.size(); copy += StatsSlice::kStride)
            for (std::size_t bin = 0; bin < KeyframeStats::kVelocityBins; ++bin)
                stats[o].velocityHistogram[bin] += counts[copy + bin + 1];
    }
}

} // namespace ks::sim
