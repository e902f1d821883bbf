#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace ks::render {

/// What each particle is drawn as (settings.look.sprite.kind). Disc: the soft anti-aliased round
/// sprite of the look's softness (the default, the renderer's original footprint). Gaussian: a
/// radial Gaussian with the disc's energy (the same particle gives the same total light, spread
/// wider and softer). Image: the coverage of a picture (a PNG's alpha) on the square the
/// particle's diameter spans, turned by the particle's rotation.
enum class SpriteKind { Disc, Gaussian, Image };

/// A sprite picture ready to draw: its coverage (the PNG's alpha; the luminance of a picture
/// without alpha) centred on a square power-of-two grid, with its box-filtered mip levels, so a
/// small particle reads an average of the picture instead of a few aliased texels. Immutable;
/// shared between copies of the look.
class SpriteImage
{
public:
    static constexpr int kMaxSide = 4096;          ///< pictures larger than this are refused
    static constexpr qsizetype kMaxBytes = 16 << 20; ///< files larger than this are refused
    static constexpr int kMaxTexture = 512;        ///< the level-0 grid is at most this many texels a side

    /// The picture in `bytes` (PNG, or any format Qt reads); null and a reason in *error when it
    /// cannot be decoded or is too large.
    static std::shared_ptr<const SpriteImage> decode(const QByteArray& bytes, QString* error);
    /// A sprite of `side` x `side` coverage values (row-major from the top, side a power of two),
    /// for tests.
    static std::shared_ptr<const SpriteImage> fromCoverage(int side, std::vector<float> coverage);

    /// The file's bytes (what the export manifest carries for `render --from-cache`).
    const QByteArray& bytes() const { return m_bytes; }
    int side() const { return m_side; }
    int levels() const { return static_cast<int>(m_levels.size()); }

    /// The level whose texels are at most a pixel for a sprite `radiusPx` in radius, from
    /// 1 / radius: floor(log2(side / (2 radius))), clamped to the levels there are.
    int levelFor(float invRadius) const;
    /// Bilinear coverage at level `level` at (u, v), the sprite's square being [-1, 1]^2 (u to the
    /// right, v down); 0 outside.
    float sample(int level, float u, float v) const;
    /// One row of a sprite's weights: weights[j] = alpha * sample(level, u, v) for the pixel
    /// centre x = x0 + j + 0.5, dx = x - px, (u, v) = (a dx - bdy, b dx + ady).
    void rowWeights(float* weights, int x0, int span, float px, float a, float b, float bdy, float ady, int level,
                    float alpha) const;

private:
    QByteArray m_bytes;
    int m_side = 0;
    std::vector<std::vector<float>> m_levels; // level k: (side >> k)^2 values in a border of zeros
};

/// The sprite part of the look.
struct SpriteSettings
{
    SpriteKind kind = SpriteKind::Disc;
    /// Image: the decoded picture (null for the other kinds).
    std::shared_ptr<const SpriteImage> image;
    /// Each particle is turned by a random angle in [-rotationJitter, rotationJitter] degrees, from its
    /// id and the seed alone (0..180; 180 turns every particle any way).
    float rotationJitter = 0.0f;
    /// Degrees per second every particle turns by (counter-clockwise on screen when positive).
    float spin = 0.0f;
    std::uint64_t seed = 0; ///< the document's seed
    /// Seconds of the frame being drawn (frame / fps): what spin turns by. Set per frame.
    double time = 0.0;

    /// Image sprites turn; discs and Gaussians are round.
    bool rotates() const { return kind == SpriteKind::Image; }
    /// Particle `id`'s angle in radians at `time`, counter-clockwise on screen.
    double angle(std::uint32_t id) const;
    bool operator==(const SpriteSettings& o) const;
    /// Empty when usable, else "render.sprite.<field>: reason".
    QString validate() const;
};

/// The Gaussian footprint: w(d) = peak (exp(-d^2 / 2 sigma^2) - c) / (1 - c) up to the cut-off
/// radius K sigma where it reaches 0 (c = exp(-K^2 / 2)), read from a table of d^2 / cut-off^2 so
/// the hot loop takes neither a square root nor an exponential.
class GaussianFootprint
{
public:
    static constexpr double kCutoffSigmas = 2.5;
    static constexpr int kTableSize = 1024;

    /// The one table (built once, thread-safe).
    static const GaussianFootprint& instance();

    /// The disc's energy (integral of its weights over the plane, peak 1) for a radius in pixels and
    /// the look's softness: the renderer's profile smoothstep((radius + 0.5 - d) / (softness radius
    /// + 1)), integrated exactly.
    static double discEnergy(double radiusPx, double softness);
    /// Sigma in pixels of the Gaussian with `energy` at peak 1.
    static double sigmaForEnergy(double energy);
    /// The footprint's integral at peak 1 and sigma 1 (times sigma^2 for other sigmas).
    static double unitEnergy();

    /// Weight at q = d^2 / cutoff^2 (0 for q >= 1), peak 1.
    float at(float q) const
    {
        if (!(q < 1.0f))
            return 0.0f;
        const float x = q * static_cast<float>(kTableSize);
        const int i = static_cast<int>(x);
        const float f = x - static_cast<float>(i);
        return m_table[static_cast<std::size_t>(i)] + f * (m_table[static_cast<std::size_t>(i) + 1] - m_table[static_cast<std::size_t>(i)]);
    }

private:
    GaussianFootprint();
    std::vector<float> m_table; // kTableSize + 1 entries, the last 0
};

} // namespace ks::render
