#include "render/depth_sort.h"

#include <algorithm>
#include <thread>

namespace ks::render {

void sortDepthKeys(std::vector<DepthKey>& keys, int threads)
{
    const std::size_t n = keys.size();
    // Below this a second thread costs more than it saves.
    constexpr std::size_t kMinSlice = 1 << 15;
    std::size_t slices = 1;
    while (slices * 2 <= static_cast<std::size_t>(std::max(threads, 1)) && n / (slices * 2) >= kMinSlice)
        slices *= 2;
    if (slices == 1) {
        std::sort(keys.begin(), keys.end());
        return;
    }
    std::vector<std::size_t> bounds(slices + 1);
    for (std::size_t s = 0; s <= slices; ++s)
        bounds[s] = n * s / slices;
    {
        std::vector<std::thread> workers;
        for (std::size_t s = 1; s < slices; ++s)
            workers.emplace_back([&keys, &bounds, s] {
                std::sort(keys.begin() + static_cast<std::ptrdiff_t>(bounds[s]),
                          keys.begin() + static_cast<std::ptrdiff_t>(bounds[s + 1]));
            });
        std::sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(bounds[1]));
        for (std::thread& w : workers)
            w.join();
    }
    // Merge neighbouring runs, pairs of pairs in parallel, until one run is left.
    std::vector<DepthKey> scratch(n);
    std::vector<DepthKey>* from = &keys;
    std::vector<DepthKey>* to = &scratch;
    for (std::size_t width = 1; width < slices; width *= 2) {
        std::vector<std::thread> workers;
        for (std::size_t s = 0; s < slices; s += 2 * width) {
            const std::size_t a = bounds[s];
            const std::size_t m = bounds[std::min(s + width, slices)];
            const std::size_t b = bounds[std::min(s + 2 * width, slices)];
            workers.emplace_back([from, to, a, m, b] {
                std::merge(from->begin() + static_cast<std::ptrdiff_t>(a), from->begin() + static_cast<std::ptrdiff_t>(m),
                           from->begin() + static_cast<std::ptrdiff_t>(m), from->begin() + static_cast<std::ptrdiff_t>(b),
                           to->begin() + static_cast<std::ptrdiff_t>(a));
            });
        }
        for (std::thread& w : workers)
            w.join();
        std::swap(from, to);
    }
    if (from != &keys)
        keys.swap(*from);
}

} // namespace ks::render
