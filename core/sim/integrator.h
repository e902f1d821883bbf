#pragma once

// Private to keyswarm_sim: the integration kernels of one chunk (DESIGN §3, semi-implicit Euler
// v += h a; x += h v) and the per-step constants of a driving keyframe they read.

#include "base/rng.h"
#include "sim/simd_clones.h"
#include "sim/world_state.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace ks::sim {

// Particles are stepped in chunks whose force accumulators fit in L1; each force is a separate
// vectorised pass over the chunk (STYLE §4: forces as pure functions over spans).
constexpr std::size_t kChunk = 512;

// The smoothness histogram (KeyframeStats::velocityHistogram) counts every particle of one chunk
// in smoothnessChunkStride(): all chunks in worlds of fewer than 2 x kMinSmoothnessSample particles;
// in larger ones every 2nd, 4th, ... 64th chunk, the widest stride that still counts
// kMinSmoothnessSample particles a step. A fixed sample spread through the buffer, the same for
// any thread count, with exact bins. Counting every particle cost a tenth of the step at 1M
// (core/README.md, "The smoothness sample").
constexpr std::size_t kMinSmoothnessSample = 16384;

constexpr std::size_t smoothnessChunkStride(std::size_t particles)
{
    const std::size_t chunks = particles / kChunk;
    std::size_t stride = 1;
    while (stride < 64 && chunks / (2 * stride) * kChunk >= kMinSmoothnessSample)
        stride *= 2;
    return stride;
}

enum class SlotMode : std::uint8_t { Free, Travel, Hold };

// Per-step constants of one driving keyframe (slot = keyframe index + 1; slot 0 = free).
struct SlotParams
{
    SlotMode mode = SlotMode::Free;
    float s = 1.0f;     // the paper's s_i at the end of this step
    float nh = 0.0f;    // N h
    float c2 = 0.0f;    // 2 / (h^2 N (N + 1)), or the position gain of the arrive-at-rest plan
    float cv = 0.0f;    // velocity gain of the arrive-at-rest plan, a_key += cv v (0 otherwise)
    float stiffness = 0.0f;
    float damping = 0.0f;
    float jitter = 0.0f;
    bool detour = false; // Travel: plausibility may have chosen per-particle detours (pathDx/y/z)
};

// Free particles: semi-implicit Euler, v += h a; x += h v (DESIGN §3).
[[gnu::always_inline]] inline void integrateFree(float* __restrict x, float* __restrict y, float* __restrict z, float* __restrict vx,
                   float* __restrict vy, float* __restrict vz, float* __restrict age, const float* __restrict ax,
                   const float* __restrict ay, const float* __restrict az, std::size_t n, float hf)
{
    for (std::size_t i = 0; i < n; ++i) {
        vx[i] += hf * ax[i];
        vy[i] += hf * ay[i];
        vz[i] += hf * az[i];
        x[i] += hf * vx[i];
        y[i] += hf * vy[i];
        z[i] += hf * vz[i];
        age[i] += hf;
    }
}

// Held particles, a whole chunk of them: a damped spring to the target with external forces off
// (so none are accumulated for the chunk), plus the hold's jitter, counters 3k .. 3k + 2 of each
// particle's HoldJitter stream. The same arithmetic, in the same order, as the mixed-chunk loop in
// World::Impl::integrate, so a particle moves by the same bits whichever loop steps it.
[[gnu::always_inline]] inline void integrateHold(float* __restrict x, float* __restrict y, float* __restrict z,
                                                 float* __restrict vx, float* __restrict vy, float* __restrict vz,
                                                 float* __restrict age, const float* __restrict px,
                                                 const float* __restrict py, const float* __restrict pz,
                                                 const std::uint32_t* __restrict id, std::size_t n, float hf,
                                                 const SlotParams& sp, std::uint64_t seed, std::int64_t k)
{
    alignas(64) float jx[kChunk], jy[kChunk], jz[kChunk];
    if (sp.jitter > 0.0f) {
        const std::uint64_t c0 = static_cast<std::uint64_t>(k) * 3;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint64_t stream = randomStream(seed, id[i], RandomPurpose::HoldJitter);
            jx[i] = sp.jitter * (2.0f * uniformFloat(randomAt(stream, c0)) - 1.0f);
            jy[i] = sp.jitter * (2.0f * uniformFloat(randomAt(stream, c0 + 1)) - 1.0f);
            jz[i] = sp.jitter * (2.0f * uniformFloat(randomAt(stream, c0 + 2)) - 1.0f);
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        float a0 = -sp.stiffness * (x[i] - px[i]) - sp.damping * vx[i];
        float a1 = -sp.stiffness * (y[i] - py[i]) - sp.damping * vy[i];
        float a2 = -sp.stiffness * (z[i] - pz[i]) - sp.damping * vz[i];
        if (sp.jitter > 0.0f) {
            a0 += jx[i];
            a1 += jy[i];
            a2 += jz[i];
        }
        vx[i] += hf * a0;
        vy[i] += hf * a1;
        vz[i] += hf * a2;
        x[i] += hf * vx[i];
        y[i] += hf * vy[i];
        z[i] += hf * vz[i];
        age[i] += hf;
    }
}

