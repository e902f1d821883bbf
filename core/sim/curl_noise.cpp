#include "sim/curl_noise.h"

#include "base/rng.h"
#include "sim/simd_clones.h"


#include <cmath>
#include <numbers>

namespace ks::sim {

CurlNoise::CurlNoise(double frequency, int octaves, double speed, std::uint64_t seed)
{
    const double norm = std::sqrt(2.0 / kModesPerOctave); // each mode has RMS 1/sqrt(2)
    for (int o = 0; o < octaves; ++o) {
        const double f = frequency * std::ldexp(1.0, o);
        const double amp = norm * std::ldexp(1.0, -o);
        for (int j = 0; j < kModesPerOctave; ++j) {
            const std::uint64_t id = static_cast<std::uint64_t>(o * kModesPerOctave + j);
            auto u = [&](std::uint64_t c) { return uniformDouble(randomBits(seed, id, RandomPurpose::Turbulence, c)); };
            // Uniform direction on the sphere.
            const double cz = 2.0 * u(0) - 1.0;
            const double phi = 2.0 * std::numbers::pi * u(1);
            const double sz = std::sqrt(std::max(0.0, 1.0 - cz * cz));
            const double dx = sz * std::cos(phi), dy = sz * std::sin(phi), dz = cz;
            // A unit vector perpendicular to d: rotate a basis vector of the plane by a random angle.
            double ex = 0, ey = 0, ez = 0;
            {
                double px, py, pz; // any vector not parallel to d
                if (std::abs(dz) < 0.9) { px = 0; py = 0; pz = 1; } else { px = 1; py = 0; pz = 0; }
                double b1x = dy * pz - dz * py, b1y = dz * px - dx * pz, b1z = dx * py - dy * px;
                const double l1 = std::sqrt(b1x * b1x + b1y * b1y + b1z * b1z);
                b1x /= l1; b1y /= l1; b1z /= l1;
                const double b2x = dy * b1z - dz * b1y, b2y = dz * b1x - dx * b1z, b2z = dx * b1y - dy * b1x;
                const double a = 2.0 * std::numbers::pi * u(2);
                ex = std::cos(a) * b1x + std::sin(a) * b2x;
                ey = std::cos(a) * b1y + std::sin(a) * b2y;
                ez = std::cos(a) * b1z + std::sin(a) * b2z;
            }
            m_dx.push_back(dx);
            m_dy.push_back(dy);
            m_dz.push_back(dz);
            m_octaveScale.push_back(std::ldexp(1.0, o));
            m_kx.push_back(static_cast<float>(f * dx));
            m_ky.push_back(static_cast<float>(f * dy));
            m_kz.push_back(static_cast<float>(f * dz));
            m_wx.push_back(static_cast<float>(amp * ex));
            m_wy.push_back(static_cast<float>(amp * ey));
            m_wz.push_back(static_cast<float>(amp * ez));
            m_phase0.push_back(u(3));
            // Finer octaves evolve faster, as eddies do; +-50% per mode so the field never loops.
            m_omega.push_back(speed * std::ldexp(1.0, o) * (0.5 + u(4)) * (u(5) < 0.5 ? -1.0 : 1.0));
            m_omegaUnit.push_back(std::ldexp(1.0, o) * (0.5 + u(4)) * (u(5) < 0.5 ? -1.0 : 1.0));
        }
    }
    m_phase.resize(m_kx.size(), 0.0f);
    setTime(0.0);
}

void CurlNoise::setTime(double seconds)
{
    for (std::size_t j = 0; j < m_phase.size(); ++j) {
        const double p = m_phase0[j] + m_omega[j] * seconds;
        m_phase[j] = static_cast<float>(p - std::floor(p));
    }
}

void CurlNoise::setEvolution(double evolution)
{
    for (std::size_t j = 0; j < m_phase.size(); ++j) {
        const double p = m_phase0[j] + m_omegaUnit[j] * evolution;
        m_phase[j] = static_cast<float>(p - std::floor(p));
    }
}

void CurlNoise::setFrequency(double frequency)
{
    // The constructor's expression, so a frequency keyed to its plain value gives the same bits.
    for (std::size_t j = 0; j < m_kx.size(); ++j) {
        const double f = frequency * m_octaveScale[j];
        m_kx[j] = static_cast<float>(f * m_dx[j]);
        m_ky[j] = static_cast<float>(f * m_dy[j]);
        m_kz[j] = static_cast<float>(f * m_dz[j]);
    }
}

namespace {

// One octave (kModesPerOctave modes) for n particles. The particle loop is outside and the mode
// loop fully unrolled inside, so the three sums stay in registers and the loop is vectorised over
// particles (x, y, z are loaded once per octave instead of once per mode).
template <bool Masked>
[[gnu::always_inline]] inline void accumulateOctave(const float* __restrict kx, const float* __restrict ky, const float* __restrict kz,
                      const float* __restrict ph, const float* __restrict wx, const float* __restrict wy,
                      const float* __restrict wz, const float* __restrict x, const float* __restrict y,
                      const float* __restrict z, float* __restrict ax, float* __restrict ay, float* __restrict az,
                      std::size_t n, float amplitude, const float* __restrict mask)
{
    constexpr int M = CurlNoise::kModesPerOctave;
    float KX[M], KY[M], KZ[M], PH[M], WX[M], WY[M], WZ[M];
    for (int j = 0; j < M; ++j) {
        KX[j] = kx[j];
        KY[j] = ky[j];
        KZ[j] = kz[j];
        PH[j] = ph[j];
        WX[j] = amplitude * wx[j];
        WY[j] = amplitude * wy[j];
        WZ[j] = amplitude * wz[j];
    }
    for (std::size_t i = 0; i < n; ++i) {
        const float px = x[i], py = y[i], pz = z[i];
        float sx = 0.0f, sy = 0.0f, sz = 0.0f;
#pragma GCC unroll 16
        for (int j = 0; j < M; ++j) {
            const float c = cosTurns(KX[j] * px + KY[j] * py + KZ[j] * pz + PH[j]);
            sx += c * WX[j];
            sy += c * WY[j];
            sz += c * WZ[j];
        }
        if constexpr (Masked) {
            sx *= mask[i];
            sy *= mask[i];
            sz *= mask[i];
        }
        ax[i] += sx;
        ay[i] += sy;
        az[i] += sz;
    }
}

} // namespace

// Built per instruction set, picked at load time; bit-identical results (simd_clones.h).
KS_SIM_CLONES void CurlNoise::accumulate(const float* x, const float* y, const float* z, float* ax, float* ay, float* az,
                           std::size_t n, float amplitude, const float* mask) const
{
    constexpr std::size_t M = kModesPerOctave;
    for (std::size_t j = 0; j + M <= m_kx.size(); j += M) {
        if (mask)
            accumulateOctave<true>(&m_kx[j], &m_ky[j], &m_kz[j], &m_phase[j], &m_wx[j], &m_wy[j], &m_wz[j], x, y, z,
                                   ax, ay, az, n, amplitude, mask);
        else
            accumulateOctave<false>(&m_kx[j], &m_ky[j], &m_kz[j], &m_phase[j], &m_wx[j], &m_wy[j], &m_wz[j], x, y, z,
                                    ax, ay, az, n, amplitude, mask);
    }
}

void CurlNoise::evaluate(double x, double y, double z, double out[3]) const
{
    out[0] = out[1] = out[2] = 0.0;
    for (std::size_t j = 0; j < m_kx.size(); ++j) {
        const double c = std::cos(2.0 * std::numbers::pi
                                  * (double(m_kx[j]) * x + double(m_ky[j]) * y + double(m_kz[j]) * z + double(m_phase[j])));
        out[0] += c * m_wx[j];
        out[1] += c * m_wy[j];
        out[2] += c * m_wz[j];
    }
}

void CurlNoise::evaluatePlain(float x, float y, float z, float out[3]) const
{
    constexpr float kTwoPi = 6.28318530718f;
    out[0] = out[1] = out[2] = 0.0f;
    for (std::size_t j = 0; j < m_kx.size(); ++j) {
        const float c = std::cos(kTwoPi * (m_kx[j] * x + m_ky[j] * y + m_kz[j] * z + m_phase[j]));
        out[0] += c * m_wx[j];
        out[1] += c * m_wy[j];
        out[2] += c * m_wz[j];
    }
}

} // namespace ks::sim
