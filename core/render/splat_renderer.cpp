#include "render/splat_renderer.h"

#include "render/depth_sort.h"
#include "render/shutter_samples.h"
#include "render/srgb.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>
#include <thread>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace ks::render {

namespace {

/// Runs job(t) for t in [0, threads) on `threads` threads (the caller is thread 0).
template <typename Job>
void runOnThreads(int threads, const Job& job)
{
    if (threads <= 1) {
        job(0);
        return;
    }
    std::vector<std::thread> workers;
    workers.reserve(threads - 1);
    for (int t = 1; t < threads; ++t)
        workers.emplace_back([&job, t] { job(t); });
    job(0);
    for (std::thread& worker : workers)
        worker.join();
}

int resolveThreadCount(int requested)
{
    if (requested > 0)
        return requested;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw == 0 ? 1 : static_cast<int>(std::min(hw, 64u));
}

// The per-pixel kernels. The SSE2 and scalar paths perform the same IEEE operations in the same
// order (mul, add, sqrt, min, max are exactly rounded either way), so they give the same bits.

/// Sprite profile along one row (weights needs span rounded up to 4 entries):
/// d = |pixel centre - sprite centre|, t = clamp((extent - d) * invFade, 0, 1),
/// w = alpha * t^2 (3 - 2t). The half-pixel in extent and the +1 in the fade width keep at least
/// a one-pixel ramp, so even a hard disc (softness 0) is anti-aliased, its 50% contour at d = R.
void spriteWeights(float* weights, int x0, int span, float px, float dy2, float extent, float invFade, float alpha)
{
#if defined(__SSE2__)
    const __m128 vdy2 = _mm_set1_ps(dy2);
    const __m128 vext = _mm_set1_ps(extent);
    const __m128 vinv = _mm_set1_ps(invFade);
    const __m128 valpha = _mm_set1_ps(alpha);
    const __m128 zero = _mm_setzero_ps();
    const __m128 one = _mm_set1_ps(1.0f);
    const __m128 three = _mm_set1_ps(3.0f);
    const __m128 two = _mm_set1_ps(2.0f);
    const __m128 step = _mm_set1_ps(4.0f);
    const __m128 vpx = _mm_set1_ps(px);
    // Pixel centres x + 0.5 are exact in float, so dx for a pixel never depends on where the span
    // starts.
    __m128 centre = _mm_add_ps(_mm_set1_ps(static_cast<float>(x0) + 0.5f), _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f));
    for (int j = 0; j < span; j += 4) {
        const __m128 dx = _mm_sub_ps(centre, vpx);
        const __m128 d = _mm_sqrt_ps(_mm_add_ps(_mm_mul_ps(dx, dx), vdy2));
        __m128 t = _mm_mul_ps(_mm_sub_ps(vext, d), vinv);
        t = _mm_min_ps(_mm_max_ps(t, zero), one);
        const __m128 smooth = _mm_mul_ps(_mm_mul_ps(t, t), _mm_sub_ps(three, _mm_mul_ps(two, t)));
        _mm_storeu_ps(weights + j, _mm_mul_ps(smooth, valpha));
        centre = _mm_add_ps(centre, step);
    }
#else
    for (int j = 0; j < span; ++j) {
        const float dx = (static_cast<float>(x0 + j) + 0.5f) - px;
        const float d = std::sqrt(dx * dx + dy2);
        const float t = std::min(std::max((extent - d) * invFade, 0.0f), 1.0f);
        weights[j] = t * t * (3.0f - 2.0f * t) * alpha;
    }
#endif
}

/// Emissive smoke: colours add, coverage combines as 1 - prod(1 - w):
/// C += c w, A += w - w A (premultiplied).
void blendAdditive(float* pixel, const float* weights, int span, float r, float g, float b)
{
#if defined(__SSE2__)
    const __m128 colour = _mm_setr_ps(r, g, b, 1.0f);
    const __m128 alphaMask = _mm_setr_ps(0.0f, 0.0f, 0.0f, 1.0f);
    for (int j = 0; j < span; ++j, pixel += 4) {
        const __m128 w = _mm_set1_ps(weights[j]);
        const __m128 p = _mm_loadu_ps(pixel);
        // Colour lanes: p + (w c - w * 0) = p + c w exactly; alpha lane: p + (w - w p).
        const __m128 delta = _mm_sub_ps(_mm_mul_ps(w, colour), _mm_mul_ps(w, _mm_mul_ps(alphaMask, p)));
        _mm_storeu_ps(pixel, _mm_add_ps(p, delta));
    }
#else
    for (int j = 0; j < span; ++j, pixel += 4) {
        const float w = weights[j];
        pixel[0] += w * r - w * (0.0f * pixel[0]);
        pixel[1] += w * g - w * (0.0f * pixel[1]);
        pixel[2] += w * b - w * (0.0f * pixel[2]);
        pixel[3] += w - w * (1.0f * pixel[3]);
    }
#endif
}

