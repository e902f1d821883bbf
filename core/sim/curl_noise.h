#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ks::sim {

/// Animated 3D curl-noise turbulence as a spectral (random Fourier mode) field, the classic
/// "kinematic simulation" of turbulence (Kraichnan 1970; Fung et al. 1992):
///
///     u(x, t) = sum over octaves o, modes j of  A_o w_j cos(2 pi (k_j . x + phi_j + omega_j t))
///
/// with k_j random directions of length frequency * 2^o (turns per unit), w_j unit vectors
/// perpendicular to k_j, A_o = 2^-o. Each mode is the curl of the potential
/// sin(2 pi (k . x + phi)) (w x k) / (2 pi |k|^2), so the field is exactly divergence-free: it
/// swirls, never sinks or sources — what makes smoke look like smoke. Compared with curl of
/// lattice gradient noise it needs no hashing and no table look-ups, so the inner loop is plain
/// multiply-adds that the compiler vectorises (cos is a short polynomial after a hand-written
/// floor; GCC keeps a loop calling floorf scalar at -O3).
class CurlNoise
{
public:
    static constexpr int kModesPerOctave = 8;

    /// frequency > 0 (1/scene unit), octaves in [1, 8], speed (1/s) scales the animation.
    CurlNoise(double frequency, int octaves, double speed, std::uint64_t seed);

    /// Sets the time; call before accumulate() whenever t changes (not thread-safe).
    void setTime(double seconds);
    /// Sets the phase for an animated speed (issue 25): `evolution` is the integral of the speed
    /// over time (speed x seconds for a constant speed, where it equals setTime(seconds)), so
    /// keying the speed changes how fast the field evolves without ever making it jump.
    void setEvolution(double evolution);
    /// Changes the first octave's frequency (an animated frequency, issue 25): the wave vectors
    /// are rescaled; directions, phases and amplitudes stay.
    void setFrequency(double frequency);

    /// a += amplitude * u(x, t) for n particles, where the field has RMS magnitude ~1 per octave.
    /// mask (optional, 0 or 1 per particle) restricts the force to a region.
    void accumulate(const float* x, const float* y, const float* z, float* ax, float* ay, float* az,
                    std::size_t n, float amplitude, const float* mask) const;

    /// The field at one point in double precision (for tests).
    void evaluate(double x, double y, double z, double out[3]) const;
    /// The field at one point, written plainly with std::cos in float (the bench's reference).
    void evaluatePlain(float x, float y, float z, float out[3]) const;

    std::size_t modeCount() const { return m_kx.size(); }

    /// Mode j at the current time: wave vector (turns per unit), phase (turns), amplitude vector
    /// (for the bench's hand-written reference loop).
    struct Mode
    {
        float kx, ky, kz, phase, wx, wy, wz;
    };
    Mode mode(std::size_t j) const { return {m_kx[j], m_ky[j], m_kz[j], m_phase[j], m_wx[j], m_wy[j], m_wz[j]}; }

private:
    std::vector<float> m_kx, m_ky, m_kz;    // turns per scene unit
    std::vector<float> m_wx, m_wy, m_wz;    // direction * octave amplitude * normalisation
    std::vector<double> m_phase0, m_omega;  // turns, turns per second
    std::vector<double> m_omegaUnit;        // turns per unit of evolution (m_omega / speed)
    std::vector<double> m_dx, m_dy, m_dz;   // unit wave directions
    std::vector<double> m_octaveScale;      // 2^octave
    std::vector<float> m_phase;             // at the current time, in [0, 1)
};

/// cos(2 pi t), max error ~1e-6 for |t| < 2^22, finite for any finite t; vectorisable.
inline float cosTurns(float t)
{
    // Branch-free range reduction: adding and subtracting 1.5 * 2^23 rounds to the nearest integer
    // (the compiler may not fold it without -fassociative-math), so r = t - round(t) is in
    // [-0.5, 0.5] for |t| < 2^22. Beyond that t is integer-valued or coarser, r stays bounded and
    // the result finite. No libm floorf: GCC keeps a loop that calls it scalar.
    constexpr float kRound = 12582912.0f;
    const float r = t - ((t + kRound) - kRound);
    const float q = 4.0f * (0.25f - std::fabs(r)); // cos(2 pi r) = sin(pi/2 q), q in [-1, 1]
    const float q2 = q * q;
    // Degree-7 minimax fit of sin(pi/2 q) on [-1, 1] (max error 6e-7, below float noise here).
    return q * (1.5707910f + q2 * (-0.64589285f + q2 * (0.079434339f + q2 * -0.0043330919f)));
}

} // namespace ks::sim
