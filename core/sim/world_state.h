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

/// Run-time figures of one keyframe, accumulated step by step; World::keyframeDiagnostics is derived
/// from it. Integer counts and sums taken in particle order, so identical for any thread count.
struct KeyframeStats
{
    /// Log-spaced bins of the per-step |dv| / |v| of driven particles in Travel: bin b covers the
    /// floats whose bit pattern shifted right by kVelocityBinShift is kVelocityBinBase + b
    /// (16 bins per octave, 2^-20 to 2^12; outside values land in the first / last bin).
    static constexpr int kVelocityBins = 512;
    static constexpr int kVelocityBinShift = 19;
    static constexpr std::uint32_t kVelocityBinBase = 107u << 4; // 2^-20
    std::vector<std::uint64_t> velocityHistogram;
    std::uint64_t evaluations = 0;
    std::uint64_t candidates = 0;
    std::uint64_t replacements = 0;
    std::uint64_t obstacleEntries = 0;
    double gSum = 0.0; ///< sum of the chosen paths' g, in particle order per evaluation step
    double gMin = 1.0;
    int maxAttemptsUsed = 0;

    bool operator==(const KeyframeStats&) const = default;
};

/// A checkpoint: exactly what is needed to continue bit-identically (everything else is derived
/// from the SceneDef). A value type; the editor keeps many.
struct WorldState
{
    std::int64_t step = 0;
    ParticleBuffer particles;
    std::vector<KeyframeTargets> keyframes; ///< one per keyframe of the def, same order
    std::vector<Snapshot> snapshots;        ///< recorded so far, one per Snapshot-target keyframe
    /// One per keyframe of the def (same order); empty = nothing measured yet.
    std::vector<KeyframeStats> stats;
    /// Plausibility's current path choice per particle (indexed by particle): r_i (0 = none chosen,
    /// the keyframe's own r_i applies) and the detour acceleration. Empty = none chosen.
    std::vector<float> pathR, pathDx, pathDy, pathDz;

    /// Approximate heap bytes held.
    std::size_t bytes() const;

    bool operator==(const WorldState&) const = default;
};

} // namespace ks::sim