/// Porter-Duff "over" of a premultiplied sprite onto what is already drawn: P += (c - P) w, with
/// c = (r, g, b, 1).
void blendOver(float* pixel, const float* weights, int span, float r, float g, float b)
{
#if defined(__SSE2__)
    const __m128 colour = _mm_setr_ps(r, g, b, 1.0f);
    for (int j = 0; j < span; ++j, pixel += 4) {
        const __m128 w = _mm_set1_ps(weights[j]);
        const __m128 p = _mm_loadu_ps(pixel);
        _mm_storeu_ps(pixel, _mm_add_ps(p, _mm_mul_ps(_mm_sub_ps(colour, p), w)));
    }
#else
    for (int j = 0; j < span; ++j, pixel += 4) {
        const float w = weights[j];
        pixel[0] += (r - pixel[0]) * w;
        pixel[1] += (g - pixel[1]) * w;
        pixel[2] += (b - pixel[2]) * w;
        pixel[3] += (1.0f - pixel[3]) * w;
    }
#endif
}

#if defined(__x86_64__) || defined(__i386__)
#define KEYSWARM_RENDER_AVX2 1
// The same operations 8 lanes (weights) or 2 pixels (blend) at a time, for CPUs with AVX2; picked
// at run time. No FMA (not in the target, and -ffp-contract=off): every lane rounds exactly as the
// SSE2 path, so the image does not depend on the CPU.
[[gnu::target("avx2")]] inline void spriteWeightsAvx2(float* weights, int x0, int span, float px, float dy2,
                                                      float extent, float invFade, float alpha)
{
    const __m256 vdy2 = _mm256_set1_ps(dy2);
    const __m256 vext = _mm256_set1_ps(extent);
    const __m256 vinv = _mm256_set1_ps(invFade);
    const __m256 valpha = _mm256_set1_ps(alpha);
    const __m256 zero = _mm256_setzero_ps();
    const __m256 one = _mm256_set1_ps(1.0f);
    const __m256 three = _mm256_set1_ps(3.0f);
    const __m256 two = _mm256_set1_ps(2.0f);
    const __m256 step = _mm256_set1_ps(8.0f);
    const __m256 vpx = _mm256_set1_ps(px);
    __m256 centre = _mm256_add_ps(_mm256_set1_ps(static_cast<float>(x0) + 0.5f),
                                  _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f));
    for (int j = 0; j < span; j += 8) {
        const __m256 dx = _mm256_sub_ps(centre, vpx);
        const __m256 d = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), vdy2));
        __m256 t = _mm256_mul_ps(_mm256_sub_ps(vext, d), vinv);
        t = _mm256_min_ps(_mm256_max_ps(t, zero), one);
        const __m256 smooth = _mm256_mul_ps(_mm256_mul_ps(t, t), _mm256_sub_ps(three, _mm256_mul_ps(two, t)));
        _mm256_storeu_ps(weights + j, _mm256_mul_ps(smooth, valpha));
        centre = _mm256_add_ps(centre, step);
    }
}

/// (w_j x4, w_j+1 x4) from two consecutive weights.
[[gnu::target("avx2")]] inline __m256 weightPair(const float* w)
{
    const __m128 pair = _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(w)));
    return _mm256_permutevar8x32_ps(_mm256_castps128_ps256(pair), _mm256_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1));
}

