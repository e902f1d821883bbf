// EXR frames hold the renderer's linear composite as half floats, premultiplied, read back here
// with OpenEXR itself.
#include "particle_arrays.h"
#include "render/exr_writer.h"
#include "render/splat_renderer.h"
#include "render/srgb.h"
#include "base/rng.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfRgbaFile.h>

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <vector>

using namespace ks;
using namespace ks::render;

namespace {

testing::ParticleArrays cloud(std::size_t n)
{
    testing::ParticleArrays p;
    for (std::size_t i = 0; i < n; ++i) {
        auto u = [i](std::uint64_t c) { return sim::uniform(7, i, sim::RandomPurpose::SourcePosition, c); };
        // Colours up to 1, opacities up to 0.9, depths spread for the "over" order.
        p.add(u(0) * 3.0f - 1.5f, u(1) * 2.0f - 1.0f, 0.02f + 0.06f * u(2), u(3), u(4), u(5), 0.1f + 0.8f * u(6),
              u(7) - 0.5f);
    }
    return p;
}

Camera camera()
{
    Camera c;
    c.visibleHeight = 2.0;
    c.width = 96;
    c.height = 60;
    return c;
}

struct ExrImage
{
    int width = 0;
    int height = 0;
    std::vector<Imf::Rgba> pixels;
    std::vector<std::pair<std::string, Imf::PixelType>> channels;
};

ExrImage readExr(const QString& path)
{
    ExrImage image;
    Imf::RgbaInputFile file(QFile::encodeName(path).constData());
    const Imath::Box2i window = file.dataWindow();
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
        image.channels.emplace_back(it.name(), it.channel().type);
    image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
    file.setFrameBuffer(image.pixels.data() - window.min.x - window.min.y * image.width, 1, image.width);
    file.readPixels(window.min.y, window.max.y);
    return image;
}

/// Renders `p`, writes the EXR and reads it back; `linear` gets the renderer's float frame.
ExrImage roundTrip(SplatRenderer& renderer, const testing::ParticleArrays& p, std::vector<float>& linear,
                   QImage* image = nullptr)
{
    QString error;
    const QImage rendered = renderer.render(p.view(), camera(), &error);
    if (rendered.isNull())
        qFatal("render failed: %s", qPrintable(error));
    if (image)
        *image = rendered.copy();
    linear = renderer.linearFrame();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("frame.exr"));
    if (!writeExr(linear.data(), camera().width, camera().height, path, &error))
        qFatal("writeExr failed: %s", qPrintable(error));
    return readExr(path);
}

} // namespace

class TestExrWriter : public QObject
{
    Q_OBJECT

private slots:
    void holdsTheLinearFrameAsHalfRgba()
    {
        RenderSettings look;
        look.blend = BlendMode::Alpha;
        look.background = {0.0f, 0.0f, 0.0f, 0.0f}; // transparent: the EXR is the particle layer
        SplatRenderer renderer(look);
        std::vector<float> linear;
        const ExrImage exr = roundTrip(renderer, cloud(300), linear);
        QCOMPARE(exr.width, 96);
        QCOMPARE(exr.height, 60);
        QCOMPARE(exr.channels.size(), std::size_t(4));
        for (const auto& [name, type] : exr.channels) {
            QVERIFY2(name == "R" || name == "G" || name == "B" || name == "A", name.c_str());
            QCOMPARE(type, Imf::HALF);
        }
        // Over a transparent background the composite is the accumulation itself.
        QCOMPARE(linear.size(), renderer.accumulation().size());
        int partial = 0;
        for (std::size_t i = 0; i < exr.pixels.size(); ++i) {
            const float* want = linear.data() + i * 4;
            const Imf::Rgba& got = exr.pixels[i];
            QCOMPARE(want[0], renderer.accumulation()[i * 4 + 0]);
            QCOMPARE(want[3], renderer.accumulation()[i * 4 + 3]);
            // Bit for bit the float rounded to half (not a tolerance).
            QCOMPARE(got.r.bits(), Imath::half(want[0]).bits());
            QCOMPARE(got.g.bits(), Imath::half(want[1]).bits());
            QCOMPARE(got.b.bits(), Imath::half(want[2]).bits());
            QCOMPARE(got.a.bits(), Imath::half(want[3]).bits());
            // Premultiplied: "over" never puts more colour in a pixel than its coverage.
            for (const Imath::half c : {got.r, got.g, got.b})
                QVERIFY2(float(c) <= float(got.a), qPrintable(QStringLiteral("pixel %1: %2 > alpha %3")
                                                                  .arg(i).arg(float(c)).arg(float(got.a))));
            if (float(got.a) > 0.05f && float(got.a) < 0.95f)
                ++partial;
        }
        QVERIFY2(partial > 100, "the cloud should leave many partly covered pixels");
    }

