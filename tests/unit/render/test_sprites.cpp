// Issue 24: the sprite footprints (render/sprite.h) drawn by the splat renderer: the Gaussian keeps
// the disc's energy, an image sprite turns with its particle's rotation, every thread count draws
// the same bits, and pictures that cannot be used are refused.
#include "render/splat_renderer.h"
#include "render/sprite.h"

#include <QBuffer>
#include <QImage>
#include <QTest>

#include <cmath>
#include <random>
#include <vector>

using namespace ks::render;

namespace {

struct Particles
{
    std::vector<float> x, y, z, r, g, b, a, size;
    std::vector<std::uint32_t> id;
    void add(float px, float py, float radius, float alpha, std::uint32_t pid)
    {
        x.push_back(px);
        y.push_back(py);
        z.push_back(0.0f);
        r.push_back(1.0f);
        g.push_back(0.8f);
        b.push_back(0.6f);
        a.push_back(alpha);
        size.push_back(radius);
        id.push_back(pid);
    }
    ParticleView view() const
    {
        ParticleView v;
        v.x = x.data();
        v.y = y.data();
        v.z = z.data();
        v.r = r.data();
        v.g = g.data();
        v.b = b.data();
        v.a = a.data();
        v.size = size.data();
        v.id = id.data();
        v.count = x.size();
        return v;
    }
};

/// 1 scene unit = `h` pixels, centred on the origin.
Camera flatCamera(int w, int h)
{
    Camera c;
    c.width = w;
    c.height = h;
    c.visibleHeight = 1.0;
    return c;
}

double channelSum(const std::vector<float>& accum, int channel)
{
    double sum = 0.0;
    for (std::size_t i = static_cast<std::size_t>(channel); i < accum.size(); i += 4)
        sum += accum[i];
    return sum;
}

/// The coverage-weighted centre of the last frame's particle layer, in pixels.
QPointF centroid(const SplatRenderer& r, int width, int height)
{
    double sum = 0.0, sx = 0.0, sy = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double w = r.accumulation()[(static_cast<std::size_t>(y) * width + x) * 4 + 3];
            sum += w;
            sx += w * (x + 0.5);
            sy += w * (y + 0.5);
        }
    return {sx / sum, sy / sum};
}

/// An arrow to the right: coverage only where u > 0.2 and |v| < 0.3 of the square.
std::shared_ptr<const SpriteImage> arrowSprite()
{
    constexpr int n = 64;
    std::vector<float> c(static_cast<std::size_t>(n) * n, 0.0f);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double u = (x + 0.5) / n * 2.0 - 1.0, v = (y + 0.5) / n * 2.0 - 1.0;
            if (u > 0.2 && std::fabs(v) < 0.3)
                c[static_cast<std::size_t>(y) * n + x] = 1.0f;
        }
    return SpriteImage::fromCoverage(n, std::move(c));
}

QByteArray pngBytes(const QImage& image)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    image.save(&buffer, "PNG");
    return bytes;
}

} // namespace

class TestSprites : public QObject
{
    Q_OBJECT

private slots:
    void discEnergyMatchesTheRenderedDisc_data()
    {
        QTest::addColumn<double>("radius");
        QTest::addColumn<double>("softness");
        for (double radius : {1.5, 3.0, 8.0, 20.0})
            for (double softness : {0.0, 0.6, 1.0})
                QTest::addRow("r%g s%g", radius, softness) << radius << softness;
    }
    void discEnergyMatchesTheRenderedDisc()
    {
        QFETCH(double, radius);
        QFETCH(double, softness);
        const int side = 96;
        const Camera camera = flatCamera(side, side);
        for (SpriteKind kind : {SpriteKind::Disc, SpriteKind::Gaussian}) {
            RenderSettings look;
            look.softness = static_cast<float>(softness);
            look.minRadiusPx = 0.0f;
            look.sprite.kind = kind;
            Particles p;
            // Off the pixel grid; a low opacity, so the colour is the plain sum of the weights.
            p.add(0.0113f, -0.0071f, static_cast<float>(radius / side), 0.05f, 7);
            SplatRenderer renderer(look);
            QVERIFY(!renderer.render(p.view(), camera).isNull());
            const double energy = channelSum(renderer.accumulation(), 0) / 0.05;
            const double expected = GaussianFootprint::discEnergy(radius, softness);
            QVERIFY2(std::fabs(energy / expected - 1.0) < 0.03,
                     qPrintable(QStringLiteral("kind %1: drawn %2, disc %3")
                                    .arg(static_cast<int>(kind))
                                    .arg(energy)
                                    .arg(expected)));
        }
    }

