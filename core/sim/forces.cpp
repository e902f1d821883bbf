#include "sim/forces.h"

#include "sim/fused_kernel.h"

#include "sim/integrator.h"
#include "sim/region_def.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>

namespace ks::sim {

bool anyForceAnimated(const std::vector<ForceDef>& forces)
{
    return std::any_of(forces.begin(), forces.end(), [](const ForceDef& f) { return !f.animations.empty(); });
}

void forcesAtStep(const std::vector<ForceDef>& base, std::int64_t k, std::vector<ForceDef>& out)
{
    if (out.size() != base.size())
        out = base;
    const double t = static_cast<double>(k);
    for (std::size_t fi = 0; fi < base.size(); ++fi) {
        ForceDef& f = out[fi];
        for (const ForceAnimation& a : base[fi].animations) {
            const AnimationValue v = a.curve.evaluate(t);
            switch (a.param) {
            case ForceParam::Strength:
                f.strength = f.kind == ForceKind::Drag ? std::max(v[0], 0.0) : v[0];
                break;
            case ForceParam::Direction:
                f.direction = Vec3(v[0], v[1], v[2]);
                break;
            case ForceParam::Falloff:
                f.falloff = std::max(v[0], 1e-9);
                break;
            case ForceParam::Frequency:
                f.frequency = std::max(v[0], 0.0);
                break;
            case ForceParam::Speed:
                f.speed = v[0];
                break;
            case ForceParam::RegionCenter:
                f.region.center = Vec3(v[0], v[1], v[2]);
                break;
            case ForceParam::RegionRadius:
                f.region.radius = std::max(v[0], 0.0);
                break;
            case ForceParam::RegionHalfExtents:
                f.region.halfExtents = Vec3(std::max(v[0], 0.0), std::max(v[1], 0.0), std::max(v[2], 0.0));
                break;
            }
        }
    }
}

void setNoisesAtStep(const std::vector<ForceDef>& forces, std::int64_t k, double h, std::optional<CurlNoise>* noises)
{
    for (std::size_t fi = 0; fi < forces.size(); ++fi) {
        const ForceDef& f = forces[fi];
        if (f.kind != ForceKind::Turbulence || !noises[fi])
            continue;
        CurlNoise& noise = *noises[fi];
        bool speedAnimated = false;
        for (const ForceAnimation& a : f.animations) {
            if (a.param == ForceParam::Speed) {
                // Steps to seconds: the integral over steps times h is the integral over seconds.
                noise.setEvolution(h * a.curve.integral(0.0, static_cast<double>(k)));
                speedAnimated = true;
            } else if (a.param == ForceParam::Frequency) {
                noise.setFrequency(std::max(a.curve.evaluate1(static_cast<double>(k)), 0.0));
            }
        }
        if (!speedAnimated)
            noise.setTime(static_cast<double>(k) * h);
    }
}

void constantAcceleration(const std::vector<ForceDef>& forces, std::int64_t k, float out[3])
{
    double c[3] = {0.0, 0.0, 0.0};
    for (const ForceDef& f : forces) {
        if (!f.enabled || k < f.windowStart || k >= f.windowEnd)
            continue;
        if ((f.kind == ForceKind::Gravity || f.kind == ForceKind::Wind) && f.region.kind == RegionKind::Everywhere
            && !f.region.invert)
            for (int a = 0; a < 3; ++a)
                c[a] += f.strength * f.direction[a];
    }
    for (int a = 0; a < 3; ++a)
        out[a] = static_cast<float>(c[a]);
}

KS_SIM_CLONES void accumulateForces(const std::vector<ForceDef>& forces, double h, std::int64_t k,
                                    const std::optional<CurlNoise>* noises, const float* __restrict x,
                                    const float* __restrict y, const float* __restrict z, const float* __restrict vx,
                                    const float* __restrict vy, const float* __restrict vz,
                                    const float* __restrict age, std::size_t n, float* __restrict ax,
                                    float* __restrict ay, float* __restrict az)
{
    alignas(64) float mask[kChunk];
    alignas(64) static const auto kOnes = [] {
        std::array<float, kChunk> a;
        a.fill(1.0f);
        return a;
    }();
    for (std::size_t fi = 0; fi < forces.size(); ++fi) {
        const ForceDef& f = forces[fi];
        if (!f.enabled || k < f.windowStart || k >= f.windowEnd)
            continue;
        const bool regional = f.region.kind != RegionKind::Everywhere || f.region.invert;
        if ((f.kind == ForceKind::Gravity || f.kind == ForceKind::Wind) && !regional)
            continue; // folded into the constant acceleration
        // Region weight per particle (1 everywhere without a region): keeps every loop branch-free.
        const float* m = kOnes.data();
        if (regional) {
            for (std::size_t i = 0; i < n; ++i)
                mask[i] = contains(f.region, x[i], y[i], z[i]) ? 1.0f : 0.0f;
            m = mask;
        }
        const float s = static_cast<float>(f.strength);
        switch (f.kind) {
        case ForceKind::Gravity:
        case ForceKind::Wind: {
            const float gx = s * float(f.direction.x()), gy = s * float(f.direction.y()), gz = s * float(f.direction.z());
            for (std::size_t i = 0; i < n; ++i) {
                ax[i] += m[i] * gx;
                ay[i] += m[i] * gy;
                az[i] += m[i] * gz;
            }
            break;
        }
        case ForceKind::Drag: {
            // a = -(linear + quadratic |v - w|) (v - w), w the air velocity.
            const float lin = s * float(f.linear), quad = s * float(f.quadratic);
            const float wx = float(f.velocity.x()), wy = float(f.velocity.y()), wz = float(f.velocity.z());
            const float maxDrag = static_cast<float>(1.0 / h);
            for (std::size_t i = 0; i < n; ++i) {
                const float dx = vx[i] - wx, dy = vy[i] - wy, dz = vz[i] - wz;
                // Drag can stop a particle within a step but never reverse it: c h <= 1 keeps
                // strong quadratic drag at high speed stable (no blow-up to inf / NaN).
                const float c = std::min(lin + quad * std::sqrt(dx * dx + dy * dy + dz * dz), maxDrag) * m[i];
                ax[i] -= c * dx;
                ay[i] -= c * dy;
                az[i] -= c * dz;
            }
            break;
        }
        case ForceKind::Turbulence:
            noises[fi]->accumulate(x, y, z, ax, ay, az, n, s, regional ? m : nullptr);
            break;
        case ForceKind::Vortex: {
            // a = strength (n x d_perp) / (|d_perp|^2 + falloff^2): a swirl that fades with distance.
            const Vec3 axis = f.axis.normalized();
            const float nx = float(axis.x()), ny = float(axis.y()), nz = float(axis.z());
            const float cx = float(f.center.x()), cy = float(f.center.y()), cz = float(f.center.z());
            const float soft = float(f.falloff * f.falloff);
            for (std::size_t i = 0; i < n; ++i) {
                float dx = x[i] - cx, dy = y[i] - cy, dz = z[i] - cz;
                const float along = dx * nx + dy * ny + dz * nz;
                dx -= along * nx;
                dy -= along * ny;
                dz -= along * nz;
                const float c = s / (dx * dx + dy * dy + dz * dz + soft) * m[i];
                ax[i] += c * (ny * dz - nz * dy);
                ay[i] += c * (nz * dx - nx * dz);
                az[i] += c * (nx * dy - ny * dx);
            }
            break;
        }
        case ForceKind::Attractor: {
            // a = strength d / sqrt(|d|^2 + falloff^2): ~strength far away, 0 at the centre.
            const float cx = float(f.center.x()), cy = float(f.center.y()), cz = float(f.center.z());
            const float soft = float(f.falloff * f.falloff);
            for (std::size_t i = 0; i < n; ++i) {
                const float dx = cx - x[i], dy = cy - y[i], dz = cz - z[i];
                const float c = s / std::sqrt(dx * dx + dy * dy + dz * dz + soft) * m[i];
                ax[i] += c * dx;
                ay[i] += c * dy;
                az[i] += c * dz;
            }
            break;
        }
        case ForceKind::Buoyancy: {
            // a = strength dir / (1 + age / decay): lift that fades as the smoke cools.
            const float bx = s * float(f.direction.x()), by = s * float(f.direction.y()), bz = s * float(f.direction.z());
            const float inv = float(1.0 / f.decay);
            for (std::size_t i = 0; i < n; ++i) {
                const float c = m[i] / (1.0f + age[i] * inv);
                ax[i] += c * bx;
                ay[i] += c * by;
                az[i] += c * bz;
            }
            break;
        }
        }
    }
}

std::optional<FusedForces> fusedForcesOf(const std::vector<ForceDef>& forces, const std::vector<std::optional<CurlNoise>>& noise,
                                         std::int64_t k, double h, const float constAccel[3])
{
    // The same constants accumulateForces() derives, for the force set fused_kernel.h covers.
    FusedForces out;
    for (int a = 0; a < 3; ++a)
        out.g[a] = constAccel[a];
    for (std::size_t fi = 0; fi < forces.size(); ++fi) {
        const ForceDef& f = forces[fi];
        if (!f.enabled || k < f.windowStart || k >= f.windowEnd)
            continue;
        if (f.region.kind != RegionKind::Everywhere || f.region.invert)
            return std::nullopt;
        const float s = static_cast<float>(f.strength);
        switch (f.kind) {
        case ForceKind::Gravity:
        case ForceKind::Wind:
            break;
        case ForceKind::Drag:
            if (out.drag)
                return std::nullopt;
            out.drag = true;
            out.lin = s * float(f.linear);
            out.quad = s * float(f.quadratic);
            out.wx = float(f.velocity.x());
            out.wy = float(f.velocity.y());
            out.wz = float(f.velocity.z());
            out.dragStill = std::bit_cast<std::uint32_t>(out.wx) == 0 && std::bit_cast<std::uint32_t>(out.wy) == 0 &&
                            std::bit_cast<std::uint32_t>(out.wz) == 0;
            out.maxDrag = static_cast<float>(1.0 / h);
            break;
        case ForceKind::Turbulence: {
            if (out.turbulence || noise[fi]->modeCount() != FusedForces::kModes)
                return std::nullopt;
            out.turbulence = true;
            out.turbulenceFirst = !out.drag;
            for (int j = 0; j < FusedForces::kModes; ++j) {
                const CurlNoise::Mode m = noise[fi]->mode(static_cast<std::size_t>(j));
                out.kx[j] = m.kx;
                out.ky[j] = m.ky;
                out.kz[j] = m.kz;
                out.ph[j] = m.phase;
                out.ux[j] = s * m.wx;
                out.uy[j] = s * m.wy;
                out.uz[j] = s * m.wz;
            }
            break;
        }
        default:
            return std::nullopt;
        }
    }
    return out;
}

} // namespace ks::sim
