#include "sim/thread_pool.h"

#include <algorithm>

namespace ks::sim {

namespace {

// Slice t of `parts` over [0, count), aligned to `grain`.
std::pair<std::size_t, std::size_t> slice(std::size_t count, std::size_t grain, int parts, int t)
{
    const std::size_t blocks = (count + grain - 1) / grain;
    const std::size_t b0 = blocks * static_cast<std::size_t>(t) / static_cast<std::size_t>(parts);
    const std::size_t b1 = blocks * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(parts);
    return {std::min(count, b0 * grain), std::min(count, b1 * grain)};
}

// Spins until done() or ThreadPool::kSpin has passed; true if done.
template <class Done>
bool spinUntil(Done done)
{
    const auto until = std::chrono::steady_clock::now() + ThreadPool::kSpin;
    do {
        for (int i = 0; i < 64; ++i) {
            if (done())
                return true;
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
    } while (std::chrono::steady_clock::now() < until);
    return done();
}

} // namespace

ThreadPool::ThreadPool(int threads)
{
    const int workers = std::max(1, threads) - 1;
    m_workers.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i)
        m_workers.emplace_back([this, i] { workerLoop(i + 1); });
}

ThreadPool::~ThreadPool()
{
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (auto& t : m_workers)
        t.join();
}

void ThreadPool::parallelFor(std::size_t count, std::size_t grain,
                             const std::function<void(std::size_t, std::size_t)>& body)
{
    grain = std::max<std::size_t>(1, grain);
    const int parts = threadCount();
    if (parts == 1 || count <= grain) {
        if (count > 0)
            body(0, count);
        return;
    }
    {
        std::lock_guard lock(m_mutex);
        m_body = &body;
        m_count = count;
        m_grain = grain;
        m_pending = parts - 1;
        ++m_generation;
    }
    m_wake.notify_all();
    const auto [b, e] = slice(count, grain, parts, 0);
    if (b < e)
        body(b, e);
    spinUntil([this] { return m_pending.load(std::memory_order_acquire) == 0; });
    std::unique_lock lock(m_mutex);
    m_done.wait(lock, [this] { return m_pending == 0; });
    m_body = nullptr;
}

void ThreadPool::workerLoop(int index)
{
    std::size_t seen = 0;
    for (;;) {
        const std::function<void(std::size_t, std::size_t)>* body = nullptr;
        std::size_t count = 0, grain = 1;
        spinUntil([&] { return m_generation.load(std::memory_order_acquire) != seen; });
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
            if (m_stop)
                return;
            seen = m_generation;
            body = m_body;
            count = m_count;
            grain = m_grain;
        }
        const auto [b, e] = slice(count, grain, threadCount(), index);
        if (b < e)
            (*body)(b, e);
        {
            std::lock_guard lock(m_mutex);
            --m_pending;
        }
        m_done.notify_one();
    }
}

} // namespace ks::sim
