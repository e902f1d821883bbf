#pragma once

#include "sim/world_state.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

namespace ks::ui {

/// World states every K frames within a memory budget (DESIGN §4): scrubbing restores the nearest
/// checkpoint at or before the wanted frame and simulates the rest, so a scrub costs at most K
/// frames of simulation. When the budget would be exceeded the cache thins itself instead of
/// dropping a whole time range: K doubles and every other checkpoint goes, so coverage stays even
/// over the shot (the frame-0 state is always kept while it fits).
class CheckpointCache
{
public:
    /// Defaults: a checkpoint every 5 frames, 512 MiB (about 800 checkpoints of 12,000 particles).
    explicit CheckpointCache(std::size_t budgetBytes = 512u << 20, int intervalFrames = 5);

    /// The user's K; the effective interval may be a power-of-two multiple of it (see thinning).
    void setInterval(int frames);
    int baseInterval() const { return m_baseInterval; }
    int interval() const { return m_interval; }
    void setBudget(std::size_t bytes);
    std::size_t budget() const { return m_budget; }

    /// True when a state for `frame` should be stored (on the interval grid and not cached).
    bool wants(int frame) const;
    /// Stores the state at `frame` (state.step is the frame's first step), then thins to the budget.
    void insert(int frame, sim::WorldState state);
    /// The latest checkpoint at or before `frame`, or null; `outFrame` receives its frame.
    const sim::WorldState* nearestAtOrBefore(int frame, int* outFrame = nullptr) const;
    /// Drops every state at or after `step`: an edit whose first effect is on step `step` leaves
    /// earlier states valid. (The state taken at `step` itself is dropped too: sources emit and
    /// keyframes activate as part of reaching a step, so it may already show the edit.)
    void invalidateFromStep(std::int64_t step);
    void clear();

    std::vector<int> frames() const;
    int count() const { return static_cast<int>(m_states.size()); }
    std::size_t bytes() const { return m_bytes; }

private:
    void thinToBudget();

    std::map<int, sim::WorldState> m_states;
    std::map<int, std::size_t> m_sizes;
    std::size_t m_bytes = 0;
    std::size_t m_budget;
    int m_baseInterval;
    int m_interval;
};

} // namespace ks::ui
