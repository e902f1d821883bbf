#pragma once

#include <cstdint>

namespace ks::sim {

/// Plausibility testing of a keyframe's paths (paper §6, DESIGN §3.4). While the keyframe drives a
/// particle, every `cadence` steps it simulates `maxAttempts` candidate continuations of `window`
/// steps from a copy of the particle's state with the real forces; candidates differ by r_i (and
/// by a random detour acceleration when `detour` > 0). Each path is scored
///   g = g(d) g(p) g(v),  g(d) = exp(-|x_W - dest|^2 / (2 (sigmaD L)^2)),  g(p) = hc hs,
///   hs = exp(-k |x - temporary target|^2 / L^2) (morph keyframes only),
///   g(v) = prod over steps exp(-c |v_c - v_p| / |v_p|),
/// with L the size of the target (the diagonal of its bounds). The first candidate is accepted; a
/// later one replaces the current one when g(candidate) / g(current) > `threshold`; the search
/// stops once g(current) >= `level` or after maxAttempts. a_key is recomputed every step, so the
/// arrival stays exact whatever path is chosen.
struct PlausibilityDef
{
    bool enabled = false;
    // Defaults measured on the howdy scene (core/README.md, sim): judging the whole remaining path
    // every 30 steps with a detour of 1 lowers the 99th-percentile |dv|/|v| by ~40%, at less cost
    // than an 8-step window every step, which lowers it by ~15%.
    std::int64_t window = 0;   ///< look-ahead steps, >= 1; 0 = the whole remaining path to arrival
    std::int64_t cadence = 30; ///< steps between evaluations, >= 1
    int maxAttempts = 4;      ///< candidates per evaluation, 1..64
    double threshold = 1.0;   ///< accept a candidate when g(candidate) / g(current) > threshold, > 0
    double level = 0.9;       ///< stop searching once g(current) >= level, in (0, 1]
    double sigmaD = 0.3;      ///< g(d) width, as a fraction of the target size, > 0
    double k = 10.0;          ///< hs sharpness (morph keyframes), >= 0
    double c = 1.0;           ///< g(v) sharpness, >= 0
    bool viability = true;    ///< hc: a path that enters an obstacle scores 0
    double detour = 1.0;      ///< +- random acceleration per candidate (scene units / s^2), weighted like F_i

    bool operator==(const PlausibilityDef&) const = default;
};

/// What plausibility testing (and the path smoothness of every position or density keyframe)
/// measured so far in a run. Part of the checkpoint, so a restored world reports the same.
struct KeyframeDiagnostics
{
    std::uint32_t keyframeId = 0;
    std::uint64_t evaluations = 0;     ///< particle evaluations (each simulates up to maxAttempts)
    std::uint64_t candidates = 0;      ///< candidate paths simulated
    std::uint64_t replacements = 0;    ///< candidates that replaced the current path
    double meanG = 0.0;                ///< mean g of the chosen paths over all evaluations
    double minG = 0.0;                 ///< smallest g of a chosen path
    double meanAttempts = 0.0;         ///< candidates per evaluation
    int maxAttemptsUsed = 0;
    /// Fraction of the candidates after the first that were accepted (replacements / (candidates -
    /// evaluations)); 0 when none were tried.
    double acceptanceRate = 0.0;
    /// 99th percentile of per-step |v(t+h) - v(t)| / |v(t)| over the driven particles' Travel steps
    /// (steps with |v(t)| below 1e-3 scene units / s are skipped), measured with or without
    /// plausibility so the two can be compared.
    double velocityChangeP99 = 0.0;
    std::uint64_t velocitySamples = 0; ///< steps that entered velocityChangeP99
    std::uint64_t obstacleEntries = 0; ///< driven particles that ended a step inside an obstacle
};

} // namespace ks::sim
