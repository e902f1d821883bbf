#pragma once

#include <atomic>
#include <stdexcept>

namespace ks::base {

/// Set by the command line's SIGINT/SIGTERM handler during an export (a lock-free store, safe in a
/// signal handler) and never cleared: the process is about to end. The long stages of the engine
/// poll it (each simulation step, target sampling, least-travel assignment) and stop with
/// Interrupted, so a signal during a pre-roll is honoured within a fraction of a second instead of
/// after the frame in flight (issue 29). The editor never sets it.
inline std::atomic<bool> g_interruptRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

inline bool interruptRequested()
{
    return g_interruptRequested.load(std::memory_order_relaxed);
}

/// What a stage throws when it stops for interruptRequested(); not a bad-input error.
struct Interrupted : std::runtime_error
{
    Interrupted() : std::runtime_error("interrupted") {}
};

inline void throwIfInterrupted()
{
    if (interruptRequested())
        throw Interrupted();
}

} // namespace ks::base
