#include "particle_arrays.h"
#include "render/splat_renderer.h"
#include "render/srgb.h"
#include "base/rng.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace ks;
using namespace ks::render;

namespace {

using Particles = ks::testing::ParticleArrays;

Particles randomCloud(std::size_t n, std::uint64_t seed)
{
    Particles p;
    using sim::RandomPurpose;
    for (std::size_t i = 0; i < n; ++i) {
        auto u = [&](std::uint64_t c) { return sim::uniform(seed, i, RandomPurpose::SourcePosition, c); };
        p.add(u(0) * 4.0f - 2.0f, u(1) * 2.4f - 1.2f, 0.005f + 0.03f * u(2), u(3), u(4), u(5),
              0.2f + 0.8f * u(6), u(7) - 0.5f, static_cast<std::uint32_t>(1000 + (i * 7919) % n));
    }
    return p;
}

Camera smallCamera()
{
    Camera camera;
    camera.centerX = 1.0;
    camera.centerY = 2.0;
    camera.visibleHeight = 4.8; // 10 px per unit at 48 px
    camera.width = 64;
    camera.height = 48;
    return camera;
}

int channel(const QImage& image, int x, int y, int c)
{
    return image.constScanLine(y)[x * 4 + c];
}

} // namespace

class TestSplatRenderer : public QObject
{
    Q_OBJECT

private slots:
    void spriteSitsWhereTheCameraSays()
    {
        Particles p;
        p.add(1.0f, 2.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f); // camera centre, radius 5 px
        RenderSettings settings;
        settings.softness = 0.0f;
        SplatRenderer renderer(settings);
        QString error;
        const QImage image = renderer.render(p.view(), smallCamera(), &error);
        QVERIFY2(!image.isNull(), qPrintable(error));
        QCOMPARE(image.format(), QImage::Format_RGBX8888);
        QCOMPARE(image.size(), QSize(64, 48));
        // The four pixels around the image centre are fully covered; far pixels are background.
        for (int y : {23, 24})
            for (int x : {31, 32})
                QCOMPARE(channel(image, x, y, 0), 255);
        QCOMPARE(channel(image, 0, 0, 0), 0);
        QCOMPARE(channel(image, 32 + 8, 24, 0), 0);
        // Mirror symmetric in both axes, bit for bit.
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                QCOMPARE(channel(image, x, y, 0), channel(image, 63 - x, y, 0));
                QCOMPARE(channel(image, x, y, 0), channel(image, x, 47 - y, 0));
            }
    }

    void hardDiscEdgeIsAntiAliased()
    {
        Particles p;
        p.add(1.03f, 2.07f, 0.83f, 1.0f, 1.0f, 1.0f, 1.0f);
        RenderSettings settings;
        settings.softness = 0.0f;
        SplatRenderer renderer(settings);
        const QImage image = renderer.render(p.view(), smallCamera());
        int partial = 0;
        int full = 0;
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x) {
                const int v = channel(image, x, y, 1);
                partial += v > 0 && v < 255;
                full += v == 255;
            }
        // A radius-8.3 px disc: ~200 px inside, and a ring of partial pixels along its ~52 px edge.
        QVERIFY2(full > 150 && full < 230, qPrintable(QString::number(full)));
        QVERIFY2(partial > 30, qPrintable(QString::number(partial)));
    }

    void sceneYIsUpInTheImage()
    {
        Particles p;
        p.add(1.0f + 2.0f, 2.0f + 1.5f, 0.2f, 1.0f, 0.0f, 0.0f, 1.0f); // right and up
        SplatRenderer renderer;
        const QImage image = renderer.render(p.view(), smallCamera());
        // 20 px right of centre and 15 px above it: pixel (52, 9).
        QVERIFY(channel(image, 51, 8, 0) > 200);
        QCOMPARE(channel(image, 51, 47 - 8, 0), 0);
        QCOMPARE(channel(image, 63 - 51, 8, 0), 0);
    }

    void additiveSumsAlphaComposites()
    {
        Particles p;
        p.add(1.0f, 2.0f, 1.0f, 0.5f, 0.0f, 0.0f, 0.5f, 0.0f, 1);
        p.add(1.0f, 2.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0.5f, 1.0f, 2); // nearer the viewer
        const Camera camera = smallCamera();
        const std::size_t centre = (24 * 64 + 32) * 4;

        RenderSettings settings;
        settings.softness = 0.0f;
        SplatRenderer additive(settings);
        additive.render(p.view(), camera);
        QCOMPARE(additive.accumulation()[centre + 0], 0.25f);
        QCOMPARE(additive.accumulation()[centre + 2], 0.5f);
        QCOMPARE(additive.accumulation()[centre + 3], 0.75f);

        settings.blend = BlendMode::Alpha;
        SplatRenderer alpha(settings);
        alpha.render(p.view(), camera);
        // Blue (z = 1) goes over red (z = 0): red is attenuated by (1 - 0.5).
        QCOMPARE(alpha.accumulation()[centre + 0], 0.125f);
        QCOMPARE(alpha.accumulation()[centre + 2], 0.5f);
        QCOMPARE(alpha.accumulation()[centre + 3], 0.75f);

        // Depth, not array order, decides: swapping the particles changes nothing.
        Particles swapped;
        swapped.add(1.0f, 2.0f, 1.0f, 0.0f, 0.0f, 1.0f, 0.5f, 1.0f, 2);
        swapped.add(1.0f, 2.0f, 1.0f, 0.5f, 0.0f, 0.0f, 0.5f, 0.0f, 1);
        QCOMPARE(alpha.render(swapped.view(), camera), alpha.render(p.view(), camera));
    }

    void transparentBackgroundHasTrueAlpha()
    {
        Particles p;
        p.add(1.0f, 2.0f, 1.0f, 1.0f, 0.5f, 0.0f, 0.5f);
        RenderSettings settings;
        settings.softness = 0.0f;
        settings.background = {0.2f, 0.3f, 0.4f, 0.0f};
        SplatRenderer renderer(settings);
        const QImage image = renderer.render(p.view(), smallCamera());
        QCOMPARE(image.format(), QImage::Format_RGBA8888);
        QCOMPARE(channel(image, 0, 0, 3), 0);
        QCOMPARE(channel(image, 32, 24, 3), 128);
        // Straight (non-premultiplied) colour: the particle's own colour, sRGB encoded.
        QCOMPARE(channel(image, 32, 24, 0), 255);
        QCOMPARE(channel(image, 32, 24, 1), int(linearToSrgb8(0.5f)));
        QCOMPARE(channel(image, 32, 24, 2), 0);

        // The same particle over an opaque background is that background where nothing is drawn.
        settings.background = {0.2f, 0.3f, 0.4f, 1.0f};
        renderer.setSettings(settings);
        const QImage opaque = renderer.render(p.view(), smallCamera());
        QCOMPARE(channel(opaque, 0, 0, 0), int(linearToSrgb8(0.2f)));
        QCOMPARE(channel(opaque, 0, 0, 2), int(linearToSrgb8(0.4f)));
        QCOMPARE(channel(opaque, 0, 0, 3), 255);
        QCOMPARE(channel(opaque, 32, 24, 0), int(linearToSrgb8(0.5f + 0.2f * 0.5f)));
    }

    void sameBytesForAnyThreadCount_data()
    {
        QTest::addColumn<int>("blend");
        QTest::newRow("additive") << int(BlendMode::Additive);
        QTest::newRow("alpha") << int(BlendMode::Alpha);
    }

    void sameBytesForAnyThreadCount()
    {
        QFETCH(int, blend);
        const Particles p = randomCloud(20000, 42);
        Camera camera;
        camera.width = 320;
        camera.height = 181; // not a multiple of the band height
        camera.visibleHeight = 2.4;
        RenderSettings settings;
        settings.blend = static_cast<BlendMode>(blend);
        settings.threads = 1;
        SplatRenderer renderer(settings);
        const QImage one = renderer.render(p.view(), camera);
        const std::vector<float> accumOne = renderer.accumulation();
        for (int threads : {2, 3, 7}) {
            settings.threads = threads;
            renderer.setSettings(settings);
            const QImage many = renderer.render(p.view(), camera);
            QCOMPARE(many, one);
            QVERIFY(renderer.accumulation() == accumOne);
        }
        // Not a blank image: the cloud covers most of the frame.
        int lit = 0;
        for (int y = 0; y < one.height(); ++y)
            for (int x = 0; x < one.width(); ++x)
                lit += channel(one, x, y, 0) > 0;
        QVERIFY(lit > one.width() * one.height() / 2);
    }

    void everySimdPathGivesTheSameBits()
    {
        const Particles p = randomCloud(20000, 9);
        Camera camera;
        camera.width = 333;
        camera.height = 200;
        camera.visibleHeight = 2.4;
        for (BlendMode blend : {BlendMode::Additive, BlendMode::Alpha}) {
            RenderSettings settings;
            settings.blend = blend;
            settings.softness = 0.3f;
            SplatRenderer renderer(settings);
            SplatRenderer::setAvx2Enabled(false);
            const QImage baseline = renderer.render(p.view(), camera);
            const std::vector<float> accumBaseline = renderer.accumulation();
            SplatRenderer::setAvx2Enabled(true);
            if (QByteArray(SplatRenderer::kernelName()) != "avx2")
                QSKIP("this CPU has no AVX2: only one path to test");
            QCOMPARE(renderer.render(p.view(), camera), baseline);
            QVERIFY(renderer.accumulation() == accumBaseline);
        }
    }

    void tinyParticlesStayVisible()
    {
        Particles p;
        p.add(1.0f, 2.0f, 1e-6f, 1.0f, 1.0f, 1.0f, 1.0f);
        SplatRenderer renderer;
        const QImage image = renderer.render(p.view(), smallCamera());
        QVERIFY(channel(image, 32, 24, 0) > 0);
    }

    void badValuesAreSkippedNotDrawn()
    {
        Particles p;
        p.add(NAN, 2.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f);
        p.add(1.0f, 2.0f, INFINITY, 1.0f, 1.0f, 1.0f, 1.0f);
        p.add(1.0f, 2.0f, 0.5f, NAN, 1.0f, 1.0f, 1.0f);
        p.add(1e30f, -1e30f, 1e30f, 1.0f, 1.0f, 1.0f, 1.0f); // far away yet huge: clipped
        p.add(1.0f, 2.0f, 0.3f, 2.0f, -1.0f, 0.5f, 7.0f);     // out-of-range colour: clamped
        SplatRenderer renderer;
        QString error;
        const QImage image = renderer.render(p.view(), smallCamera(), &error);
        QVERIFY2(!image.isNull(), qPrintable(error));
        QCOMPARE(renderer.skippedCount(), std::size_t(3));
        for (float v : renderer.accumulation())
            QVERIFY(std::isfinite(v));
        QCOMPARE(channel(image, 32, 24, 0), 255);
        QCOMPARE(channel(image, 32, 24, 1), 0);
    }

    void badCameraOrSettingsGiveAMessage()
    {
        Particles p;
        p.add(0.0f, 0.0f, 0.1f, 1.0f, 1.0f, 1.0f, 1.0f);
        SplatRenderer renderer;
        Camera camera = smallCamera();
        camera.width = 0;
        QString error;
        QVERIFY(renderer.render(p.view(), camera, &error).isNull());
        QVERIFY2(error.contains("camera.width"), qPrintable(error));
        camera = smallCamera();
        camera.visibleHeight = NAN;
        QVERIFY(renderer.render(p.view(), camera, &error).isNull());
        QVERIFY2(error.contains("camera.visibleHeight"), qPrintable(error));
        RenderSettings settings;
        settings.softness = 3.0f;
        renderer.setSettings(settings);
        QVERIFY(renderer.render(p.view(), smallCamera(), &error).isNull());
        QVERIFY2(error.contains("render.softness"), qPrintable(error));
        renderer.setSettings({});
        ParticleView missing = p.view();
        missing.size = nullptr;
        QVERIFY(renderer.render(missing, smallCamera(), &error).isNull());
        QVERIFY2(error.contains("particles"), qPrintable(error));
        QVERIFY(!renderer.render(ParticleView{}, smallCamera(), &error).isNull());
    }

    void perspectiveCameraPutsAParticleAtItsPixel()
    {
        // Eye 4 units in front of the origin looking back at it, 90 degree field of view on a
        // 64x48 image: focal length 24 px, so (1, 0.5, 0) at depth 4 lands 6 px right, 3 px up of
        // the centre, and a radius of 0.5 becomes 3 px. Twice as near, twice as far out and large.
        Camera camera = smallCamera();
        Camera3D view;
        view.position = {0.0, 0.0, 4.0};
        view.fovDegrees = 90.0;
        camera.view3d = view;
        QVERIFY(camera.validate().isEmpty());
        const Projector projector(view, camera.width, camera.height);
        double px = 0.0, py = 0.0, scale = 0.0;
        QVERIFY(projector.toPixel({1.0, 0.5, 0.0}, &px, &py, &scale));
        QVERIFY(std::abs(px - 38.0) < 1e-12 && std::abs(py - 21.0) < 1e-12 && std::abs(scale - 6.0) < 1e-12);
        QVERIFY(projector.toPixel({1.0, 0.5, 2.0}, &px, &py, &scale));
        QVERIFY(std::abs(px - 44.0) < 1e-12 && std::abs(py - 18.0) < 1e-12 && std::abs(scale - 12.0) < 1e-12);
        QVERIFY(!projector.toPixel({0.0, 0.0, 5.0}, &px, &py, &scale)); // behind the eye

        Particles p;
        p.add(1.0f, 0.5f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f); // at depth 4: centre (38, 21), radius 3 px
        p.add(0.0f, 0.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f, 5.0f); // behind the eye: not drawn
        RenderSettings settings;
        settings.softness = 0.0f;
        SplatRenderer renderer(settings);
        QString error;
        const QImage image = renderer.render(p.view(), camera, &error);
        QVERIFY2(!image.isNull(), qPrintable(error));
        for (int y : {20, 21})
            for (int x : {37, 38})
                QCOMPARE(channel(image, x, y, 0), 255);
        QCOMPARE(channel(image, 38 + 5, 21, 0), 0);
        QCOMPARE(channel(image, 32, 24, 0), 0); // the one behind the eye left no trace
        int lit = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                lit += channel(image, x, y, 0) > 0;
        QVERIFY2(lit > 20 && lit < 45, qPrintable(QString::number(lit))); // about pi 3.5^2

        // Orthographic 3D: orthoHeight 4.8 over 48 px is 10 px per unit at any depth.
        view.projection = Projection::Orthographic;
        view.orthoHeight = 4.8;
        const Projector flat(view, camera.width, camera.height);
        QVERIFY(flat.toPixel({1.0, 0.5, -30.0}, &px, &py, &scale));
        QVERIFY(std::abs(px - 42.0) < 1e-12 && std::abs(py - 19.0) < 1e-12 && std::abs(scale - 10.0) < 1e-12);
    }

    void aTurnedCameraDrawsFarToNearForAnyThreadCount()
    {
        // Seen from +x, the particle with the larger x is nearer and must end on top.
        Particles p;
        p.add(0.0f, 0.0f, 0.4f, 1.0f, 0.0f, 0.0f, 1.0f, 0.0f, 2); // far, red
        p.add(0.5f, 0.0f, 0.4f, 0.0f, 0.0f, 1.0f, 1.0f, 0.0f, 1); // near, blue
        Camera camera = smallCamera();
        Camera3D view;
        view.position = {4.0, 0.0, 0.0};
        camera.view3d = view;
        RenderSettings settings;
        settings.blend = BlendMode::Alpha;
        settings.softness = 0.0f;
        settings.threads = 1;
        SplatRenderer renderer(settings);
        const QImage one = renderer.render(p.view(), camera);
        QVERIFY(channel(one, 32, 24, 2) > 200 && channel(one, 32, 24, 0) < 20);
        const Particles cloud = randomCloud(20000, 9);
        view.position = {3.0, 1.0, 2.0};
        view.target = {0.0, 0.0, -0.2};
        camera.view3d = view;
        camera.width = 160;
        camera.height = 90;
        const QImage first = renderer.render(cloud.view(), camera);
        for (int threads : {2, 5}) {
            settings.threads = threads;
            renderer.setSettings(settings);
            QCOMPARE(renderer.render(cloud.view(), camera), first);
        }
    }

    void badThreeDCamerasGiveAMessage()
    {
        Camera camera = smallCamera();
        Camera3D view;
        view.up = {0.0, 0.0, 2.0}; // along the view direction
        camera.view3d = view;
        QVERIFY(camera.validate().contains(QStringLiteral("camera.up")));
        view.up = {0.0, 1.0, 0.0};
        view.target = view.position;
        camera.view3d = view;
        QVERIFY(camera.validate().contains(QStringLiteral("camera.target")));
        view.target = {0.0, 0.0, 0.0};
        for (double fov : {0.0, 180.0, -5.0, std::nan("")}) {
            view.fovDegrees = fov;
            camera.view3d = view;
            QVERIFY(camera.validate().contains(QStringLiteral("camera.fov")));
        }
        Particles p;
        p.add(0.0f, 0.0f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f);
        SplatRenderer renderer{RenderSettings{}};
        QString error;
        QVERIFY(renderer.render(p.view(), camera, &error).isNull());
        QVERIFY(error.startsWith(QStringLiteral("camera.fov")));
    }

    void fittingKeepsTheRectangleInFrame()
    {
        const Camera camera = Camera::fitting(-3.0, -1.0, 5.0, 1.0, 400, 200, 0.1);
        QCOMPARE(camera.centerX, 1.0);
        QCOMPARE(camera.centerY, 0.0);
        QVERIFY(camera.toPixelX(-3.0) >= 0.1 * 400 - 1e-9);
        QVERIFY(camera.toPixelX(5.0) <= 0.9 * 400 + 1e-9);
        QVERIFY(camera.toPixelY(1.0) < camera.toPixelY(-1.0)); // y up
    }
};

QTEST_GUILESS_MAIN(TestSplatRenderer)
#include "test_splat_renderer.moc"
