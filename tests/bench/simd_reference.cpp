#include "simd_reference.h"

#include "sim/curl_noise.h"
#include "sim/simd_clones.h"
#include "sim/weight.h"
#include "sim/world.h"

#include "base/rng.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ks::bench {

namespace {

constexpr int kModes = sim::CurlNoise::kModesPerOctave;

struct StepConstants
{
    float h, gx, gy, gz;          // step, constant acceleration
    float lin, quad, maxDrag;     // drag
    float s, nh, c2;              // keyframe: weight, N h, 2 / (h^2 N (N + 1))
    float kx[kModes], ky[kModes], kz[kModes], ph[kModes], wx[kModes], wy[kModes], wz[kModes];
};

// The engine's instruction-set clones (simd_clones.h), so both loops get the same vector width.
KS_SIM_CLONES void kernel(const StepConstants& k, std::size_t b, std::size_t e, float* __restrict x, float* __restrict y,
            float* __restrict z, float* __restrict vx, float* __restrict vy, float* __restrict vz,
            float* __restrict age, const float* __restrict r, const float* __restrict tx,
            const float* __restrict ty, const float* __restrict tz)
{
    for (std::size_t i = b; i < e; ++i) {
        const float px = x[i], py = y[i], pz = z[i], ux = vx[i], uy = vy[i], uz = vz[i];
        const float c = std::min(k.lin + k.quad * std::sqrt(ux * ux + uy * uy + uz * uz), k.maxDrag);
        float ax = k.gx - c * ux, ay = k.gy - c * uy, az = k.gz - c * uz;
        float sx = 0.0f, sy = 0.0f, sz = 0.0f;
#pragma GCC unroll 16
        for (int j = 0; j < kModes; ++j) {
            const float cs = sim::cosTurns(k.kx[j] * px + k.ky[j] * py + k.kz[j] * pz + k.ph[j]);
            sx += cs * k.wx[j];
            sy += cs * k.wy[j];
            sz += cs * k.wz[j];
        }
        ax += sx;
        ay += sy;
        az += sz;
        const float w = k.s * r[i];
        const float nx = ux + k.h * (w * ax + (tx[i] - px - k.nh * ux) * k.c2);
        const float ny = uy + k.h * (w * ay + (ty[i] - py - k.nh * uy) * k.c2);
        const float nz = uz + k.h * (w * az + (tz[i] - pz - k.nh * uz) * k.c2);
        vx[i] = nx;
        vy[i] = ny;
        vz[i] = nz;
        x[i] = px + k.h * nx;
        y[i] = py + k.h * ny;
        z[i] = pz + k.h * nz;
        age[i] += k.h;
    }
}

} // namespace

namespace {

sim::CurlNoise noiseOf(const sim::SceneDef& def)
{
    for (const auto& f : def.forces)
        if (f.kind == sim::ForceKind::Turbulence)
            return sim::CurlNoise(f.frequency, f.octaves, f.speed, sim::mix64(def.seed ^ sim::mix64(f.seed ^ f.id)));
    throw std::invalid_argument("SimdReference: needs exactly one one-octave turbulence");
}

} // namespace

SimdReference::SimdReference(const sim::SceneDef& def) : m_def(def), m_noise(noiseOf(def))
{
    const sim::World w(def);
    const auto& p = w.particles();
    m_x.assign(p.x().begin(), p.x().end());
    m_y.assign(p.y().begin(), p.y().end());
    m_z.assign(p.z().begin(), p.z().end());
    m_vx.assign(p.vx().begin(), p.vx().end());
    m_vy.assign(p.vy().begin(), p.vy().end());
    m_vz.assign(p.vz().begin(), p.vz().end());
    m_age = p.age;
    const auto& k = def.keyframes.at(0);
    const std::size_t n = p.size();
    m_r.resize(n);
    m_tx.resize(n);
    m_ty.resize(n);
    m_tz.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        m_r[i] = static_cast<float>(
            1.0 - (1.0 - k.rMin) * sim::uniformFloat(sim::randomBits(def.seed, p.id[i], sim::RandomPurpose::KeyframeScale, k.id)));
        m_tx[i] = static_cast<float>(k.target.points[i].x());
        m_ty[i] = static_cast<float>(k.target.points[i].y());
        m_tz[i] = static_cast<float>(k.target.points[i].z());
    }
}

void SimdReference::step(int threads)
{
    const double h = m_def.grid.stepSeconds();
    const auto& kf = m_def.keyframes[0];
    StepConstants k{};
    k.h = static_cast<float>(h);
    int turbulence = 0;
    for (const auto& f : m_def.forces) {
        switch (f.kind) {
        case sim::ForceKind::Gravity:
            k.gx += static_cast<float>(f.strength * f.direction.x());
            k.gy += static_cast<float>(f.strength * f.direction.y());
            k.gz += static_cast<float>(f.strength * f.direction.z());
            break;
        case sim::ForceKind::Drag:
            k.lin = static_cast<float>(f.strength * f.linear);
            k.quad = static_cast<float>(f.strength * f.quadratic);
            k.maxDrag = static_cast<float>(1.0 / h);
            break;
        case sim::ForceKind::Turbulence: {
            if (turbulence > 0 || f.octaves != 1)
                throw std::invalid_argument("SimdReference: needs exactly one one-octave turbulence");
            sim::CurlNoise& noise = m_noise;
            noise.setTime(static_cast<double>(m_step) * h);
            for (int j = 0; j < kModes; ++j) {
                const auto m = noise.mode(static_cast<std::size_t>(j));
                const auto a = static_cast<float>(f.strength);
                k.kx[j] = m.kx;
                k.ky[j] = m.ky;
                k.kz[j] = m.kz;
                k.ph[j] = m.phase;
                k.wx[j] = a * m.wx;
                k.wy[j] = a * m.wy;
                k.wz[j] = a * m.wz;
            }
            ++turbulence;
            break;
        }
        default:
            throw std::invalid_argument("SimdReference: only gravity, drag and turbulence");
        }
    }
    const double N = static_cast<double>(kf.arrival - m_step);
    k.s = static_cast<float>(sim::weightAt(kf.weight, double(m_step + 1 - kf.activation) / double(kf.arrival - kf.activation)));
    k.nh = static_cast<float>(N * h);
    k.c2 = static_cast<float>(2.0 / (h * h * N * (N + 1.0)));

    // One contiguous slice per thread on 64-byte boundaries, run by an OpenMP team: the issue's
    // "hand-vectorised SoA loop with OpenMP", whose threads stay up between steps (libgomp spins a
    // while before it sleeps), so a step costs no thread start-up.
    const std::size_t n = m_x.size();
    const int parts = std::max(1, threads);
    auto slice = [&](std::size_t t) {
        const auto p = static_cast<std::size_t>(parts);
        const std::size_t b = std::min(n, (n * t / p) & ~std::size_t(15));
        const std::size_t e = t + 1 == p ? n : std::min(n, (n * (t + 1) / p) & ~std::size_t(15));
        kernel(k, b, e, m_x.data(), m_y.data(), m_z.data(), m_vx.data(), m_vy.data(), m_vz.data(), m_age.data(),
               m_r.data(), m_tx.data(), m_ty.data(), m_tz.data());
    };
#pragma omp parallel for num_threads(parts) schedule(static, 1)
    for (int t = 0; t < parts; ++t)
        slice(static_cast<std::size_t>(t));
    ++m_step;
}

} // namespace ks::bench
