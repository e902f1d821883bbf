#include "render/sprite.h"

#include <QBuffer>
#include <QImage>
#include <QImageReader>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ks::render {

namespace {

int nextPowerOfTwo(int v)
{
    int p = 1;
    while (p < v)
        p *= 2;
    return p;
}

std::uint64_t splitMix64(std::uint64_t x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// Each level half the one before, every texel the mean of the four below it.
std::vector<std::vector<float>> mipChain(int side, std::vector<float> base)
{
    std::vector<std::vector<float>> levels;
    levels.push_back(std::move(base));
    for (int n = side / 2; n >= 1; n /= 2) {
        const std::vector<float>& up = levels.back();
        const int m = n * 2;
        std::vector<float> down(static_cast<std::size_t>(n) * n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const std::size_t a = static_cast<std::size_t>(2 * y) * m + 2 * x;
                down[static_cast<std::size_t>(y) * n + x] = 0.25f * ((up[a] + up[a + 1]) + (up[a + m] + up[a + m + 1]));
            }
        levels.push_back(std::move(down));
    }
    return levels;
}

/// Each level with a border of one zero texel around it ((n + 2)^2 values), so bilinear reads at
/// the edge need no bounds checks.
std::vector<std::vector<float>> padded(std::vector<std::vector<float>> levels, int side)
{
    for (std::vector<float>& level : levels) {
        const std::size_t n = static_cast<std::size_t>(side), stride = n + 2;
        std::vector<float> out(stride * stride, 0.0f);
        for (std::size_t y = 0; y < n; ++y)
            std::copy(level.begin() + static_cast<std::ptrdiff_t>(y * n), level.begin() + static_cast<std::ptrdiff_t>((y + 1) * n),
                      out.begin() + static_cast<std::ptrdiff_t>((y + 1) * stride + 1));
        level = std::move(out);
        side /= 2;
    }
    return levels;
}

} // namespace

std::shared_ptr<const SpriteImage> SpriteImage::decode(const QByteArray& bytes, QString* error)
{
    auto fail = [error](const QString& message) -> std::shared_ptr<const SpriteImage> {
        if (error)
            *error = message;
        return nullptr;
    };
    if (bytes.isEmpty())
        return fail(QStringLiteral("the image is empty"));
    if (bytes.size() > kMaxBytes)
        return fail(QStringLiteral("the image is %1 bytes, more than the limit of %2 MB").arg(bytes.size()).arg(kMaxBytes >> 20));
    QBuffer buffer;
    buffer.setData(bytes);
    buffer.open(QIODevice::ReadOnly);
    QImageReader reader(&buffer);
    const QSize size = reader.size();
    if (size.isValid() && (size.width() > kMaxSide || size.height() > kMaxSide))
        return fail(QStringLiteral("the image is %1x%2 pixels, more than %3 a side")
                        .arg(size.width())
                        .arg(size.height())
                        .arg(kMaxSide));
    QImage picture = reader.read();
    if (picture.isNull())
        return fail(QStringLiteral("cannot decode the image (%1)").arg(reader.errorString()));
    if (picture.width() > kMaxSide || picture.height() > kMaxSide)
        return fail(QStringLiteral("the image is %1x%2 pixels, more than %3 a side")
                        .arg(picture.width())
                        .arg(picture.height())
                        .arg(kMaxSide));
    const bool alpha = picture.hasAlphaChannel();
    picture = picture.convertToFormat(QImage::Format_RGBA8888);
    QImage coverage(picture.size(), QImage::Format_Grayscale8);
    for (int y = 0; y < picture.height(); ++y) {
        const uchar* src = picture.constScanLine(y);
        uchar* dst = coverage.scanLine(y);
        for (int x = 0; x < picture.width(); ++x, src += 4)
            dst[x] = alpha ? src[3]
                           : static_cast<uchar>(std::lround(0.2126 * src[0] + 0.7152 * src[1] + 0.0722 * src[2]));
    }
    // The longer side spans the sprite's square, on a power-of-two grid.
    const int longer = std::max(picture.width(), picture.height());
    const int side = std::min(nextPowerOfTwo(longer), kMaxTexture);
    if (longer != side)
        coverage = coverage.scaled(std::max(1, static_cast<int>(std::lround(double(picture.width()) * side / longer))),
                                   std::max(1, static_cast<int>(std::lround(double(picture.height()) * side / longer))),
                                   Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    std::vector<float> base(static_cast<std::size_t>(side) * side, 0.0f);
    const int ox = (side - coverage.width()) / 2;
    const int oy = (side - coverage.height()) / 2;
    for (int y = 0; y < coverage.height(); ++y) {
        const uchar* row = coverage.constScanLine(y);
        for (int x = 0; x < coverage.width(); ++x)
            base[static_cast<std::size_t>(y + oy) * side + (x + ox)] = static_cast<float>(row[x]) / 255.0f;
    }
    auto out = std::make_shared<SpriteImage>();
    out->m_bytes = bytes;
    out->m_side = side;
    out->m_levels = padded(mipChain(side, std::move(base)), side);
    return out;
}

std::shared_ptr<const SpriteImage> SpriteImage::fromCoverage(int side, std::vector<float> coverage)
{
    if (side < 1 || side != nextPowerOfTwo(side) || coverage.size() != static_cast<std::size_t>(side) * side)
        return nullptr;
    auto out = std::make_shared<SpriteImage>();
    out->m_side = side;
    out->m_levels = padded(mipChain(side, std::move(coverage)), side);
    return out;
}

int SpriteImage::levelFor(float invRadius) const
{
    const float texelsPerPixel = static_cast<float>(m_side) * invRadius * 0.5f;
    if (!(texelsPerPixel >= 2.0f))
        return 0;
    const int level = std::isfinite(texelsPerPixel) ? std::ilogb(texelsPerPixel) : levels() - 1;
    return std::min(level, levels() - 1);
}

void SpriteImage::rowWeights(float* weights, int x0, int span, float px, float a, float b, float bdy, float ady,
                             int level, float alpha) const
{
    for (int j = 0; j < span; ++j) {
        const float dx = (static_cast<float>(x0 + j) + 0.5f) - px;
        weights[j] = alpha * sample(level, a * dx - bdy, b * dx + ady);
    }
}

float SpriteImage::sample(int level, float u, float v) const
{
    const int n = m_side >> level;
    const float* texels = m_levels[static_cast<std::size_t>(level)].data();
    const float tx = (u + 1.0f) * 0.5f * static_cast<float>(n) - 0.5f;
    const float ty = (v + 1.0f) * 0.5f * static_cast<float>(n) - 0.5f;
    if (!(tx > -1.0f && ty > -1.0f && tx < static_cast<float>(n) && ty < static_cast<float>(n)))
        return 0.0f;
    const float fx0 = std::floor(tx);
    const float fy0 = std::floor(ty);
    const float fx = tx - fx0;
    const float fy = ty - fy0;
    // Levels carry a one-texel border of zeros (padded()): x0, y0 in [-1, n - 1] read no check.
    const std::size_t stride = static_cast<std::size_t>(n) + 2;
    const float* t = texels + (static_cast<std::size_t>(static_cast<int>(fy0) + 1) * stride +
                               static_cast<std::size_t>(static_cast<int>(fx0) + 1));
    const float top = t[0] + fx * (t[1] - t[0]);
    const float bottom = t[stride] + fx * (t[stride + 1] - t[stride]);
    return top + fy * (bottom - top);
}

double SpriteSettings::angle(std::uint32_t id) const
{
    const std::uint64_t h = splitMix64(seed * 0xD1342543DE82EF95ull ^ (static_cast<std::uint64_t>(id) + 1));
    const double u = static_cast<double>(h >> 11) * 0x1.0p-53; // [0, 1)
    const double degrees = (2.0 * u - 1.0) * static_cast<double>(rotationJitter) + static_cast<double>(spin) * time;
    return degrees * (std::numbers::pi / 180.0);
}

bool SpriteSettings::operator==(const SpriteSettings& o) const
{
    const QByteArray none;
    return kind == o.kind && rotationJitter == o.rotationJitter && spin == o.spin && seed == o.seed &&
           time == o.time && (image ? image->bytes() : none) == (o.image ? o.image->bytes() : none);
}

QString SpriteSettings::validate() const
{
    if (!(rotationJitter >= 0.0f && rotationJitter <= 180.0f))
        return QStringLiteral("render.sprite.rotationJitter: must lie in [0, 180]");
    if (!std::isfinite(spin) || std::fabs(spin) > 1e5f)
        return QStringLiteral("render.sprite.spin: must lie in [-100000, 100000]");
    if (!std::isfinite(time))
        return QStringLiteral("render.sprite.time: must be finite");
    if (kind == SpriteKind::Image && !image)
        return QStringLiteral("render.sprite.file: an image sprite needs a picture");
    return {};
}

GaussianFootprint::GaussianFootprint() : m_table(kTableSize + 2, 0.0f)
{
    const double k2 = kCutoffSigmas * kCutoffSigmas;
    const double c = std::exp(-0.5 * k2);
    for (int i = 0; i < kTableSize; ++i) {
        const double q = static_cast<double>(i) / kTableSize;
        m_table[static_cast<std::size_t>(i)] = static_cast<float>((std::exp(-0.5 * k2 * q) - c) / (1.0 - c));
    }
}

const GaussianFootprint& GaussianFootprint::instance()
{
    static const GaussianFootprint table;
    return table;
}

double GaussianFootprint::unitEnergy()
{
    const double k2 = kCutoffSigmas * kCutoffSigmas;
    const double c = std::exp(-0.5 * k2);
    return std::numbers::pi * (2.0 * (1.0 - c) - c * k2) / (1.0 - c);
}

double GaussianFootprint::sigmaForEnergy(double energy)
{
    return std::sqrt(std::max(energy, 0.0) / unitEnergy());
}

double GaussianFootprint::discEnergy(double radiusPx, double softness)
{
    const double e = radiusPx + 0.5;           // weight 0 from here out
    const double f = softness * radiusPx + 1.0; // the fade's width
    const double pi = std::numbers::pi;
    if (e >= f) {
        const double a = e - f; // weight 1 inside
        return pi * a * a + 2.0 * pi * f * (e / 2.0 - 7.0 * f / 20.0);
    }
    const double t = e / f; // the fade is cut at the centre
    const double t3 = t * t * t, t4 = t3 * t, t5 = t4 * t;
    return 2.0 * pi * f * (e * (t3 - t4 / 2.0) - f * (3.0 * t4 / 4.0 - 2.0 * t5 / 5.0));
}

} // namespace ks::render
