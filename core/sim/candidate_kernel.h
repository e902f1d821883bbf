#pragma once

// Private to keyswarm_sim: one window step of plausibility's candidate lanes (paper §6, DESIGN §3.4)
// for World::Impl::evaluateBlock. A lane is one candidate path of one particle; a step is
// a = s r (F_i + detour) + a_key, semi-implicit Euler, and the path's roughness sum of |dv| / |v|:
// integrateTravel's expressions term for term, so the chosen candidate's first step is the real
// step bit for bit. Three forms of one lane update: forces fused in (the common force set), forces
// given (F_i computed once for lanes that share a state, or by the pass-based path), and the forces
// alone.

#include "sim/fused_kernel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ks::sim {

/// The SoA arrays of a run of candidate lanes: state (advanced), the candidate (r, detour), the
/// destination p and the roughness sum.
struct CandidateLanes
{
    float *x, *y, *z, *vx, *vy, *vz, *age;
    const float *r, *px, *py, *pz, *dx, *dy, *dz;
    float* rough;

    /// The lanes from `offset` on.
    CandidateLanes operator+(std::size_t offset) const
    {
        return {x + offset,  y + offset,  z + offset,  vx + offset, vy + offset, vz + offset, age + offset, r + offset,
                px + offset, py + offset, pz + offset, dx + offset, dy + offset, dz + offset, rough + offset};
    }
};

// One lane given its F_i (ax, ay, az).
[[gnu::always_inline]] inline void advanceCandidate(float& x, float& y, float& z, float& vx, float& vy, float& vz,
                                                    float& age, float& rough, float r, float px, float py, float pz,
                                                    float dx, float dy, float dz, float ax, float ay, float az,
                                                    float hf, const SlotParams& s)
{
    const float X = x, Y = y, Z = z;
    const float ox = vx, oy = vy, oz = vz;
    const float w = s.s * r;
    // The arrive-at-rest plan's velocity term only with that plan, as integrateTravel<..., Rest>.
    const bool rest = s.cv != 0.0f;
    const float kx0 = (px - X - s.nh * ox) * s.c2, ky0 = (py - Y - s.nh * oy) * s.c2, kz0 = (pz - Z - s.nh * oz) * s.c2;
    const float kx = rest ? kx0 + s.cv * ox : kx0;
    const float ky = rest ? ky0 + s.cv * oy : ky0;
    const float kz = rest ? kz0 + s.cv * oz : kz0;
    const float nx = ox + hf * (w * (ax + dx) + kx);
    const float ny = oy + hf * (w * (ay + dy) + ky);
    const float nz = oz + hf * (w * (az + dz) + kz);
    vx = nx;
    vy = ny;
    vz = nz;
    x = X + hf * nx;
    y = Y + hf * ny;
    z = Z + hf * nz;
    age += hf;
    const float speed2 = ox * ox + oy * oy + oz * oz;
    const float ex = nx - ox, ey = ny - oy, ez = nz - oz;
    const float ratio = std::sqrt((ex * ex + ey * ey + ez * ez) / std::max(speed2, 1e-6f));
    rough += speed2 >= 1e-6f ? ratio : 0.0f;
}

// Local restrict pointers (GCC ignores restrict on struct members when it vectorises).
#define KS_CANDIDATE_LANES(c)                                                                              \
    float* __restrict x = (c).x;                                                                           \
    float* __restrict y = (c).y;                                                                           \
    float* __restrict z = (c).z;                                                                           \
    float* __restrict vx = (c).vx;                                                                         \
    float* __restrict vy = (c).vy;                                                                         \
    float* __restrict vz = (c).vz;                                                                         \
    float* __restrict age = (c).age;                                                                       \
    float* __restrict rough = (c).rough;                                                                   \
    const float* __restrict r = (c).r;                                                                     \
    const float* __restrict px = (c).px;                                                                   \
    const float* __restrict py = (c).py;                                                                   \
    const float* __restrict pz = (c).pz;                                                                   \
    const float* __restrict dx = (c).dx;                                                                   \
    const float* __restrict dy = (c).dy;                                                                   \
    const float* __restrict dz = (c).dz

/// One step of n lanes with the fused force set computed per lane.
template <FusedDrag Drag, bool Turb, bool TurbFirst>
[[gnu::always_inline]] inline void stepCandidatesFused(const FusedForces& forces, const CandidateLanes& c,
                                                       std::size_t n, float hf, SlotParams s)
{
    KS_CANDIDATE_LANES(c);
    const FusedForces f = forces; // a local copy: the stores below cannot alias it
    for (std::size_t l = 0; l < n; ++l) {
        float ax, ay, az;
        fusedAcceleration<Drag, Turb, TurbFirst>(f, x[l], y[l], z[l], vx[l], vy[l], vz[l], ax, ay, az);
        advanceCandidate(x[l], y[l], z[l], vx[l], vy[l], vz[l], age[l], rough[l], r[l], px[l], py[l], pz[l], dx[l],
                         dy[l], dz[l], ax, ay, az, hf, s);
    }
}

/// The fused force set of n states into (ax, ay, az), for lanes that then share them.
template <FusedDrag Drag, bool Turb, bool TurbFirst>
[[gnu::always_inline]] inline void fusedAccelerations(const FusedForces& forces, const float* __restrict x,
                                                      const float* __restrict y, const float* __restrict z,
                                                      const float* __restrict vx, const float* __restrict vy,
                                                      const float* __restrict vz, float* __restrict ax,
                                                      float* __restrict ay, float* __restrict az, std::size_t n)
{
    const FusedForces f = forces;
    for (std::size_t l = 0; l < n; ++l)
        fusedAcceleration<Drag, Turb, TurbFirst>(f, x[l], y[l], z[l], vx[l], vy[l], vz[l], ax[l], ay[l], az[l]);
}

/// One step of n lanes whose F_i is given per lane.
[[gnu::always_inline]] inline void stepCandidatesWith(const float* __restrict ax, const float* __restrict ay,
                                                      const float* __restrict az, const CandidateLanes& c,
                                                      std::size_t n, float hf, SlotParams s)
{
    KS_CANDIDATE_LANES(c);
    for (std::size_t l = 0; l < n; ++l)
        advanceCandidate(x[l], y[l], z[l], vx[l], vy[l], vz[l], age[l], rough[l], r[l], px[l], py[l], pz[l], dx[l],
                         dy[l], dz[l], ax[l], ay[l], az[l], hf, s);
}

#undef KS_CANDIDATE_LANES

} // namespace ks::sim
