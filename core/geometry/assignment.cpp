#include "geometry/assignment.h"

#include "base/interrupt.h"

#include "geometry/hungarian.h"
#include "geometry/parallel_for.h"

#include "base/rng.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ks::geometry {
namespace {

constexpr std::size_t kParallelGrain = 256; // items per thread at least

constexpr std::size_t kLeafSize = 8; // leaves and repair windows (2x) stay tiny: O(n^3) each

/// Solves sources src[0..n) against targets dst[0..n) exactly and writes result[src[k]].
struct LeafSolver
{
    std::vector<double> cost;
    std::vector<std::size_t> rowToCol;
    HungarianWorkspace workspace;

    template <class P>
    void solve(std::span<const P> sources, std::span<const P> targets, const std::uint32_t* src,
               const std::uint32_t* dst, std::size_t n, std::vector<std::uint32_t>& result)
    {
        cost.resize(n * n);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                cost[i * n + j] = (sources[src[i]] - targets[dst[j]]).norm();
        minimumCostAssignment(n, n, cost, rowToCol, workspace);
        for (std::size_t i = 0; i < n; ++i)
            result[src[i]] = dst[rowToCol[i]];
    }
};

/// Lockstep median bisection (DESIGN §3.2's kd split, used here for transport): both sets are cut
/// at the same rank along the longer axis of their joint bounds, so each half keeps equal counts
/// and sources only ever pair with targets from the matching region. Appends leaves in tree order,
/// which keeps spatial neighbours next to each other in `leafOrderSrc`/`leafOrderDst`.
template <class P>
void bisect(std::span<const P> sources, std::span<const P> targets, std::uint32_t* src,
            std::uint32_t* dst, std::size_t n, std::vector<std::size_t>& leafEnds, std::size_t offset)
{
    if (n <= kLeafSize) {
        leafEnds.push_back(offset + n);
        return;
    }
    P lo = sources[src[0]], hi = lo;
    for (std::size_t i = 0; i < n; ++i) {
        lo = lo.cwiseMin(sources[src[i]]).cwiseMin(targets[dst[i]]);
        hi = hi.cwiseMax(sources[src[i]]).cwiseMax(targets[dst[i]]);
    }
    int axis = 0; // the longer axis, the first on ties
    for (int a = 1; a < static_cast<int>(P::RowsAtCompileTime); ++a)
        if ((hi[a] - lo[a]) > (hi[axis] - lo[axis]))
            axis = a;
    const std::size_t half = n / 2;
    // Ties broken by index so the partition is a pure function of the input.
    auto byAxis = [axis](std::span<const P> pts) {
        return [pts, axis](std::uint32_t a, std::uint32_t b) {
            const double pa = pts[a][axis], pb = pts[b][axis];
            return pa < pb || (pa == pb && a < b);
        };
    };
    std::nth_element(src, src + half, src + n, byAxis(sources));
    std::nth_element(dst, dst + half, dst + n, byAxis(targets));
    bisect(sources, targets, src, dst, half, leafEnds, offset);
    bisect(sources, targets, src + half, dst + half, n - half, leafEnds, offset + half);
}

std::vector<std::uint32_t> randomPermutation(std::size_t n, std::uint64_t seed)
{
    std::vector<std::uint32_t> perm(n);
    std::iota(perm.begin(), perm.end(), 0u);
    // Fisher-Yates; the draw for position i comes from the counter-based stream, so the
    // permutation depends only on (seed, n).
    for (std::size_t i = n; i > 1; --i) {
        const std::uint64_t bits = sim::randomBits(seed, i, sim::RandomPurpose::Assignment, 0);
        const std::size_t j = static_cast<std::size_t>(bits % i); // bias < i / 2^64: negligible
        std::swap(perm[i - 1], perm[j]);
    }
    return perm;
}

/// 2-opt between spatial neighbours: sources i and j exchange targets when that shortens the sum.
/// Catches what the windows cannot see, pairs split by a cut high up in the tree. Neighbours come
/// from a grid over the sources with ~2 per cell; passes run in index order (deterministic) until
/// a pass changes nothing or kSwapPasses is reached.
template <class P>
void swapNeighbours(std::span<const P> sources, std::span<const P> targets, std::vector<std::uint32_t>& result)
{
    constexpr int kSwapPasses = 4;
    const std::size_t n = sources.size();
    if (n < 2)
        return;
    P lo = sources[0], hi = lo;
    for (const P& p : sources) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const P ext = (hi - lo).cwiseMax(P::Constant(1e-300));
    const double cell = std::max(std::sqrt(ext.x() * ext.y() * 2.0 / static_cast<double>(n)), 1e-300);
    const long gx = std::clamp(static_cast<long>(ext.x() / cell) + 1, 1L, 4096L);
    const long gy = std::clamp(static_cast<long>(ext.y() / cell) + 1, 1L, 4096L);
    auto cellOf = [&](const P& p) {
        const long x =
            std::clamp(static_cast<long>((p.x() - lo.x()) / ext.x() * static_cast<double>(gx)), 0L, gx - 1);
        const long y =
            std::clamp(static_cast<long>((p.y() - lo.y()) / ext.y() * static_cast<double>(gy)), 0L, gy - 1);
        return std::pair{x, y};
    };
    std::vector<std::uint32_t> start(static_cast<std::size_t>(gx * gy) + 1, 0), items(n);
    for (const P& p : sources) {
        const auto [x, y] = cellOf(p);
        ++start[static_cast<std::size_t>(y * gx + x) + 1];
    }
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
        const auto [x, y] = cellOf(sources[i]);
        items[fill[static_cast<std::size_t>(y * gx + x)]++] = static_cast<std::uint32_t>(i);
    }
    std::vector<double> cost(n); // current |s_i - t(i)|, saves two square roots per test
    for (std::size_t i = 0; i < n; ++i)
        cost[i] = (sources[i] - targets[result[i]]).norm();
    // Passes work on vertical stripes of kStripe cell columns, alternately offset by half a
    // stripe; a swap never leaves its stripe, so stripes run in parallel with a result that does
    // not depend on the thread count.
    constexpr long kStripe = 8;
    for (int pass = 0; pass < kSwapPasses; ++pass) {
        const long offset = (pass % 2 == 0) ? 0 : kStripe / 2;
        const long stripes = (gx + offset + kStripe - 1) / kStripe;
        std::vector<char> changed(static_cast<std::size_t>(stripes), 0);
        parallelFor(static_cast<std::size_t>(stripes), kParallelGrain, [&](std::size_t sBegin, std::size_t sEnd) {
            for (std::size_t s = sBegin; s < sEnd; ++s) {
                if (base::interruptRequested())
                    return;
                const long x0 = std::max(0L, static_cast<long>(s) * kStripe - offset);
                const long x1 = std::min(gx - 1, static_cast<long>(s + 1) * kStripe - offset - 1);
                for (long cy = 0; cy < gy; ++cy)
                    for (long cx = x0; cx <= x1; ++cx) {
                        const std::size_t ci = static_cast<std::size_t>(cy * gx + cx);
                        for (std::uint32_t ki = start[ci]; ki < start[ci + 1]; ++ki) {
                            const std::uint32_t i = items[ki];
                            for (long y = std::max(0L, cy - 1); y <= std::min(gy - 1, cy + 1); ++y)
                                for (long x = std::max(x0, cx - 1); x <= std::min(x1, cx + 1); ++x) {
                                    const std::size_t c = static_cast<std::size_t>(y * gx + x);
                                    for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
                                        const std::uint32_t j = items[k];
                                        if (j <= i)
                                            continue;
                                        const P& ti = targets[result[i]];
                                        const P& tj = targets[result[j]];
                                        const double now = cost[i] + cost[j];
                                        const double di = (sources[i] - tj).norm();
                                        if (di >= now)
                                            continue;
                                        const double dj = (sources[j] - ti).norm();
                                        if (di + dj < now * (1.0 - 1e-12)) {
                                            std::swap(result[i], result[j]);
                                            cost[i] = di;
                                            cost[j] = dj;
                                            changed[s] = 1;
                                        }
                                    }
                                }
                        }
                    }
            }
        });
        base::throwIfInterrupted();
        if (std::none_of(changed.begin(), changed.end(), [](char c) { return c != 0; }))
            break;
    }
}

