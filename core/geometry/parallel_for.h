#pragma once

// Private to keyswarm_geometry: the plain threads its parallel loops run on (geometry sits below
// sim's ThreadPool).

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace ks::geometry {

/// Runs fn(begin, end) over contiguous slices of [0, count) on up to 8 threads, at least `grain`
/// items each. Callers only hand it work on disjoint data whose result does not depend on the
/// slicing, so the output is the same for any thread count.
template <class Fn>
void parallelFor(std::size_t count, std::size_t grain, Fn fn)
{
    const std::size_t threads =
        std::min<std::size_t>({std::max(1u, std::thread::hardware_concurrency()), 8, (count + grain - 1) / grain});
    if (threads <= 1) {
        fn(std::size_t(0), count);
        return;
    }
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t)
        pool.emplace_back([&fn, t, threads, count] { fn(t * count / threads, (t + 1) * count / threads); });
    fn(std::size_t(0), count / threads);
    for (auto& th : pool)
        th.join();
}

} // namespace ks::geometry
