#pragma once

#include "render/camera.h"
#include "render/depth_sort.h"
#include "render/glow.h"
#include "render/particle_view.h"
#include "render/render_settings.h"
#include "render/render_stop.h"
#include "render/volumetric_shading.h"

#include <QImage>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ks::render {

/// CPU renderer for export, tests and headless use: every particle is a sprite (the soft,
/// anti-aliased round disc by default; a Gaussian or a picture, render/sprite.h) accumulated into a premultiplied linear float buffer, which is composited over the
/// background and encoded to 8-bit sRGB.
///
/// The frame is cut into bands of rows; particles are binned to the bands they touch, in draw
/// order, and each band is accumulated by one thread. Every pixel therefore sees its particles in
/// the same order whatever the thread count, so images are bit-identical for 1 or N threads.
/// A view with a shutter (MotionBlur::expand) draws each particle once per instant, the instants
/// one after the other in the particle's place of the order, all with the particle's shading; a
/// particle that moves fast on screen gets more instants between the document's, so that its
/// streak is continuous (ShutterSamples::instantsFor).
/// Keep one renderer per export: it reuses its buffers from frame to frame.
class SplatRenderer
{
public:
    /// Rows per band: small enough that a band's float rows stay in L2 cache, large enough that
    /// few sprites straddle two bands.
    static constexpr int kBandRows = 16;

    explicit SplatRenderer(RenderSettings settings = {});

    const RenderSettings& settings() const { return m_settings; }
    void setSettings(const RenderSettings& settings) { m_settings = settings; }

    /// Renders one frame: Format_RGBX8888 on an opaque background, else Format_RGBA8888 with
    /// straight (non-premultiplied) alpha, ready for PNG. On a bad camera, settings or view it
    /// returns a null image and a message in *error. Once `stop` is requested (asked between the
    /// passes, every RenderStop::kParticlesPerPoint particles of a binning thread, before each
    /// band and every kSpritesPerStopPoint sprites of it, between glow runs) it returns a null image and RenderStop::message(); the buffers are then unfinished.
    QImage render(const ParticleView& particles, const Camera& camera, QString* error = nullptr,
                  const RenderStop& stop = {});

    /// The last frame's particle layer before the background: premultiplied linear RGBA floats,
    /// row-major, width * height * 4 values.
    const std::vector<float>& accumulation() const { return m_accum; }
    /// The last frame composited over the background, before the sRGB curve and the 8 bits:
    /// premultiplied linear RGBA floats, row-major from the top row, width * height * 4 values.
    /// `layer + background * (1 - layer alpha)`, the values render() encodes, but unclamped
    /// (additive smoke may exceed 1) and alpha exactly 1 on an opaque background. What an EXR
    /// frame holds.
    std::vector<float> linearFrame() const;
    /// Particles the last frame skipped because a position, size or colour was not finite.
    std::size_t skippedCount() const { return m_skipped; }

    /// The SIMD path in use: "avx2" (chosen at run time when the CPU has it), "sse2" or "scalar".
    /// Every path gives the same bits.
    static const char* kernelName();
    /// Allows (default) or forbids the AVX2 path, process-wide; for tests and benchmarks.
    static void setAvx2Enabled(bool enabled);

private:
    /// Alpha blending or the volumetric look: sprites drawn back to front with "over".
    bool drawsOver() const
    {
        return m_settings.blend == BlendMode::Alpha || m_settings.shading == Shading::Volumetric;
    }
    struct Sprite;
    struct SpriteParams;
    /// Builds the frame's sprites straight into their bands (m_sliceBands).
    /// False when `stop` was requested.
    bool binSprites(const ParticleView& particles, const Camera& camera, int bandCount, int threads,
                    const RenderStop& stop);
    static bool makeSprite(const ParticleView& p, std::size_t i, const SpriteParams& params, Sprite& s,
                           bool& nonFinite);
    /// Where particle i (finite) at (x, y, z) lands on screen, and its sprite's radius in pixels:
    /// false when it cannot be drawn (behind the eye, not finite).
    static bool projectSprite(const ParticleView& p, std::size_t i, float x, float y, float z,
                              const SpriteParams& params, double& cx, double& cy, float& radius);
    /// Particle i (finite) drawn at (x, y, z) with opacity `alpha` in [0, 1]: false when off frame.
    /// placeProjected: the same from projectSprite's answer.
    static bool placeSprite(const ParticleView& p, std::size_t i, float x, float y, float z, float alpha,
                            const SpriteParams& params, Sprite& s);
    static bool placeProjected(const ParticleView& p, std::size_t i, double cx, double cy, float radius,
                               float alpha, const SpriteParams& params, Sprite& s);
    /// False when `stop` was requested (asked every kSpritesPerStopPoint sprites of the band).
    bool drawBand(int band, const Camera& camera, float* weights, const RenderStop& stop);
    static constexpr std::size_t kSpritesPerStopPoint = 4096;
    void drawSpritesBaseline(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width,
                             float* weights);
    void drawSpritesAvx2(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width, float* weights);
    /// The Gaussian and image footprints (render/sprite.h); the disc keeps its own loops above.
    void drawSpritesShaped(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width,
                           float* weights);
    void resolveBand(int band, const Camera& camera, QImage& image) const;

    RenderSettings m_settings;
    QImage m_image;
    std::vector<float> m_accum;
    int m_width = 0; // of the last frame
    int m_height = 0;

    // A sprite as drawBand reads it: one 44-byte record, because bands visit sprites in a scattered
    // order and separate arrays would cost a cache miss per field. The pixel box fits 16 bits
    // (frames are at most Camera::kMaxSide = 16384 pixels a side).
    struct Sprite
    {
        float px, py;     // centre in pixels
        float extent;     // no pixel centre farther than this is touched: disc radius + 0.5
        // Disc: 1 / (softness * radius + 1). Gaussian: 1 / extent^2 (the table's scale). Image:
        // cos(angle) / radius, with rotB = sin(angle) / radius (pixel offset to the picture's square).
        float invFade;
        float rotB;
        float r, g, b, a; // colour times exposure, opacity (Gaussian: its peak)
        std::int16_t x0, x1, y0, y1; // clipped pixel box, inclusive
    };
    std::vector<std::uint32_t> m_order; // draw order: index order (additive) or back to front (alpha)
    // Copies of the sprites grouped by band, in draw order within each band: a band then reads
    // its sprites as linear streams instead of missing the cache on every scattered record.
    // Run [t * bands + band] holds slice t's sprites of that band (the slices cut the draw order
    // into m_sliceCount contiguous parts, one a binning thread).
    std::vector<std::vector<Sprite>> m_sliceBands;
    int m_sliceCount = 1;
    std::size_t m_skipped = 0;
    Glow m_glow; // look.glow, on the particle layer before the background and the sRGB curve
    VolumetricShader m_shader; // the volumetric look's per-particle radiance
    std::vector<DepthKey> m_depthKeys; // back-to-front order, kept from frame to frame
};

} // namespace ks::render
