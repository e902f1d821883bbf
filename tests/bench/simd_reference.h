#pragma once

// The second reference of `keyswarm_bench step` (issue 14): the best straightforward loop for the
// bench scene's physics written by hand, to show what the hardware does with it. Structure of
// arrays, one fused pass per step (gravity + drag + one octave of the same curl noise + the
// exact-arrival keyframe term, semi-implicit Euler), an OpenMP team over contiguous slices, and
// the loop vectorised by the compiler (AVX2 and baseline clones, like the engine).

#include "sim/curl_noise.h"
#include "sim/page_aligned_allocator.h"
#include "sim/scene_def.h"

#include <cstdint>
#include <vector>

namespace ks::bench {

class SimdReference
{
public:
    /// The bench scene `def` (one position keyframe on every particle, forces gravity, drag and one
    /// one-octave turbulence), from the same initial state as the engine.
    explicit SimdReference(const sim::SceneDef& def);

    void step(int threads);

    std::size_t size() const { return m_x.size(); }
    const sim::StreamVector<float>& x() const { return m_x; }

private:
    sim::SceneDef m_def;
    sim::CurlNoise m_noise;
    std::int64_t m_step = 0;
    // Hot state and the keyframe's per-particle data, as the engine keeps them (page aligned, the
    // layout that suits both loops best).
    sim::StreamVector<float> m_x, m_y, m_z, m_vx, m_vy, m_vz, m_age;
    sim::StreamVector<float> m_r, m_tx, m_ty, m_tz;
};

} // namespace ks::bench