[[gnu::target("avx2")]] inline void blendAdditiveAvx2(float* pixel, const float* weights, int span, float r,
                                                      float g, float b)
{
    const __m256 colour = _mm256_setr_ps(r, g, b, 1.0f, r, g, b, 1.0f);
    const __m256 alphaMask = _mm256_setr_ps(0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    int j = 0;
    for (; j + 1 < span; j += 2, pixel += 8) {
        const __m256 w = weightPair(weights + j);
        const __m256 p = _mm256_loadu_ps(pixel);
        const __m256 delta = _mm256_sub_ps(_mm256_mul_ps(w, colour), _mm256_mul_ps(w, _mm256_mul_ps(alphaMask, p)));
        _mm256_storeu_ps(pixel, _mm256_add_ps(p, delta));
    }
    if (j < span)
        blendAdditive(pixel, weights + j, 1, r, g, b);
}

[[gnu::target("avx2")]] inline void blendOverAvx2(float* pixel, const float* weights, int span, float r, float g,
                                                  float b)
{
    const __m256 colour = _mm256_setr_ps(r, g, b, 1.0f, r, g, b, 1.0f);
    int j = 0;
    for (; j + 1 < span; j += 2, pixel += 8) {
        const __m256 w = weightPair(weights + j);
        const __m256 p = _mm256_loadu_ps(pixel);
        _mm256_storeu_ps(pixel, _mm256_add_ps(p, _mm256_mul_ps(_mm256_sub_ps(colour, p), w)));
    }
    if (j < span)
        blendOver(pixel, weights + j, 1, r, g, b);
}
#endif

std::atomic<bool> g_avx2Enabled{true};

bool avx2Usable()
{
#if defined(KEYSWARM_RENDER_AVX2)
    static const bool supported = __builtin_cpu_supports("avx2");
    return supported && g_avx2Enabled.load(std::memory_order_relaxed);
#else
    return false;
#endif
}

float clampUnit(float v)
{
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

/// A position, size and colour the renderer can draw.
bool finiteParticle(const ParticleView& p, std::size_t i)
{
    const float z = p.z ? p.z[i] : 0.0f;
    return std::isfinite(p.x[i]) && std::isfinite(p.y[i]) && std::isfinite(p.size[i]) && std::isfinite(z) &&
           std::isfinite(p.r[i]) && std::isfinite(p.g[i]) && std::isfinite(p.b[i]) && std::isfinite(p.a[i]);
}

} // namespace

static_assert(Camera::kMaxSide <= std::numeric_limits<std::int16_t>::max(), "a sprite's pixel box is 16-bit");

/// What every sprite of a frame shares.
struct SplatRenderer::SpriteParams
{
    SpriteParams(const Camera& c, const RenderSettings& r)
        : camera(c), sprite(r.sprite), sizeScale(static_cast<float>(c.pixelsPerUnit()) * r.sizeMultiplier), softness(r.softness),
          minRadius(r.minRadiusPx), exposure(r.exposure), width(c.width), height(c.height)
    {
        if (c.view3d)
            projector.emplace(*c.view3d, c.width, c.height);
        sizeMultiplier = r.sizeMultiplier;
    }
    const Camera& camera;
    const SpriteSettings& sprite;
    /// Volumetric look: the shaded colour of particle i at [3 i], replacing its colour.
    const float* radiance = nullptr;
    std::optional<Projector> projector; ///< set: a 3D camera projects, sizes scale by depth
    float sizeMultiplier = 1.0f;
    float sizeScale, softness, minRadius, exposure;
    double width, height;
};

/// Particle i as a sprite: false when it draws nothing (off frame, transparent, or with a
/// non-finite position, size or colour, which also sets `nonFinite`).
bool SplatRenderer::makeSprite(const ParticleView& p, std::size_t i, const SpriteParams& q, Sprite& s, bool& nonFinite)
{
    if (!finiteParticle(p, i)) {
        nonFinite = true;
        return false;
    }
    const float zi = p.z ? p.z[i] : 0.0f;
    return placeSprite(p, i, p.x[i], p.y[i], zi, clampUnit(p.a[i]), q, s);
}

bool SplatRenderer::projectSprite(const ParticleView& p, std::size_t i, float xi, float yi, float zi,
                                  const SpriteParams& q, double& cx, double& cy, float& radius)
{
    float sizeScale = q.sizeScale;
    if (q.projector) {
        double scale = 0.0;
        if (!q.projector->toPixel({xi, yi, zi}, &cx, &cy, &scale))
            return false; // behind the eye
        sizeScale = static_cast<float>(scale) * q.sizeMultiplier;
    } else {
        cx = q.camera.toPixelX(xi);
        cy = q.camera.toPixelY(yi);
    }
    if (!std::isfinite(cx) || !std::isfinite(cy))
        return false;
    radius = std::max(std::fabs(p.size[i]) * sizeScale, q.minRadius);
    return std::isfinite(radius);
}

bool SplatRenderer::placeSprite(const ParticleView& p, std::size_t i, float xi, float yi, float zi, float alpha,
                                const SpriteParams& q, Sprite& s)
{
    if (!(alpha > 0.0f))
        return false;
    double cx = 0.0;
    double cy = 0.0;
    float radius = 0.0f;
    if (!projectSprite(p, i, xi, yi, zi, q, cx, cy, radius))
        return false;
    return placeProjected(p, i, cx, cy, radius, alpha, q, s);
}

bool SplatRenderer::placeProjected(const ParticleView& p, std::size_t i, double cx, double cy, float radius,
                                   float alpha, const SpriteParams& q, Sprite& s)
{
    if (!(alpha > 0.0f))
        return false;
    // Profile constants for spriteWeights (the disc) or drawSpritesShaped.
    double extent = static_cast<double>(radius) + 0.5;
    float peak = alpha;
    if (q.sprite.kind == SpriteKind::Gaussian) {
        // The disc's light spread as a Gaussian; narrower than half a pixel it would fall between
        // pixel centres, so it is kept that wide at a lower peak (the same energy).
        double sigma = GaussianFootprint::sigmaForEnergy(GaussianFootprint::discEnergy(radius, q.softness));
        if (sigma < 0.5) {
            peak = static_cast<float>(alpha * (sigma * sigma / 0.25));
            sigma = 0.5;
        }
        extent = sigma * GaussianFootprint::kCutoffSigmas;
    } else if (q.sprite.kind == SpriteKind::Image) {
        // The picture's square spans the diameter; turned, its corners reach radius * sqrt(2), and
        // bilinear reads reach at most a pixel beyond (levelFor keeps texels under a pixel).
        extent = std::max(static_cast<double>(radius), 0.5) * std::numbers::sqrt2 + 1.5;
    }
    if (cx + extent < 0.0 || cx - extent > q.width || cy + extent < 0.0 || cy - extent > q.height)
        return false;
    s.px = static_cast<float>(cx);
    s.py = static_cast<float>(cy);
    s.extent = static_cast<float>(extent);
    s.rotB = 0.0f;
    if (q.sprite.kind == SpriteKind::Disc) {
        s.invFade = 1.0f / (q.softness * radius + 1.0f);
    } else if (q.sprite.kind == SpriteKind::Gaussian) {
        s.invFade = 1.0f / (s.extent * s.extent);
    } else {
        const double angle = q.sprite.angle(p.idAt(i));
        const double inv = 1.0 / std::max(static_cast<double>(radius), 0.5);
        s.invFade = static_cast<float>(std::cos(angle) * inv);
        s.rotB = static_cast<float>(std::sin(angle) * inv);
    }
    if (q.radiance) {
        s.r = q.radiance[i * 3] * q.exposure;
        s.g = q.radiance[i * 3 + 1] * q.exposure;
        s.b = q.radiance[i * 3 + 2] * q.exposure;
    } else {
        s.r = clampUnit(p.r[i]) * q.exposure;
        s.g = clampUnit(p.g[i]) * q.exposure;
        s.b = clampUnit(p.b[i]) * q.exposure;
    }
    s.a = peak;
    s.x0 = static_cast<std::int16_t>(std::max(std::floor(cx - extent), 0.0));
    s.x1 = static_cast<std::int16_t>(std::min(std::ceil(cx + extent), q.width - 1.0));
    s.y0 = static_cast<std::int16_t>(std::max(std::floor(cy - extent), 0.0));
    s.y1 = static_cast<std::int16_t>(std::min(std::ceil(cy + extent), q.height - 1.0));
    return s.x0 <= s.x1 && s.y0 <= s.y1;
}

SplatRenderer::SplatRenderer(RenderSettings settings) : m_settings(settings) {}

QImage SplatRenderer::render(const ParticleView& particles, const Camera& camera, QString* error,
                             const RenderStop& stop)
{
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return QImage();
    };
    if (QString problem = camera.validate(); !problem.isEmpty())
        return fail(problem);
    if (QString problem = m_settings.validate(); !problem.isEmpty())
        return fail(problem);
    if (!particles.complete())
        return fail(QStringLiteral("particles: x, y, size, r, g, b and a arrays are required"));
    if (particles.count > std::numeric_limits<std::uint32_t>::max() / 2)
        return fail(QStringLiteral("particles: %1 is too many to render").arg(particles.count));

    const QImage::Format format =
        m_settings.transparent() ? QImage::Format_RGBA8888 : QImage::Format_RGBX8888;
    // Reuse last frame's pixels when the caller has let go of them: a fresh 4 MB image per frame
    // costs a page fault per 4 KB in the kernel.
    if (m_image.size() != QSize(camera.width, camera.height) || m_image.format() != format ||
        !m_image.isDetached())
        m_image = QImage(camera.width, camera.height, format);
    QImage& image = m_image;
    if (image.isNull())
        return fail(QStringLiteral("render: cannot allocate a %1x%2 image").arg(camera.width).arg(camera.height));
    m_accum.resize(static_cast<std::size_t>(camera.width) * camera.height * 4);
    m_width = camera.width;
    m_height = camera.height;

    const int bandCount = (camera.height + kBandRows - 1) / kBandRows;
    const int threads = std::min(resolveThreadCount(m_settings.threads), bandCount);

    const auto stopped = [&] { return fail(QString::fromLatin1(RenderStop::message())); };
    if (stop.requested())
        return stopped();
    if (m_settings.shading == Shading::Volumetric &&
        !m_shader.shade(particles, camera, m_settings, resolveThreadCount(m_settings.threads), stop))
        return stopped();
    if (!binSprites(particles, camera, bandCount, threads, stop))
        return stopped();

    // Bands are claimed dynamically (a dense band may take longer than a sparse one); which thread
    // draws a band never changes what it contains.
    std::atomic<int> nextBand{0};
    image.bits(); // detach once, before threads write disjoint rows
    // Glow (look.glow) reads neighbouring bands: then every band is drawn before any is resolved.
    const bool glow = m_settings.glow.enabled();
    std::atomic<bool> bandsStopped{false};
    runOnThreads(threads, [&](int) {
        std::vector<float> weights(static_cast<std::size_t>(camera.width) + 8);
        for (int band = nextBand.fetch_add(1); band < bandCount; band = nextBand.fetch_add(1)) {
            if (bandsStopped.load(std::memory_order_relaxed) || stop.requested()) {
                bandsStopped.store(true, std::memory_order_relaxed);
                break;
            }
            if (!drawBand(band, camera, weights.data(), stop)) {
                bandsStopped.store(true, std::memory_order_relaxed);
                break;
            }
            if (!glow)
                resolveBand(band, camera, image);
        }
    });
    if (bandsStopped.load())
        return stopped();
    if (glow) {
        if (!m_glow.apply(m_accum.data(), camera.width, camera.height, m_settings.glow, threads, stop))
            return stopped();
        nextBand = 0;
        runOnThreads(threads, [&](int) {
            for (int band = nextBand.fetch_add(1); band < bandCount; band = nextBand.fetch_add(1))
                resolveBand(band, camera, image);
        });
    }
    return image;
}

