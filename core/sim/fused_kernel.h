#pragma once

// Private to keyswarm_sim: the step of one chunk in a single pass for the common force set —
// gravity and wind without a region (one constant), at most one drag and at most one one-octave
// turbulence, neither with a region. Forces, keyframe term, integration and the smoothness bin are
// computed per particle in registers, so each array streams through the core once per step. Every
// expression is the pass-based path's (forces.cpp, curl_noise.cpp, integrator.h) term for term, in
// the order of the force list, so both paths give the same bits; other force sets take that path.

#include "sim/curl_noise.h"
#include "sim/force_def.h"
#include "sim/integrator.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace ks::sim {

/// The per-step constants of the fused path.
struct FusedForces
{
    static constexpr int kModes = CurlNoise::kModesPerOctave;
    bool drag = false;
    bool dragStill = false; ///< the drag's medium velocity is +0: `v - w` is `v`, bit for bit
    bool turbulence = false;
    bool turbulenceFirst = false; ///< the turbulence comes before the drag in the force list
    float g[3] = {0.0f, 0.0f, 0.0f}; ///< constantAcceleration()
    float lin = 0.0f, quad = 0.0f, maxDrag = 0.0f, wx = 0.0f, wy = 0.0f, wz = 0.0f;
    // Turbulence modes at this step's time, the amplitude folded into the direction (as in
    // CurlNoise::accumulate).
    float kx[kModes] = {}, ky[kModes] = {}, kz[kModes] = {}, ph[kModes] = {};
    float ux[kModes] = {}, uy[kModes] = {}, uz[kModes] = {};
};

/// The fused constants of step k, or nothing when the active forces are not that set.
std::optional<FusedForces> fusedForcesOf(const std::vector<ForceDef>& forces, const std::vector<std::optional<CurlNoise>>& noise,
                                         std::int64_t k, double h, const float constAccel[3]);

/// The drag of the fused path: none, through a medium at rest (FusedForces::dragStill) or moving.
enum class FusedDrag : std::uint8_t { None, Still, Moving };

// The drag of forces.cpp on a particle with velocity (ox, oy, oz), added to (ax, ay, az).
template <FusedDrag Drag>
[[gnu::always_inline]] inline void addFusedDrag(const FusedForces& f, float ox, float oy, float oz, float& ax, float& ay,
                                                float& az)
{
    // x - (+0) is x for every float, so a medium at rest skips the subtraction.
    constexpr bool still = Drag == FusedDrag::Still;
    const float dx = still ? ox : ox - f.wx, dy = still ? oy : oy - f.wy, dz = still ? oz : oz - f.wz;
    const float c = std::min(f.lin + f.quad * std::sqrt(dx * dx + dy * dy + dz * dz), f.maxDrag);
    ax -= c * dx;
    ay -= c * dy;
    az -= c * dz;
}

// CurlNoise::accumulate's one-octave turbulence at (px, py, pz), added to (ax, ay, az).
[[gnu::always_inline]] inline void addFusedTurbulence(const FusedForces& f, float px, float py, float pz, float& ax,
                                                      float& ay, float& az)
{
    float sx = 0.0f, sy = 0.0f, sz = 0.0f;
#pragma GCC unroll 16
    for (int j = 0; j < FusedForces::kModes; ++j) {
        const float c = cosTurns(f.kx[j] * px + f.ky[j] * py + f.kz[j] * pz + f.ph[j]);
        sx += c * f.ux[j];
        sy += c * f.uy[j];
        sz += c * f.uz[j];
    }
    ax += sx;
    ay += sy;
    az += sz;
}

// F_i of one particle at (px, py, pz) with velocity (ox, oy, oz): a = g, then drag and turbulence
// in force-list order — forces.cpp's and CurlNoise::accumulate's expressions. (Functions, not
// lambdas: GCC does not always inline a lambda, and a call in the loop keeps it scalar.)
template <FusedDrag Drag, bool Turb, bool TurbFirst>
[[gnu::always_inline]] inline void fusedAcceleration(const FusedForces& f, float px, float py, float pz, float ox,
                                                     float oy, float oz, float& ax, float& ay, float& az)
{
    ax = f.g[0];
    ay = f.g[1];
    az = f.g[2];
    if constexpr (Turb && TurbFirst)
        addFusedTurbulence(f, px, py, pz, ax, ay, az);
    if constexpr (Drag != FusedDrag::None)
        addFusedDrag<Drag>(f, ox, oy, oz, ax, ay, az);
    if constexpr (Turb && !TurbFirst)
        addFusedTurbulence(f, px, py, pz, ax, ay, az);
}