    void composesOverAnOpaqueBackgroundLikeThePng()
    {
        RenderSettings look;
        look.background = {0.1f, 0.2f, 0.4f, 1.0f};
        look.exposure = 2.5f; // additive smoke brighter than 1: the EXR keeps it, the PNG clips
        SplatRenderer renderer(look);
        std::vector<float> linear;
        QImage png;
        const ExrImage exr = roundTrip(renderer, cloud(400), linear, &png);
        float brightest = 0.0f;
        for (std::size_t i = 0; i < exr.pixels.size(); ++i) {
            const float* layer = renderer.accumulation().data() + i * 4;
            const float keep = 1.0f - std::min(layer[3], 1.0f);
            const float want[3] = {layer[0] + 0.1f * keep, layer[1] + 0.2f * keep, layer[2] + 0.4f * keep};
            const Imf::Rgba& got = exr.pixels[i];
            QCOMPARE(got.r.bits(), Imath::half(want[0]).bits());
            QCOMPARE(got.g.bits(), Imath::half(want[1]).bits());
            QCOMPARE(got.b.bits(), Imath::half(want[2]).bits());
            QCOMPARE(float(got.a), 1.0f);
            brightest = std::max(brightest, want[0]);
            // The PNG is the same floats through the sRGB curve.
            const int x = static_cast<int>(i % 96), y = static_cast<int>(i / 96);
            const uchar* px = png.constScanLine(y) + x * 4;
            for (int c = 0; c < 3; ++c)
                QCOMPARE(int(px[c]), int(linearToSrgb8(linear[i * 4 + c])));
        }
        QVERIFY2(brightest > 1.0f, "exposure 2.5 should push some pixels above 1");
    }

    void bytesArePureFunctionOfThePixels()
    {
        SplatRenderer renderer;
        const testing::ParticleArrays p = cloud(200);
        QVERIFY(!renderer.render(p.view(), camera()).isNull());
        const std::vector<float> linear = renderer.linearFrame();
        const QByteArray a = encodeExr(linear.data(), 96, 60);
        const QByteArray b = encodeExr(linear.data(), 96, 60);
        QVERIFY(!a.isEmpty());
        QCOMPARE(a, b);
        QVERIFY(a.startsWith(QByteArray("\x76\x2f\x31\x01", 4))); // the OpenEXR magic number
    }

    void refusesSizesThatAreNoFrame()
    {
        const float pixel[4] = {0, 0, 0, 0};
        QString error;
        QVERIFY(encodeExr(pixel, 0, 1, &error).isEmpty());
        QVERIFY2(error.contains(QLatin1String("0x1")), qPrintable(error));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.exr"));
        QVERIFY(!writeExr(pixel, 1, Camera::kMaxSide + 1, path, &error));
        QVERIFY2(error.startsWith(path), qPrintable(error));
        QVERIFY(!QFile::exists(path));
    }
};

QTEST_GUILESS_MAIN(TestExrWriter)
#include "test_exr_writer.moc"