bool SplatRenderer::binSprites(const ParticleView& p, const Camera& camera, int bandCount, int threads,
                               const RenderStop& stop)
{
    const std::size_t n = p.count;
    const bool alphaMode = drawsOver();

    // Alpha blending is order dependent: draw back to front (scene z points at the viewer of the 2D
    // camera; a 3D camera's depth is along its view direction), with the particle id as tie-break
    // so the order never depends on buffer layout.
    m_order.resize(n);
    if (alphaMode) {
        std::vector<DepthKey>& keys = m_depthKeys;
        keys.resize(n);
        std::optional<Projector> projector;
        if (camera.view3d)
            projector.emplace(*camera.view3d, camera.width, camera.height);
        for (std::size_t i = 0; i < n; ++i) {
            const float z = p.z ? p.z[i] : 0.0f;
            float key = std::isfinite(z) ? z : 0.0f;
            if (projector) { // nearer is drawn later: the key grows toward the eye
                key = static_cast<float>(-projector->depth({p.x[i], p.y[i], key}));
                key = std::isfinite(key) ? key : 0.0f; // non-finite particles are not drawn anyway
            }
            keys[i] = {key, p.idAt(i), static_cast<std::uint32_t>(i)};
        }
        if (stop.requested())
            return false;
        sortDepthKeys(keys, threads);
        for (std::size_t k = 0; k < n; ++k)
            m_order[k] = keys[k].index;
    } else {
        for (std::size_t k = 0; k < n; ++k)
            m_order[k] = static_cast<std::uint32_t>(k);
    }

    const ShutterSamples* shutter = p.shutter && p.shutter->count() > 0 ? p.shutter : nullptr;
    SpriteParams params{camera, m_settings};
    if (m_settings.shading == Shading::Volumetric)
        params.radiance = m_shader.radiance().data();
    const std::size_t bands = static_cast<std::size_t>(bandCount);
    const std::size_t slices = static_cast<std::size_t>(threads);

    // One pass over the particles in draw order, each thread over its own contiguous slice of it,
    // appending each sprite to its slice's run of every band it touches. A band draws the runs of
    // slice 0, 1, ... in turn: its sprites in draw order, whatever the number of threads. The runs
    // keep their capacity from frame to frame, and no array of unbinned sprites is kept (at 10M
    // particles that would be 400 MB).
    // Motion blur: particle i (finite) at the document's instants, projected once into
    // `instants`; its longest step on screen between two of them and its smallest sprite choose
    // how many pieces each step is cut into (ShutterSamples::piecesFor, before the budget).
    const int instantCount = shutter ? shutter->count() : 0;
    struct Instant
    {
        Eigen::Vector3d scene;
        double px = 0.0, py = 0.0; // on screen
        float radius = 0.0f;
        bool seen = false; // projectSprite's answer
    };
    const auto measure = [&](std::size_t i, std::vector<Instant>& instants) {
        double stepPx = 0.0;
        double radiusPx = std::numeric_limits<double>::infinity();
        for (int instant = 0; instant < instantCount; ++instant) {
            Instant& at = instants[static_cast<std::size_t>(instant)];
            at.scene = shutter->positionAt(p, i, instant);
            at.seen = projectSprite(p, i, static_cast<float>(at.scene.x()), static_cast<float>(at.scene.y()),
                                    static_cast<float>(at.scene.z()), params, at.px, at.py, at.radius);
            if (!at.seen)
                continue;
            radiusPx = std::min(radiusPx, static_cast<double>(at.radius));
            if (instant > 0 && instants[static_cast<std::size_t>(instant) - 1].seen) {
                const Instant& before = instants[static_cast<std::size_t>(instant) - 1];
                const double dx = at.px - before.px, dy = at.py - before.py;
                stepPx = std::max(stepPx, std::sqrt(dx * dx + dy * dy));
            }
        }
        return shutter->piecesFor(stepPx, radiusPx);
    };
    // More particles than could all take kMaxInstants: first estimate what they ask for, so a
    // frame with many fast ones stays within about the budget. The estimate takes the shutter's
    // ends only (its chord over count - 1 steps: exact for a still camera but for rounding), a
    // quarter of measure's work; it is an integer sum, the same for any slicing.
    double budgetScale = 1.0;
    if (shutter && instantCount > 1 &&
        static_cast<std::uint64_t>(n) * ShutterSamples::kMaxInstants > ShutterSamples::kInstantBudget) {
        std::vector<std::uint64_t> extra(slices, 0);
        runOnThreads(threads, [&](int t) {
            std::uint64_t sum = 0;
            // In index order (the sum does not care), which reads the arrays as streams.
            for (std::size_t i = n * t / slices, end = n * (t + 1) / slices; i < end; ++i) {
                if (!finiteParticle(p, i))
                    continue;
                const Eigen::Vector3d a = shutter->positionAt(p, i, 0);
                const Eigen::Vector3d b = shutter->positionAt(p, i, instantCount - 1);
                double ax = 0.0, ay = 0.0, bx = 0.0, by = 0.0;
                float ar = 0.0f, br = 0.0f;
                if (!projectSprite(p, i, static_cast<float>(a.x()), static_cast<float>(a.y()),
                                   static_cast<float>(a.z()), params, ax, ay, ar) ||
                    !projectSprite(p, i, static_cast<float>(b.x()), static_cast<float>(b.y()),
                                   static_cast<float>(b.z()), params, bx, by, br))
                    continue;
                const double chord = std::sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
                sum += static_cast<std::uint64_t>(
                    shutter->piecesFor(chord / static_cast<double>(instantCount - 1), std::min(ar, br)) - 1);
            }
            extra[static_cast<std::size_t>(t)] = sum;
        });
        budgetScale = shutter->budgetScale(n, std::accumulate(extra.begin(), extra.end(), std::uint64_t{0}));
    }

    m_sliceCount = threads;
    m_sliceBands.resize(slices * bands);
    std::vector<std::size_t> skipped(slices, 0);
    if (stop.requested())
        return false;
    std::atomic<bool> binningStopped{false};
    runOnThreads(threads, [&](int t) {
        std::vector<Sprite>* runs = m_sliceBands.data() + static_cast<std::size_t>(t) * bands;
        for (std::size_t band = 0; band < bands; ++band)
            runs[band].clear();
        std::size_t nonFiniteCount = 0;
        Sprite sprite;
        std::vector<Instant> instants(static_cast<std::size_t>(instantCount)); // one particle's
        const auto bin = [&] {
            for (int band = sprite.y0 / kBandRows; band <= sprite.y1 / kBandRows; ++band)
                runs[band].push_back(sprite);
        };
        // The slice in chunks of RenderStop::kParticlesPerPoint with a stop point between them: the
        // loop's `k < end` ends a chunk, and nextChunk() starts the next one or ends the slice.
        const std::size_t sliceEnd = n * (t + 1) / slices;
        const auto nextChunk = [&](std::size_t k, std::size_t& end) {
            if (k >= sliceEnd || binningStopped.load(std::memory_order_relaxed))
                return false;
            if (stop.requested()) {
                binningStopped.store(true, std::memory_order_relaxed);
                return false;
            }
            end = std::min(sliceEnd, k + RenderStop::kParticlesPerPoint);
            return true;
        };
        for (std::size_t k = n * t / slices, end = k; k < end || nextChunk(k, end); ++k) {
            const std::size_t i = m_order[k];
            if (!shutter) {
                bool nonFinite = false;
                if (makeSprite(p, i, params, sprite, nonFinite))
                    bin();
                nonFiniteCount += nonFinite;
                continue;
            }
            // Motion blur: the particle's instants, one after the other in its place of the order.
            // A particle that is not finite is skipped (and counted) once, not once per instant.
            if (!finiteParticle(p, i)) {
                ++nonFiniteCount;
                continue;
            }
            // The document's instants are drawn from measure's projections.
            const int pieces = ShutterSamples::scaledPieces(measure(i, instants), budgetScale);
            const int drawn = (instantCount - 1) * pieces + 1;
            // An equal share each (as ShutterSamples::weight() for the document's instants alone).
            const float alpha = clampUnit(clampUnit(p.a[i]) * (1.0f / static_cast<float>(drawn)));
            const auto draw = [&](const Instant& at) {
                if (at.seen && placeProjected(p, i, at.px, at.py, at.radius, alpha, params, sprite))
                    bin();
            };
            for (int instant = 0; instant + 1 < instantCount; ++instant) {
                const Instant& from = instants[static_cast<std::size_t>(instant)];
                draw(from);
                if (pieces == 1)
                    continue;
                const Eigen::Vector3d step =
                    instants[static_cast<std::size_t>(instant) + 1].scene - from.scene;
                for (int piece = 1; piece < pieces; ++piece) {
                    const Eigen::Vector3d at =
                        from.scene + step * (static_cast<double>(piece) / static_cast<double>(pieces));
                    if (placeSprite(p, i, static_cast<float>(at.x()), static_cast<float>(at.y()),
                                    static_cast<float>(at.z()), alpha, params, sprite))
                        bin();
                }
            }
            draw(instants[static_cast<std::size_t>(instantCount) - 1]);
        }
        skipped[static_cast<std::size_t>(t)] = nonFiniteCount;
    });
    m_skipped = std::accumulate(skipped.begin(), skipped.end(), std::size_t{0});
    return !binningStopped.load();
}