    void gaussianIsWiderAndSofterThanTheDisc()
    {
        const int side = 64;
        const Camera camera = flatCamera(side, side);
        RenderSettings look;
        look.softness = 0.0f;
        Particles p;
        p.add(0.0f, 0.0f, 6.0f / side, 0.05f, 1);
        SplatRenderer disc(look);
        disc.render(p.view(), camera);
        look.sprite.kind = SpriteKind::Gaussian;
        SplatRenderer gaussian(look);
        gaussian.render(p.view(), camera);
        // The centre row: the disc is flat out to ~6 px, the Gaussian falls off from its peak and
        // still has light beyond the disc's edge.
        const auto at = [&](const SplatRenderer& r, int x) {
            return r.accumulation()[(static_cast<std::size_t>(side / 2) * side + x) * 4];
        };
        QCOMPARE(at(disc, side / 2 + 10), 0.0f);
        QVERIFY(at(gaussian, side / 2 + 10) > 0.0f);
        QVERIFY(at(gaussian, side / 2 + 3) < at(gaussian, side / 2));
        QVERIFY(std::fabs(at(disc, side / 2 + 3) - at(disc, side / 2)) < 1e-6f);
    }

    void rotationTurnsAnAsymmetricImage()
    {
        const int side = 96;
        const Camera camera = flatCamera(side, side);
        RenderSettings look;
        look.sprite.kind = SpriteKind::Image;
        look.sprite.image = arrowSprite();
        look.sprite.spin = 90.0f; // degrees per second
        Particles p;
        p.add(0.0f, 0.0f, 30.0f / side, 1.0f, 3);
        const QPointF centre(side / 2.0, side / 2.0);
        const auto offsetAt = [&](double seconds) {
            look.sprite.time = seconds;
            SplatRenderer renderer(look);
            renderer.render(p.view(), camera);
            return centroid(renderer, side, side) - centre;
        };
        // Unturned, the arrow points right; a quarter turn later up (counter-clockwise on screen,
        // pixel rows grow down); half a turn later left.
        const QPointF right = offsetAt(0.0), up = offsetAt(1.0), left = offsetAt(2.0);
        QVERIFY2(right.x() > 10.0 && std::fabs(right.y()) < 0.5, qPrintable(QStringLiteral("%1 %2").arg(right.x()).arg(right.y())));
        QVERIFY2(up.y() < -10.0 && std::fabs(up.x()) < 0.5, qPrintable(QStringLiteral("%1 %2").arg(up.x()).arg(up.y())));
        QVERIFY2(left.x() < -10.0 && std::fabs(left.y()) < 0.5, qPrintable(QStringLiteral("%1 %2").arg(left.x()).arg(left.y())));
        QVERIFY(std::fabs(right.x() + left.x()) < 0.5);
    }

    void rotationJitterComesFromTheIdAndSeed()
    {
        SpriteSettings s;
        s.kind = SpriteKind::Image;
        s.rotationJitter = 40.0f;
        s.seed = 11;
        std::vector<double> angles;
        for (std::uint32_t id = 0; id < 200; ++id) {
            const double a = s.angle(id);
            QVERIFY(std::fabs(a) <= 40.0 * M_PI / 180.0);
            QCOMPARE(s.angle(id), a); // the same every time it is asked
            angles.push_back(a);
        }
        QVERIFY(angles[0] != angles[1]);
        double lo = 1e9, hi = -1e9;
        for (double a : angles) {
            lo = std::min(lo, a);
            hi = std::max(hi, a);
        }
        QVERIFY(hi - lo > 60.0 * M_PI / 180.0); // spread over most of [-40, 40] degrees
        SpriteSettings other = s;
        other.seed = 12;
        QVERIFY(other.angle(5) != s.angle(5));
        s.rotationJitter = 0.0f;
        s.spin = 30.0f;
        s.time = 2.0;
        QCOMPARE(s.angle(17), 60.0 * M_PI / 180.0);
    }

