#pragma once

// Private to keyswarm_sim: the worker threads of World::step.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace ks::sim {

/// A fixed set of std::threads that run one parallel-for at a time with a STATIC partition:
/// worker t always gets the t-th contiguous slice of the range. Every particle update is a pure
/// function of that particle's state, so results never depend on the partition; the static split
/// keeps the pool trivial (no work queue, no atomics per item) and the caller thread does a slice
/// itself. A thread that waits (a worker for the next parallel-for, the caller for the workers)
/// first spins for up to kSpin before it sleeps on a condition variable, as OpenMP's threads do:
/// a step makes several parallel-fors in a row, and waking a sleeping thread costs tens of
/// microseconds. See core/README.md for why this and not TBB.
class ThreadPool
{
public:
    /// threads >= 1 in total, counting the caller.
    explicit ThreadPool(int threads = 1);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int threadCount() const { return static_cast<int>(m_workers.size()) + 1; }

    /// How long a waiting thread spins before it sleeps.
    static constexpr std::chrono::microseconds kSpin{20};

    /// Calls body(begin, end) on disjoint slices covering [0, count), split at multiples of
    /// `grain`, and returns when all are done.
    void parallelFor(std::size_t count, std::size_t grain,
                     const std::function<void(std::size_t, std::size_t)>& body);

private:
    void workerLoop(int index);

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    const std::function<void(std::size_t, std::size_t)>* m_body = nullptr;
    std::size_t m_count = 0;
    std::size_t m_grain = 1;
    // Written under m_mutex; atomic so that a spinning thread may read them without it.
    std::atomic<std::size_t> m_generation = 0;
    std::atomic<int> m_pending = 0;
    bool m_stop = false;
};

} // namespace ks::sim