// The sprite loop, once per instruction set. It is written out twice rather than templated on the
// kernels: GCC only inlines AVX2 code into a function that is itself compiled for AVX2, so the
// loop that calls the AVX2 kernels must carry the target attribute. The two copies must stay
// identical but for the kernel names.

void SplatRenderer::drawSpritesBaseline(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width,
                                        float* weights)
{
    float* accum = m_accum.data();
    const bool additive = !drawsOver();
    for (const Sprite* e = begin; e != end; ++e) {
        const Sprite& s = *e;
        const int y0 = std::max<int>(s.y0, rowBegin);
        const int y1 = std::min<int>(s.y1, rowEnd - 1);
        const float extent2 = s.extent * s.extent;
        for (int y = y0; y <= y1; ++y) {
            const float dy = (static_cast<float>(y) + 0.5f) - s.py;
            const float dy2 = dy * dy;
            // Only pixel centres inside the disc d < extent get weight: |x + 0.5 - px| < half.
            // The 0.01 px margin covers rounding; a weight it could drop is below 1e-3.
            if (!(dy2 < extent2))
                continue;
            const float half = std::sqrt(extent2 - dy2) + 0.01f;
            const int xa = std::max<int>(s.x0, static_cast<int>(std::ceil(s.px - half - 0.5f)));
            const int xb = std::min<int>(s.x1, static_cast<int>(std::floor(s.px + half - 0.5f)));
            if (xa > xb)
                continue;
            const int span = xb - xa + 1;
            spriteWeights(weights, xa, span, s.px, dy2, s.extent, s.invFade, s.a);
            float* pixel = accum + (static_cast<std::size_t>(y) * width + xa) * 4;
            if (additive)
                blendAdditive(pixel, weights, span, s.r, s.g, s.b);
            else
                blendOver(pixel, weights, span, s.r, s.g, s.b);
        }
    }
}