template <class P>
std::vector<std::uint32_t> assignPoints(std::span<const P> sources, std::span<const P> targets,
                                        AssignmentMethod method, std::uint64_t seed)
{
    if (sources.size() != targets.size()) {
        throw std::invalid_argument("assign: " + std::to_string(sources.size()) + " sources but " +
                                    std::to_string(targets.size()) + " targets");
    }
    if (sources.size() > std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("assign: more than 2^32 - 1 points");
    const std::size_t n = sources.size();
    // Non-finite costs would stall the Hungarian solver; name the first bad point instead.
    for (const auto& [pts, name] : {std::pair{sources, "sources"}, std::pair{targets, "targets"}})
        for (std::size_t i = 0; i < n; ++i)
            if (!pts[i].allFinite())
                throw std::invalid_argument(std::string("assign: ") + name + "[" + std::to_string(i) +
                                            "] is not finite");
    if (method == AssignmentMethod::Random)
        return randomPermutation(n, seed);

    std::vector<std::uint32_t> src(n), dst(n), result(n, 0);
    std::iota(src.begin(), src.end(), 0u);
    std::iota(dst.begin(), dst.end(), 0u);
    std::vector<std::size_t> leafEnds;
    bisect(sources, targets, src.data(), dst.data(), n, leafEnds, 0);

    parallelFor(leafEnds.size(), kParallelGrain, [&](std::size_t lBegin, std::size_t lEnd) {
        LeafSolver solver;
        for (std::size_t l = lBegin; l < lEnd; ++l) {
            if (base::interruptRequested())
                return;
            const std::size_t begin = l == 0 ? 0 : leafEnds[l - 1];
            solver.solve(sources, targets, src.data() + begin, dst.data() + begin, leafEnds[l] - begin,
                         result);
        }
    });
    base::throwIfInterrupted();

    // Repair the cuts: re-solve windows spanning two neighbouring leaves (tree order keeps them
    // adjacent in space), twice with offset windows. Each window holds the targets its sources
    // currently own, so every re-solve keeps a permutation and never increases the total.
    constexpr std::size_t kWindow = 2 * kLeafSize;
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t first = (pass == 0) ? 0 : kLeafSize;
        const std::size_t windows = n > first ? (n - first + kWindow - 1) / kWindow : 0;
        parallelFor(windows, kParallelGrain, [&](std::size_t wBegin, std::size_t wEnd) {
            LeafSolver solver;
            std::vector<std::uint32_t> wsrc, wdst;
            for (std::size_t w = wBegin; w < wEnd; ++w) {
                if (base::interruptRequested())
                    return;
                const std::size_t start = first + w * kWindow;
                const std::size_t end = std::min(n, start + kWindow);
                wsrc.assign(src.begin() + static_cast<std::ptrdiff_t>(start),
                            src.begin() + static_cast<std::ptrdiff_t>(end));
                wdst.resize(wsrc.size());
                for (std::size_t k = 0; k < wsrc.size(); ++k)
                    wdst[k] = result[wsrc[k]];
                solver.solve(sources, targets, wsrc.data(), wdst.data(), wsrc.size(), result);
            }
        });
        base::throwIfInterrupted();
    }
    swapNeighbours(sources, targets, result);
    return result;
}

} // namespace

std::vector<std::uint32_t> assign(std::span<const Point> sources, std::span<const Point> targets,
                                  AssignmentMethod method, std::uint64_t seed)
{
    return assignPoints(sources, targets, method, seed);
}

std::vector<std::uint32_t> assign3d(std::span<const Point3> sources, std::span<const Point3> targets,
                                    AssignmentMethod method, std::uint64_t seed)
{
    return assignPoints(sources, targets, method, seed);
}

double totalTravel(std::span<const Point> sources, std::span<const Point> targets,
                   std::span<const std::uint32_t> assignment)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < sources.size(); ++i)
        sum += (sources[i] - targets[assignment[i]]).norm();
    return sum;
}

double totalTravel3d(std::span<const Point3> sources, std::span<const Point3> targets,
                     std::span<const std::uint32_t> assignment)
{
    double sum = 0.0;
    for (std::size_t i = 0; i < sources.size(); ++i)
        sum += (sources[i] - targets[assignment[i]]).norm();
    return sum;
}

} // namespace ks::geometry
