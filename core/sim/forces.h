#pragma once

// Private to keyswarm_sim: the external forces F_i (DESIGN §3) as free functions over SoA arrays
// (PBD's stateless constraint functions, Box2D v3's stage functions), shared by the real step and
// plausibility's candidate paths so both follow the same math bit for bit.

#include "sim/curl_noise.h"
#include "sim/force_def.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ks::sim {

/// Whether any force follows an animation (ForceDef::animations).
bool anyForceAnimated(const std::vector<ForceDef>& forces);

/// The forces as they are at step k (issue 25): `out` becomes `base` (copied when its size differs,
/// else only the animated parameters are rewritten, with no allocation) with every animated
/// parameter evaluated at k. A pure function of (base, k): the same bits on any thread and after a
/// restore. A Bézier overshoot below a parameter's floor is clamped (falloff > 0, drag strength >= 0).
void forcesAtStep(const std::vector<ForceDef>& base, std::int64_t k, std::vector<ForceDef>& out);

/// Sets each turbulence's noise to step k (noises[fi] for force fi; the others are nullopt): its
/// time k h, or, when its speed is animated, its evolution h * (the speed curve's integral over
/// steps [0, k]) so that keying the speed never makes the field jump (issue 25); an animated
/// frequency rescales its wave vectors. A pure function of (forces, k, h), like forcesAtStep.
void setNoisesAtStep(const std::vector<ForceDef>& forces, std::int64_t k, double h, std::optional<CurlNoise>* noises);

/// Gravity and wind without a region are the same for every particle: their sum at step k, folded
/// into one constant that accumulateForces() leaves out.
void constantAcceleration(const std::vector<ForceDef>& forces, std::int64_t k, float out[3]);

/// F_i at step k for n <= kChunk particles given by their arrays (the real state or plausibility's
/// candidate copies), accumulated into ax, ay, az; noises[fi] is force fi's turbulence set to step
/// k's time. Each force is one branch-free pass over the arrays.
/// Built per instruction set (KS_SIM_CLONES on the definition, simd_clones.h), picked at load time.
void accumulateForces(const std::vector<ForceDef>& forces, double h, std::int64_t k,
                      const std::optional<CurlNoise>* noises, const float* x, const float* y, const float* z,
                      const float* vx, const float* vy, const float* vz, const float* age, std::size_t n,
                      float* ax, float* ay, float* az);

} // namespace ks::sim
