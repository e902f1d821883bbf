#include "checkpoint_cache.h"

#include <algorithm>
#include <limits>

namespace ks::ui {

CheckpointCache::CheckpointCache(std::size_t budgetBytes, int intervalFrames)
    : m_budget(budgetBytes), m_baseInterval(std::max(1, intervalFrames)), m_interval(m_baseInterval)
{}

void CheckpointCache::setInterval(int frames)
{
    m_baseInterval = std::max(1, frames);
    m_interval = m_baseInterval;
    // Keep what still lies on the new grid; the rest would only confuse the thinning rule.
    for (auto it = m_states.begin(); it != m_states.end();) {
        if (it->first % m_interval != 0) {
            m_bytes -= m_sizes[it->first];
            m_sizes.erase(it->first);
            it = m_states.erase(it);
        } else {
            ++it;
        }
    }
    thinToBudget();
}

void CheckpointCache::setBudget(std::size_t bytes)
{
    m_budget = bytes;
    thinToBudget();
}

bool CheckpointCache::wants(int frame) const
{
    return frame >= 0 && frame % m_interval == 0 && !m_states.contains(frame);
}

void CheckpointCache::insert(int frame, sim::WorldState state)
{
    if (frame < 0 || frame % m_interval != 0)
        return;
    const std::size_t size = state.bytes() + sizeof(sim::WorldState);
    if (auto it = m_sizes.find(frame); it != m_sizes.end())
        m_bytes -= it->second;
    m_states.insert_or_assign(frame, std::move(state));
    m_sizes[frame] = size;
    m_bytes += size;
    thinToBudget();
}

void CheckpointCache::thinToBudget()
{
    while (m_bytes > m_budget && !m_states.empty()) {
        if (m_states.size() == 1 || m_interval > std::numeric_limits<int>::max() / 2) {
            // Even one state does not fit: the budget rules, scrubbing re-simulates from step 0.
            clear();
            return;
        }
        m_interval *= 2;
        for (auto it = m_states.begin(); it != m_states.end();) {
            if (it->first % m_interval != 0) {
                m_bytes -= m_sizes[it->first];
                m_sizes.erase(it->first);
                it = m_states.erase(it);
            } else {
                ++it;
            }
        }
    }
}

const sim::WorldState* CheckpointCache::nearestAtOrBefore(int frame, int* outFrame) const
{
    auto it = m_states.upper_bound(frame);
    if (it == m_states.begin())
        return nullptr;
    --it;
    if (outFrame)
        *outFrame = it->first;
    return &it->second;
}

void CheckpointCache::invalidateFromStep(std::int64_t step)
{
    for (auto it = m_states.begin(); it != m_states.end();) {
        if (it->second.step >= step) {
            m_bytes -= m_sizes[it->first];
            m_sizes.erase(it->first);
            it = m_states.erase(it);
        } else {
            ++it;
        }
    }
}

void CheckpointCache::clear()
{
    m_states.clear();
    m_sizes.clear();
    m_bytes = 0;
}

std::vector<int> CheckpointCache::frames() const
{
    std::vector<int> out;
    out.reserve(m_states.size());
    for (const auto& [frame, state] : m_states)
        out.push_back(frame);
    return out;
}

} // namespace ks::ui