// a = F_i; Travel: a = r_i s_i F_i + a_key (DESIGN §3.1), else plain F_i; semi-implicit Euler;
// Bins (with Travel) also writes the smoothness bins (-1 for the particles the keyframe does not
// drive); Rest adds the arrive-at-rest plan's velocity term (SlotParams::cv).
template <FusedDrag Drag, bool Turb, bool TurbFirst, bool Travel, bool Bins, bool Rest>
[[gnu::always_inline]] inline void integrateFused(const FusedForces& forces, float* __restrict x, float* __restrict y,
                                                  float* __restrict z, float* __restrict vx, float* __restrict vy,
                                                  float* __restrict vz, float* __restrict age,
                                                  const float* __restrict r, const float* __restrict px,
                                                  const float* __restrict py, const float* __restrict pz,
                                                  std::int32_t* __restrict bins, std::size_t n, float hf, SlotParams sp)
{
    const FusedForces f = forces; // a local copy: the stores below cannot alias it
    for (std::size_t i = 0; i < n; ++i) {
        const float px0 = x[i], py0 = y[i], pz0 = z[i];
        const float ox = vx[i], oy = vy[i], oz = vz[i];
        float ax, ay, az;
        fusedAcceleration<Drag, Turb, TurbFirst>(f, px0, py0, pz0, ox, oy, oz, ax, ay, az);
        float nx, ny, nz;
        if constexpr (Travel) {
            const bool on = r[i] > 0.0f;
            const float w = on ? sp.s * r[i] : 1.0f;
            const float c = on ? sp.c2 : 0.0f;
            float kx = (px[i] - px0 - sp.nh * ox) * c;
            float ky = (py[i] - py0 - sp.nh * oy) * c;
            float kz = (pz[i] - pz0 - sp.nh * oz) * c;
            if constexpr (Rest) {
                const float cv = on ? sp.cv : 0.0f;
                kx += cv * ox;
                ky += cv * oy;
                kz += cv * oz;
            }
            nx = ox + hf * (w * ax + kx);
            ny = oy + hf * (w * ay + ky);
            nz = oz + hf * (w * az + kz);
        } else {
            nx = ox + hf * ax;
            ny = oy + hf * ay;
            nz = oz + hf * az;
        }
        vx[i] = nx;
        vy[i] = ny;
        vz[i] = nz;
        x[i] = px0 + hf * nx;
        y[i] = py0 + hf * ny;
        z[i] = pz0 + hf * nz;
        age[i] += hf;
        if constexpr (Bins) {
            // r_i > 0 exactly for the particles a keyframe drives (drive[i] != 0: claim(),
            // release() and rebuildDerived() set both together), and reading r keeps every lane of
            // the loop 32 bits wide: GCC then takes 16-wide AVX-512 vectors.
            const std::int32_t bin = velocityBin(ox, oy, oz, nx, ny, nz);
            bins[i] = r[i] > 0.0f ? bin : -1;
        }
    }
}

/// Calls Kernel<Drag, Turb, TurbFirst>::run(f, args...) for f's force set.
template <template <FusedDrag, bool, bool> class Kernel, class... Args>
[[gnu::always_inline]] inline void dispatchFused(const FusedForces& f, Args&&... args)
{
    constexpr FusedDrag still = FusedDrag::Still, moving = FusedDrag::Moving;
    if (f.drag && f.dragStill && f.turbulence && f.turbulenceFirst)
        Kernel<still, true, true>::run(f, args...);
    else if (f.drag && f.dragStill && f.turbulence)
        Kernel<still, true, false>::run(f, args...);
    else if (f.drag && f.dragStill)
        Kernel<still, false, false>::run(f, args...);
    else if (f.drag && f.turbulence && f.turbulenceFirst)
        Kernel<moving, true, true>::run(f, args...);
    else if (f.drag && f.turbulence)
        Kernel<moving, true, false>::run(f, args...);
    else if (f.drag)
        Kernel<moving, false, false>::run(f, args...);
    else if (f.turbulence)
        Kernel<FusedDrag::None, true, false>::run(f, args...);
    else
        Kernel<FusedDrag::None, false, false>::run(f, args...);
}

} // namespace ks::sim