    void everyThreadCountDrawsTheSameBits_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<bool>("volumetric");
        QTest::newRow("gaussian") << static_cast<int>(SpriteKind::Gaussian) << false;
        QTest::newRow("image") << static_cast<int>(SpriteKind::Image) << false;
        QTest::newRow("image volumetric") << static_cast<int>(SpriteKind::Image) << true;
    }
    void everyThreadCountDrawsTheSameBits()
    {
        QFETCH(int, kind);
        QFETCH(bool, volumetric);
        const Camera camera = flatCamera(240, 160);
        RenderSettings look;
        look.sprite.kind = static_cast<SpriteKind>(kind);
        look.sprite.image = arrowSprite();
        look.sprite.rotationJitter = 180.0f;
        look.sprite.spin = 45.0f;
        look.sprite.seed = 5;
        look.sprite.time = 0.7;
        if (volumetric) {
            look.shading = Shading::Volumetric;
            look.lights = {Light{}};
        }
        Particles p;
        std::mt19937 rng(4);
        std::uniform_real_distribution<float> pos(-0.8f, 0.8f), size(0.005f, 0.08f), alpha(0.1f, 0.9f);
        for (std::uint32_t i = 0; i < 600; ++i)
            p.add(pos(rng), pos(rng) * 0.6f, size(rng), alpha(rng), i * 7 + 1);
        QImage reference;
        std::vector<float> layer;
        for (int threads : {1, 2, 5}) {
            look.threads = threads;
            SplatRenderer renderer(look);
            const QImage image = renderer.render(p.view(), camera);
            QVERIFY(!image.isNull());
            if (reference.isNull()) {
                reference = image;
                layer = renderer.accumulation();
                QVERIFY(channelSum(layer, 3) > 0.0);
                continue;
            }
            QVERIFY2(image == reference, qPrintable(QStringLiteral("%1 threads").arg(threads)));
            QVERIFY(renderer.accumulation() == layer);
        }
        // And with the AVX2 kernels off (the disc's, which these footprints share the blends of).
        SplatRenderer::setAvx2Enabled(false);
        look.threads = 2;
        SplatRenderer renderer(look);
        const QImage image = renderer.render(p.view(), camera);
        SplatRenderer::setAvx2Enabled(true);
        QVERIFY(image == reference);
    }

    void picturesDecodeToTheirCoverage()
    {
        // A 40x20 picture: its longer side spans the square (64 texels), padded above and below.
        QImage picture(40, 20, QImage::Format_RGBA8888);
        picture.fill(QColor(255, 255, 255, 255));
        QString error;
        const auto sprite = SpriteImage::decode(pngBytes(picture), &error);
        QVERIFY2(sprite, qPrintable(error));
        QCOMPARE(sprite->side(), 64);
        QCOMPARE(sprite->levels(), 7);
        QVERIFY(std::fabs(sprite->sample(0, 0.0f, 0.0f) - 1.0f) < 1e-6f);
        QCOMPARE(sprite->sample(0, 0.0f, -0.9f), 0.0f); // above the picture
        QCOMPARE(sprite->sample(0, 1.5f, 0.0f), 0.0f);  // outside the square
        // The coarsest level is the mean: half the square is covered.
        QVERIFY(std::fabs(sprite->sample(6, 0.0f, 0.0f) - 0.5f) < 0.02f);
        QCOMPARE(sprite->bytes(), pngBytes(picture));
        // Without alpha, the brightness is the coverage.
        QImage grey(8, 8, QImage::Format_RGB32);
        grey.fill(QColor(128, 128, 128));
        const auto fromGrey = SpriteImage::decode(pngBytes(grey), &error);
        QVERIFY(fromGrey);
        QVERIFY(std::fabs(fromGrey->sample(0, 0.0f, 0.0f) - 128.0f / 255.0f) < 1e-3f);
        // A small sprite reads a coarser level.
        QCOMPARE(sprite->levelFor(1.0f / 32.0f), 0);
        QCOMPARE(sprite->levelFor(1.0f / 4.0f), 3);
        QCOMPARE(sprite->levelFor(10.0f), 6);
    }

    void unusablePicturesAreRefused()
    {
        QString error;
        QVERIFY(!SpriteImage::decode(QByteArray("not a picture at all"), &error));
        QVERIFY2(error.contains(QLatin1String("cannot decode")), qPrintable(error));
        QVERIFY(!SpriteImage::decode(QByteArray(), &error));
        QImage huge(SpriteImage::kMaxSide + 1, 1, QImage::Format_Grayscale8);
        huge.fill(0);
        QVERIFY(!SpriteImage::decode(pngBytes(huge), &error));
        QVERIFY2(error.contains(QLatin1String("4097x1")), qPrintable(error));
        // An image sprite without a picture is refused by the look, not drawn.
        RenderSettings look;
        look.sprite.kind = SpriteKind::Image;
        QVERIFY(look.validate().startsWith(QLatin1String("render.sprite.file:")));
        Particles p;
        p.add(0, 0, 0.1f, 1, 1);
        SplatRenderer renderer(look);
        QString why;
        QVERIFY(renderer.render(p.view(), flatCamera(16, 16), &why).isNull());
        QVERIFY(!why.isEmpty());
        look.sprite.kind = SpriteKind::Disc;
        look.sprite.rotationJitter = 200.0f;
        QVERIFY(look.validate().startsWith(QLatin1String("render.sprite.rotationJitter:")));
    }
};

QTEST_GUILESS_MAIN(TestSprites)
#include "test_sprites.moc"