// The bin of |dv| / |v| in KeyframeStats::velocityHistogram, or -1 when |v| is below 1e-3 (a
// particle at rest has no meaningful ratio). The float's bit pattern is monotonic in its value,
// so its top bits are a log-spaced bin: no log() per particle.
inline std::int32_t velocityBin(float ovx, float ovy, float ovz, float vx, float vy, float vz)
{
    // Branch-free (selects only, 32-bit lanes throughout) so the chunk loop vectorises.
    const float speed2 = ovx * ovx + ovy * ovy + ovz * ovz;
    const bool moving = speed2 >= 1e-6f;
    const float dx = vx - ovx, dy = vy - ovy, dz = vz - ovz;
    const float ratio = std::sqrt((dx * dx + dy * dy + dz * dz) / (moving ? speed2 : 1.0f));
    const auto bits = static_cast<std::int32_t>(std::bit_cast<std::uint32_t>(ratio) >> KeyframeStats::kVelocityBinShift);
    const std::int32_t bin = std::clamp<std::int32_t>(bits - static_cast<std::int32_t>(KeyframeStats::kVelocityBinBase),
                                                      0, KeyframeStats::kVelocityBins - 1);
    return moving ? bin : -1;
}

// Paper §3 / DESIGN §3.1, one keyframe: a = r_i s_i F_i + a_key with the discrete-exact
// a_key = (p_n - x_i - N h v_i) / (h^2 N (N + 1) / 2), N the steps left; particles of the chunk that
// the keyframe does not drive (r = 0) get plain F_i. Bins also writes each particle's bin of the
// smoothness histogram (velocityBin of the velocities before and after; -1 for particles the
// keyframe does not drive), computed here while both velocities are in registers; Rest adds the
// arrive-at-rest plan's velocity term (cv).
template <bool Detour, bool Bins, bool Rest>
[[gnu::always_inline]] inline void integrateTravel(float* __restrict x, float* __restrict y, float* __restrict z,
                                                   float* __restrict vx, float* __restrict vy, float* __restrict vz,
                                                   float* __restrict age, const float* __restrict ax,
                                                   const float* __restrict ay, const float* __restrict az,
                                                   const float* __restrict r, const float* __restrict px,
                                                   const float* __restrict py, const float* __restrict pz,
                                                   const float* __restrict dx, const float* __restrict dy,
                                                   const float* __restrict dz, const std::uint16_t* __restrict drive,
                                                   std::int32_t* __restrict bins, std::size_t n, float hf,
                                                   SlotParams sp)
{
    for (std::size_t i = 0; i < n; ++i) {
        const bool on = r[i] > 0.0f;
        const float w = on ? sp.s * r[i] : 1.0f;
        const float c = on ? sp.c2 : 0.0f;
        const float ox = vx[i], oy = vy[i], oz = vz[i];
        float kx = (px[i] - x[i] - sp.nh * ox) * c;
        float ky = (py[i] - y[i] - sp.nh * oy) * c;
        float kz = (pz[i] - z[i] - sp.nh * oz) * c;
        if constexpr (Rest) {
            const float cv = on ? sp.cv : 0.0f;
            kx += cv * ox;
            ky += cv * oy;
            kz += cv * oz;
        }
        // The detour (plausibility, 0 unless chosen) is weighted like F_i: gone on the last step.
        // Without detours the arrays are not read at all: at 1M particles the step is memory-bound.
        const float nx = ox + hf * (w * (Detour ? ax[i] + dx[i] : ax[i]) + kx);
        const float ny = oy + hf * (w * (Detour ? ay[i] + dy[i] : ay[i]) + ky);
        const float nz = oz + hf * (w * (Detour ? az[i] + dz[i] : az[i]) + kz);
        vx[i] = nx;
        vy[i] = ny;
        vz[i] = nz;
        x[i] += hf * nx;
        y[i] += hf * ny;
        z[i] += hf * nz;
        age[i] += hf;
        if constexpr (Bins) {
            const std::int32_t bin = velocityBin(ox, oy, oz, nx, ny, nz);
            bins[i] = drive[i] != 0 ? bin : -1;
        }
    }
}

} // namespace ks::sim