#if defined(KEYSWARM_RENDER_AVX2)
[[gnu::target("avx2")]] void SplatRenderer::drawSpritesAvx2(const Sprite* begin, const Sprite* end, int rowBegin,
                                                            int rowEnd, int width, float* weights)
{
    float* accum = m_accum.data();
    const bool additive = !drawsOver();
    for (const Sprite* e = begin; e != end; ++e) {
        const Sprite& s = *e;
        const int y0 = std::max<int>(s.y0, rowBegin);
        const int y1 = std::min<int>(s.y1, rowEnd - 1);
        const float extent2 = s.extent * s.extent;
        for (int y = y0; y <= y1; ++y) {
            const float dy = (static_cast<float>(y) + 0.5f) - s.py;
            const float dy2 = dy * dy;
            if (!(dy2 < extent2))
                continue;
            const float half = std::sqrt(extent2 - dy2) + 0.01f;
            const int xa = std::max<int>(s.x0, static_cast<int>(std::ceil(s.px - half - 0.5f)));
            const int xb = std::min<int>(s.x1, static_cast<int>(std::floor(s.px + half - 0.5f)));
            if (xa > xb)
                continue;
            const int span = xb - xa + 1;
            spriteWeightsAvx2(weights, xa, span, s.px, dy2, s.extent, s.invFade, s.a);
            float* pixel = accum + (static_cast<std::size_t>(y) * width + xa) * 4;
            if (additive)
                blendAdditiveAvx2(pixel, weights, span, s.r, s.g, s.b);
            else
                blendOverAvx2(pixel, weights, span, s.r, s.g, s.b);
        }
    }
}
#else
void SplatRenderer::drawSpritesAvx2(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width,
                                    float* weights)
{
    drawSpritesBaseline(begin, end, rowBegin, rowEnd, width, weights);
}
#endif

