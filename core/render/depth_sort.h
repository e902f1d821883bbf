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

/// Sorts `keys` ascending (operator<). They must come in ascending index order, as the renderer
/// builds them: ties of (key, id) then stay in it. `threads` is a hint (the sort is one radix
/// sort; the result never depends on it).
void sortDepthKeys(std::vector<DepthKey>& keys, int threads);

} // namespace ks::render
