#pragma once

// Private to keyswarm_geometry: the plain threads its parallel loops run on (geometry sits below
// sim's ThreadPool).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace ks::geometry {

/// Up to 8 threads, the machine's count when `requested` is 0.
inline std::size_t geometryThreads(std::size_t requested = 0)
{
    const std::size_t machine = std::max(1u, std::thread::hardware_concurrency());
    return std::min<std::size_t>(requested == 0 ? machine : requested, 8);
}

/// Runs fn(begin, end) over contiguous slices of [0, count) on up to 8 threads, at least `grain`
/// items each. Callers only hand it work on disjoint data whose result does not depend on the
/// slicing, so the output is the same for any thread count.
template <class Fn>
void parallelFor(std::size_t count, std::size_t grain, Fn fn)
{
    const std::size_t threads = std::min<std::size_t>(geometryThreads(), (count + grain - 1) / grain);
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

/// Runs fn(i) for every i in [0, count) on `threads` threads (see geometryThreads()), each taking
/// the next item when it is free: for items of uneven cost. The same contract as parallelFor: the
/// items touch disjoint data, so which thread runs which item does not change the result.
template <class Fn>
void parallelForEach(std::size_t count, std::size_t threads, Fn fn)
{
    const std::size_t used = std::min(geometryThreads(threads), count);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < count;
             i = next.fetch_add(1, std::memory_order_relaxed))
            fn(i);
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < used; ++t)
        pool.emplace_back(work);
    work();
    for (auto& th : pool)
        th.join();
}

} // namespace ks::geometry
