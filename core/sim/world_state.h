#pragma once

#include "sim/particle_buffer.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ks::sim {

enum class KeyframePhase {
    Pending, ///< before activation
    Travel,  ///< [activation, arrival): driven toward the targets
    Hold,    ///< arrived, holding for hold.duration steps
    Done,    ///< released (or an attribute keyframe that has reached its values)
};

/// What a keyframe decided at activation: which particles it drives and where they go. Readable
/// by the editor (World::keyframeTargets) to draw destinations; part of a checkpoint because it
/// depends on the state at activation.
struct KeyframeTargets
{
    std::uint32_t keyframeId = 0;
    KeyframePhase phase = KeyframePhase::Pending;
    std::vector<std::uint32_t> particles; ///< particle indices (ascending); id = particles().id[i]
    std::vector<float> tx, ty, tz;        ///< destination per selected particle (position, density)
    std::vector<float> tr, tg, tb, ta;    ///< target RGBA per selected particle; empty when none
    /// Density keyframes: the target area of each selected particle (index into density.areas).
    std::vector<std::uint32_t> area;

    bool operator==(const KeyframeTargets&) const = default;
};

/// Particle positions recorded at a step for a Snapshot target (indexed by particle index).
struct Snapshot
{
    std::uint32_t keyframeId = 0;
    std::vector<float> x, y, z;

    bool operator==(const Snapshot&) const = default;
};

/// A checkpoint: exactly what is needed to continue bit-identically (everything else is derived
/// from the SceneDef). A value type; the editor keeps many.
struct WorldState
{
    std::int64_t step = 0;
    ParticleBuffer particles;
    std::vector<KeyframeTargets> keyframes; ///< one per keyframe of the def, same order
    std::vector<Snapshot> snapshots;        ///< recorded so far, one per Snapshot-target keyframe

    /// Approximate heap bytes held.
    std::size_t bytes() const;

    bool operator==(const WorldState&) const = default;
};

} // namespace ks::sim
