#pragma once

#include <cstdint>
#include <vector>

namespace ks::render {

/// A particle's place in a draw or lighting order: ascending key, then id, then buffer index.
/// The order is total (indices differ), so any sort gives the same sequence.
struct DepthKey
{
    float key;
    std::uint32_t id;
    std::uint32_t index;
};

inline bool operator<(const DepthKey& l, const DepthKey& r)
{
    if (l.key != r.key)
        return l.key < r.key;
    if (l.id != r.id)
        return l.id < r.id;
    return l.index < r.index;
}

/// Sorts `keys` ascending on up to `threads` threads (slices sorted in parallel, then merged).
/// The result does not depend on the thread count: the order is total.
void sortDepthKeys(std::vector<DepthKey>& keys, int threads);

} // namespace ks::render