namespace {

/// The dx for which k dx + c lies in [-limit, limit], intersected into [lo, hi].
void clipLinear(float k, float c, float limit, float& lo, float& hi)
{
    if (std::fabs(k) < 1e-12f) {
        if (std::fabs(c) > limit)
            hi = lo - 1.0f; // empty
        return;
    }
    float a = (-limit - c) / k;
    float b = (limit - c) / k;
    if (a > b)
        std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
}

} // namespace

// One loop for every instruction set: the weights are plain scalar code (the same bits anywhere),
// and the SSE2 blends give the AVX2 ones' bits.
void SplatRenderer::drawSpritesShaped(const Sprite* begin, const Sprite* end, int rowBegin, int rowEnd, int width,
                                      float* weights)
{
    float* accum = m_accum.data();
    const bool additive = !drawsOver();
    const SpriteSettings& sprite = m_settings.sprite;
    const GaussianFootprint& gaussian = GaussianFootprint::instance();
    const SpriteImage* image = sprite.image.get();
    const bool isImage = sprite.kind == SpriteKind::Image && image;
    for (const Sprite* e = begin; e != end; ++e) {
        const Sprite& s = *e;
        const int y0 = std::max<int>(s.y0, rowBegin);
        const int y1 = std::min<int>(s.y1, rowEnd - 1);
        const float extent2 = s.extent * s.extent;
        // Image: (u, v) = (a dx - b dy, b dx + a dy) maps a pixel's offset onto the picture's square
        // [-1, 1]^2; a texel's width beyond it still reads the bilinear edge.
        const float ra = s.invFade, rb = s.rotB;
        const int level = isImage ? image->levelFor(std::hypot(ra, rb)) : 0;
        const float limit = isImage ? 1.0f + 2.0f / static_cast<float>(image->side() >> level) : 0.0f;
        for (int y = y0; y <= y1; ++y) {
            const float dy = (static_cast<float>(y) + 0.5f) - s.py;
            const float dy2 = dy * dy;
            if (!(dy2 < extent2))
                continue;
            int xa, xb;
            if (isImage) {
                float lo = -s.extent, hi = s.extent;
                clipLinear(ra, -rb * dy, limit, lo, hi);
                clipLinear(rb, ra * dy, limit, lo, hi);
                if (!(lo <= hi))
                    continue;
                xa = std::max<int>(s.x0, static_cast<int>(std::ceil(s.px + lo - 0.5f)));
                xb = std::min<int>(s.x1, static_cast<int>(std::floor(s.px + hi - 0.5f)));
            } else {
                const float half = std::sqrt(extent2 - dy2) + 0.01f;
                xa = std::max<int>(s.x0, static_cast<int>(std::ceil(s.px - half - 0.5f)));
                xb = std::min<int>(s.x1, static_cast<int>(std::floor(s.px + half - 0.5f)));
            }
            if (xa > xb)
                continue;
            const int span = xb - xa + 1;
            if (isImage) {
                image->rowWeights(weights, xa, span, s.px, ra, rb, rb * dy, ra * dy, level, s.a);
            } else {
                for (int j = 0; j < span; ++j) {
                    const float dx = (static_cast<float>(xa + j) + 0.5f) - s.px;
                    weights[j] = s.a * gaussian.at((dx * dx + dy2) * s.invFade);
                }
            }
            float* pixel = accum + (static_cast<std::size_t>(y) * width + xa) * 4;
            if (additive)
                blendAdditive(pixel, weights, span, s.r, s.g, s.b);
            else
                blendOver(pixel, weights, span, s.r, s.g, s.b);
        }
    }
}

