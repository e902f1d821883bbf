#include "render/depth_sort.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace ks::render {

namespace {

/// The float's order as an unsigned integer (-0 and +0 equal, as the comparison has them).
std::uint32_t orderedBits(float f)
{
    if (!(f == f))
        f = 0.0f; // NaN: callers never pass one; keep the order total anyway
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(f + 0.0f); // -0 + 0 = +0
    return bits & 0x80000000u ? ~bits : bits | 0x80000000u;
}

} // namespace

void sortDepthKeys(std::vector<DepthKey>& keys, int /*threads*/)
{
    const std::size_t n = keys.size();
    if (n < 2)
        return;
    if (n < 4096) {
        std::sort(keys.begin(), keys.end());
        return;
    }
    // A least-significant-digit radix sort, 16 bits a pass: id low, id high, key low, key high.
    // Each pass is stable, so the result is ascending (key, id) with ties in input order, which
    // is ascending index: the order std::sort with operator< gives, in a fraction of its time.
    // One thread: a pass is memory-bound, and the result cannot depend on the thread count.
    // Scratch kept per thread from call to call: fresh buffers each frame cost a page fault per 4 KB.
    thread_local std::vector<std::uint32_t> ordered, scratchOrdered;
    thread_local std::vector<DepthKey> scratch;
    thread_local std::vector<std::array<std::uint32_t, 4>> counts;
    ordered.resize(n);
    scratchOrdered.resize(n);
    scratch.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        ordered[i] = orderedBits(keys[i].key);
    constexpr std::size_t kBuckets = 1 << 16;
    counts.assign(kBuckets, std::array<std::uint32_t, 4>{});
    for (std::size_t i = 0; i < n; ++i) {
        ++counts[keys[i].id & 0xFFFFu][0];
        ++counts[keys[i].id >> 16][1];
        ++counts[ordered[i] & 0xFFFFu][2];
        ++counts[ordered[i] >> 16][3];
    }
    std::vector<std::uint32_t> offsets(kBuckets);
    for (int pass = 0; pass < 4; ++pass) {
        // A pass where every element has the same digit changes nothing.
        bool trivial = false;
        std::uint32_t total = 0;
        for (std::size_t b = 0; b < kBuckets; ++b) {
            const std::uint32_t c = counts[b][static_cast<std::size_t>(pass)];
            trivial = trivial || c == n;
            offsets[b] = total;
            total += c;
        }
        if (trivial)
            continue;
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t digit = 0;
            switch (pass) {
            case 0: digit = keys[i].id & 0xFFFFu; break;
            case 1: digit = keys[i].id >> 16; break;
            case 2: digit = ordered[i] & 0xFFFFu; break;
            default: digit = ordered[i] >> 16; break;
            }
            const std::uint32_t at = offsets[digit]++;
            scratch[at] = keys[i];
            scratchOrdered[at] = ordered[i];
        }
        keys.swap(scratch);
        ordered.swap(scratchOrdered);
    }
}

} // namespace ks::render