bool SplatRenderer::drawBand(int band, const Camera& camera, float* weights, const RenderStop& stop)
{
    const int width = camera.width;
    const int rowBegin = band * kBandRows;
    const int rowEnd = std::min(rowBegin + kBandRows, camera.height);
    std::fill(m_accum.data() + static_cast<std::size_t>(rowBegin) * width * 4,
              m_accum.data() + static_cast<std::size_t>(rowEnd) * width * 4, 0.0f);
    const std::size_t bands = m_sliceBands.size() / static_cast<std::size_t>(m_sliceCount);
    for (int t = 0; t < m_sliceCount; ++t) {
        const std::vector<Sprite>& run = m_sliceBands[static_cast<std::size_t>(t) * bands + band];
        // In runs of kSpritesPerStopPoint, one after the other (the same order, the same bits),
        // with a stop point between them: a dense band of big sprites is the longest wait.
        for (std::size_t first = 0; first < run.size(); first += kSpritesPerStopPoint) {
            if (first > 0 && stop.requested())
                return false;
            const Sprite* begin = run.data() + first;
            const Sprite* end = run.data() + std::min(run.size(), first + kSpritesPerStopPoint);
            if (m_settings.sprite.kind != SpriteKind::Disc)
                drawSpritesShaped(begin, end, rowBegin, rowEnd, width, weights);
            else if (avx2Usable())
                drawSpritesAvx2(begin, end, rowBegin, rowEnd, width, weights);
            else
                drawSpritesBaseline(begin, end, rowBegin, rowEnd, width, weights);
        }
    }
    return true;
}

void SplatRenderer::setAvx2Enabled(bool enabled)
{
    g_avx2Enabled.store(enabled, std::memory_order_relaxed);
}

const char* SplatRenderer::kernelName()
{
    return avx2Usable() ? "avx2" :
#if defined(__SSE2__)
                        "sse2";
#else
                        "scalar";
#endif
}

std::vector<float> SplatRenderer::linearFrame() const
{
    std::vector<float> out(m_accum.size());
    const float bgA = m_settings.background[3];
    const float bgR = m_settings.background[0] * bgA;
    const float bgG = m_settings.background[1] * bgA;
    const float bgB = m_settings.background[2] * bgA;
    const bool opaque = !m_settings.transparent();
    const std::size_t pixels = static_cast<std::size_t>(m_width) * m_height;
    // The expressions of resolveBand, term for term, so the EXR and the PNG show one composite.
    for (std::size_t i = 0; i < pixels; ++i) {
        const float* src = m_accum.data() + i * 4;
        float* dst = out.data() + i * 4;
        const float layerA = src[3] < 1.0f ? src[3] : 1.0f;
        const float keep = 1.0f - layerA;
        dst[0] = src[0] + bgR * keep;
        dst[1] = src[1] + bgG * keep;
        dst[2] = src[2] + bgB * keep;
        dst[3] = opaque ? 1.0f : layerA + bgA * keep;
    }
    return out;
}

void SplatRenderer::resolveBand(int band, const Camera& camera, QImage& image) const
{
    const int width = camera.width;
    const int rowBegin = band * kBandRows;
    const int rowEnd = std::min(rowBegin + kBandRows, camera.height);
    const std::uint8_t* lut = linearToSrgbTable();
    constexpr float kScale = kSrgbTableSize - 1;
    const float bgA = m_settings.background[3];
    const float bgR = m_settings.background[0] * bgA;
    const float bgG = m_settings.background[1] * bgA;
    const float bgB = m_settings.background[2] * bgA;
    const bool opaque = !m_settings.transparent();
    uchar* bits = image.bits();
    const qsizetype stride = image.bytesPerLine();

    auto encode = [lut, kScale](float v) {
        v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
        return lut[static_cast<int>(v * kScale + 0.5f)];
    };

    // The particle layer goes over the background: out = layer + background * (1 - layer alpha),
    // premultiplied. A transparent export composited over that background later looks the same.
    for (int y = rowBegin; y < rowEnd; ++y) {
        const float* src = m_accum.data() + static_cast<std::size_t>(y) * width * 4;
        uchar* dst = bits + y * stride;
        for (int x = 0; x < width; ++x, src += 4, dst += 4) {
            const float layerA = src[3] < 1.0f ? src[3] : 1.0f;
            const float keep = 1.0f - layerA;
            const float r = src[0] + bgR * keep;
            const float g = src[1] + bgG * keep;
            const float b = src[2] + bgB * keep;
            if (opaque) {
                dst[0] = encode(r);
                dst[1] = encode(g);
                dst[2] = encode(b);
                dst[3] = 255;
                continue;
            }
            const float a = layerA + bgA * keep;
            if (a <= 0.0f) {
                dst[0] = dst[1] = dst[2] = dst[3] = 0;
                continue;
            }
            const float inv = 1.0f / a;
            dst[0] = encode(r * inv);
            dst[1] = encode(g * inv);
            dst[2] = encode(b * inv);
            dst[3] = unitToByte(a);
        }
    }
}

} // namespace ks::render
