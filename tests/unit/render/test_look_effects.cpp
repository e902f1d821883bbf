// Issue 24: motion blur, depth of field and glow, measured on single particles.
#include "render/depth_of_field.h"
#include "render/glow.h"
#include "render/motion_blur.h"
#include "render/splat_renderer.h"

#include <QTest>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

using namespace ks::render;

namespace {

/// One particle's arrays.
struct One
{
    float x = 0, y = 0, z = 0, r = 1, g = 1, b = 1, a = 1, size = 0.01f, vx = 0, vy = 0, vz = 0;
    ParticleView view()
    {
        ParticleView v;
        v.x = &x;
        v.y = &y;
        v.z = &z;
        v.r = &r;
        v.g = &g;
        v.b = &b;
        v.a = &a;
        v.size = &size;
        v.vx = &vx;
        v.vy = &vy;
        v.vz = &vz;
        v.count = 1;
        return v;
    }
};

/// First and last column with any coverage on `row` of the last frame's particle layer.
std::pair<int, int> coveredColumns(const SplatRenderer& r, int width, int row)
{
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x) {
        if (r.accumulation()[(static_cast<std::size_t>(row) * width + x) * 4 + 3] > 0.0f) {
            if (first < 0)
                first = x;
            last = x;
        }
    }
    return {first, last};
}

/// sqrt(2 <r^2>) of the layer's alpha around (cx, cy): the radius of a uniform disc.
double discRadius(const std::vector<float>& accum, int width, int height, double cx, double cy)
{
    double sum = 0.0, moment = 0.0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const double w = accum[(static_cast<std::size_t>(y) * width + x) * 4 + 3];
            const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
            sum += w;
            moment += w * (dx * dx + dy * dy);
        }
    return std::sqrt(2.0 * moment / sum);
}

Camera flatCamera(int w, int h)
{
    Camera c;
    c.width = w;
    c.height = h;
    c.visibleHeight = 1.0; // h pixels per unit
    return c;
}

} // namespace

class TestLookEffects : public QObject
{
    Q_OBJECT

private slots:
    void streakLengthFollowsShutter_data()
    {
        QTest::addColumn<float>("shutter");
        QTest::newRow("0 (a dot)") << 0.0f;
        QTest::newRow("90") << 90.0f;
        QTest::newRow("180") << 180.0f;
        QTest::newRow("360") << 360.0f;
    }
    void streakLengthFollowsShutter()
    {
        QFETCH(float, shutter);
        const int w = 240, h = 60;
        const double fps = 24.0;
        const Camera camera = flatCamera(w, h); // 60 px per unit
        One p;
        p.vx = 24.0f;   // units per second: 60 px per frame
        p.size = 0.05f; // 3 px radius
        RenderSettings look;
        look.softness = 0.0f;
        look.threads = 1;

        SplatRenderer still(look);
        QVERIFY(!still.render(p.view(), camera).isNull());
        const auto [d0, d1] = coveredColumns(still, w, h / 2);
        const int dot = d1 - d0 + 1;

        MotionBlur blur;
        MotionBlurSettings settings{shutter, 48};
        const ParticleView drawn = blur.expand(p.view(), settings, fps, 10.0, camera, {});
        // The instants ride on the particle's own arrays: nothing is copied per sample.
        QCOMPARE(drawn.count, std::size_t{1});
        QCOMPARE(drawn.x, p.view().x);
        QCOMPARE(drawn.shutter ? drawn.shutter->count() : 0, shutter > 0.0f ? 48 : 0);
        SplatRenderer renderer(look);
        QVERIFY(!renderer.render(drawn, camera).isNull());
        const auto [s0, s1] = coveredColumns(renderer, w, h / 2);
        const double streak = (s1 - s0 + 1) - dot;
        const double expected = 24.0 * 60.0 * (shutter / 360.0) / fps; // |v| px/s * open / fps
        QVERIFY2(std::fabs(streak - expected) <= 1.0,
                 qPrintable(QStringLiteral("streak %1 px, expected %2 px").arg(streak).arg(expected)));
        // Centred on the frame's position.
        QVERIFY(std::fabs(0.5 * (s0 + s1 + 1) - 0.5 * (d0 + d1 + 1)) <= 1.0);
        // The streak carries the dot's light, spread out (additive: same total).
        double before = 0.0, after = 0.0;
        for (std::size_t i = 0; i < still.accumulation().size(); i += 4) {
            before += still.accumulation()[i];
            after += renderer.accumulation()[i];
        }
        QVERIFY2(std::fabs(after - before) <= 0.05 * before, qPrintable(QString::number(after / before)));
    }

    void blurredParticleIsLitOnceAndNeverShadowsItself()
    {
        // A dense particle drifting along a light's travel: its shutter instants overlap. Every
        // instant carries the frame's shading, so the streak has the still dot's colour; none of
        // its instants darkens another (drawn as copies, the ones behind were in their shadow).
        const int w = 320, h = 240;
        const Camera camera = flatCamera(w, h); // 240 px per unit
        One p;
        p.size = 0.05f; // 12 px radius
        p.vx = -2.4f;   // 12 px over a 180 degree shutter at 24 fps, along the light
        RenderSettings look;
        look.threads = 1;
        look.shading = Shading::Volumetric;
        Light light;
        light.direction = {-1.0, 0.0, 0.0};
        look.lights = {light};
        look.absorption = 8.0f;
        SplatRenderer still(look);
        QVERIFY(!still.render(p.view(), camera).isNull());
        MotionBlur blur;
        SplatRenderer blurred(look);
        QVERIFY(!blurred.render(blur.expand(p.view(), {180.0f, 16}, 24.0, 1.0, camera, {}), camera).isNull());
        const std::size_t centre = (static_cast<std::size_t>(h / 2) * w + w / 2) * 4;
        const float* a = still.accumulation().data() + centre;
        const float* b = blurred.accumulation().data() + centre;
        QVERIFY(a[3] > 0.5f && b[3] > 0.5f);
        const double stillColour = a[0] / a[3], blurredColour = b[0] / b[3];
        QVERIFY2(std::fabs(blurredColour - stillColour) <= 1e-3 * stillColour,
                 qPrintable(QStringLiteral("blurred %1, still %2").arg(blurredColour).arg(stillColour)));
    }

    void movingCameraBlursStillParticles()
    {
        const int w = 320, h = 240;
        Camera camera;
        camera.width = w;
        camera.height = h;
        Camera3D eye;
        eye.position = {0, 0, 5};
        eye.target = {0, 0, 0};
        camera.view3d = eye;
        const double speed = 0.6; // units per frame, sideways
        const MotionBlur::CameraAt at = [&](double frame) -> std::optional<Camera3D> {
            Camera3D c = eye;
            const double dx = (frame - 3.0) * speed;
            c.position.x() += dx;
            c.target.x() += dx;
            return c;
        };
        One p;
        p.size = 0.02f;
        RenderSettings look;
        look.softness = 0.0f;
        look.threads = 1;
        SplatRenderer still(look);
        QVERIFY(!still.render(p.view(), camera).isNull());
        const auto [d0, d1] = coveredColumns(still, w, h / 2);
        MotionBlur blur;
        const ParticleView drawn = blur.expand(p.view(), {180.0f, 48}, 24.0, 3.0, camera, at);
        SplatRenderer renderer(look);
        QVERIFY(!renderer.render(drawn, camera).isNull());
        const auto [s0, s1] = coveredColumns(renderer, w, h / 2);
        const Projector projector(eye, w, h);
        const double expected = speed * 0.5 * projector.focalPx / 5.0;
        const double streak = (s1 - s0) - (d1 - d0);
        QVERIFY2(std::fabs(streak - expected) <= 1.0,
                 qPrintable(QStringLiteral("streak %1 px, expected %2 px").arg(streak).arg(expected)));
    }

    void depthOfFieldSpreadsByTheCircleOfConfusion()
    {
        const int w = 400, h = 400;
        Camera camera;
        camera.width = w;
        camera.height = h;
        Camera3D eye;
        eye.position = {0, 0, 5};
        eye.target = {0, 0, 0};
        eye.fovDegrees = 40.0;
        camera.view3d = eye;
        const Projector projector(eye, w, h);
        RenderSettings look;
        look.softness = 0.0f;
        look.threads = 1;
        const DepthOfFieldSettings lens{5.0f, 0.05f};

        // At the focus distance: the same size.
        One sharp;
        sharp.size = static_cast<float>(12.0 * 5.0 / projector.focalPx); // 12 px radius
        SplatRenderer renderer(look);
        QVERIFY(!renderer.render(sharp.view(), camera).isNull());
        const double r0 = discRadius(renderer.accumulation(), w, h, w / 2.0, h / 2.0);
        DepthOfField dof;
        QVERIFY(!renderer.render(dof.apply(sharp.view(), lens, camera, look), camera).isNull());
        const double r1 = discRadius(renderer.accumulation(), w, h, w / 2.0, h / 2.0);
        QVERIFY2(std::fabs(r1 - r0) <= 0.02 * r0, qPrintable(QStringLiteral("%1 vs %2").arg(r1).arg(r0)));

        // At twice the distance: grown by half the thin-lens circle of confusion, computed here
        // from the lens itself.
        One far;
        far.z = -5.0f;
        far.size = static_cast<float>(12.0 * 10.0 / projector.focalPx); // 12 px radius there too
        QVERIFY(!renderer.render(far.view(), camera).isNull());
        const double f = 0.012 / std::tan(20.0 * std::numbers::pi / 180.0); // 24 mm sensor, fov 40
        const double aperture = f / 0.05;
        const double s = 5.0, d = 10.0;
        const double cocPx = aperture * f * (d - s) / (d * (s - f)) / 0.024 * h;
        QVERIFY(cocPx > 10.0); // a visible blur, or the test proves nothing
        const double expected = discRadius(renderer.accumulation(), w, h, w / 2.0, h / 2.0) + 0.5 * cocPx;
        QVERIFY(!renderer.render(dof.apply(far.view(), lens, camera, look), camera).isNull());
        const double spread = discRadius(renderer.accumulation(), w, h, w / 2.0, h / 2.0);
        QVERIFY2(std::fabs(spread - expected) <= 0.1 * expected,
                 qPrintable(QStringLiteral("spread %1 px, expected %2 px").arg(spread).arg(expected)));
        QCOMPARE(DepthOfField::circleOfConfusionPx(lens, eye, h, 5.0), 0.0);
    }

    void glowSpreadsOnlyWhatExceedsTheThreshold()
    {
        const int w = 64, h = 64;
        std::vector<float> frame(static_cast<std::size_t>(w) * h * 4, 0.0f);
        auto at = [&](int x, int y) { return frame.data() + (static_cast<std::size_t>(y) * w + x) * 4; };
        at(32, 32)[0] = 5.0f; // one bright red pixel
        at(32, 32)[3] = 1.0f;
        at(10, 10)[1] = 0.9f; // a dim green one, under the threshold
        at(10, 10)[3] = 1.0f;
        std::vector<float> reference;
        for (int threads : {1, 2, 5}) {
            std::vector<float> copy = frame;
            Glow glow;
            glow.apply(copy.data(), w, h, {1.0f, 6.0f, 2.0f}, threads);
            if (reference.empty())
                reference = copy;
            QVERIFY2(copy == reference, qPrintable(QStringLiteral("%1 threads differ").arg(threads)));
        }
        const auto px = [&](int x, int y) {
            return reference.data() + (static_cast<std::size_t>(y) * w + x) * 4;
        };
        // Red light around the bright pixel, nothing beyond the radius, nothing around the dim one.
        QVERIFY(px(35, 32)[0] > 0.0f);
        QVERIFY(px(32, 36)[0] > 0.0f);
        QCOMPARE(px(40, 32)[0], 0.0f);
        QCOMPARE(px(32, 32)[1], 0.0f);
        QCOMPARE(px(11, 10)[1], 0.0f);
        QCOMPARE(px(10, 10)[1], 0.9f);
        // The glow adds intensity x the excess (4), spread out.
        double added = 0.0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                added += px(x, y)[0] - at(x, y)[0];
        QVERIFY2(std::fabs(added - 8.0) < 1e-3, qPrintable(QString::number(added)));
    }

    void sameBytesForAnyThreadCount()
    {
        // A cloud with every effect on, drawn through MotionBlur, DepthOfField and the glow.
        const std::size_t n = 10000; // x 8 samples: enough for the renderer to use its threads
        std::vector<float> x(n), y(n), z(n), c(n, 0.8f), a(n, 0.5f), s(n, 0.02f), vx(n), vy(n), vz(n, 0.0f);
        for (std::size_t i = 0; i < n; ++i) {
            const double t = 0.37 * static_cast<double>(i);
            x[i] = static_cast<float>(std::sin(t) * 1.2);
            y[i] = static_cast<float>(std::cos(1.3 * t) * 0.7);
            z[i] = static_cast<float>(std::sin(0.7 * t) * 2.0);
            vx[i] = static_cast<float>(std::cos(t) * 3.0);
            vy[i] = static_cast<float>(std::sin(2.0 * t));
        }
        ParticleView view;
        view.x = x.data();
        view.y = y.data();
        view.z = z.data();
        view.r = view.g = view.b = c.data();
        view.a = a.data();
        view.size = s.data();
        view.vx = vx.data();
        view.vy = vy.data();
        view.vz = vz.data();
        view.count = n;
        Camera camera;
        camera.width = 320;
        camera.height = 180;
        camera.view3d = Camera3D{};
        RenderSettings look;
        look.motionBlur = {180.0f, 8};
        look.depthOfField = {5.0f, 0.2f};
        look.glow = {0.6f, 8.0f, 1.5f};
        look.lights = {Light{}};
        // Additive and volumetric (streamed instants, each particle lit once); the AVX2 kernels on
        // and off.
        const std::pair<int, bool> runs[] = {{1, true}, {2, true}, {5, true}, {2, false}}; // threads, AVX2
        for (Shading shading : {Shading::Additive, Shading::Volumetric}) {
            look.shading = shading;
            QByteArray reference;
            for (const auto& [threads, avx2] : runs) {
                look.threads = threads;
                SplatRenderer::setAvx2Enabled(avx2);
                MotionBlur blur;
                DepthOfField dof;
                SplatRenderer renderer(look);
                const ParticleView drawn = dof.apply(blur.expand(view, look.motionBlur, 24.0, 7.0, camera, {}),
                                                     look.depthOfField, camera, look);
                const QImage image = renderer.render(drawn, camera);
                SplatRenderer::setAvx2Enabled(true);
                QVERIFY(!image.isNull());
                const QByteArray bytes(reinterpret_cast<const char*>(image.constBits()), image.sizeInBytes());
                if (reference.isEmpty())
                    reference = bytes;
                QVERIFY2(bytes == reference, qPrintable(QStringLiteral("%1 threads, AVX2 %2 differ")
                                                            .arg(threads)
                                                            .arg(avx2 ? "on" : "off")));
            }
        }
    }

    void badSettingsAreRefused()
    {
        RenderSettings look;
        look.motionBlur.shutterDegrees = -1.0f;
        QVERIFY(look.validate().contains("motionBlur.shutterDegrees"));
        look.motionBlur = {};
        look.motionBlur.samples = 1000;
        QVERIFY(look.validate().contains("motionBlur.samples"));
        look.motionBlur = {};
        look.glow.intensity = std::nanf("");
        QVERIFY(look.validate().contains("glow.intensity"));
        look.glow = {};
        look.depthOfField.fStop = -2.0f;
        QVERIFY(look.validate().contains("depthOfField.fStop"));
    }
};

QTEST_GUILESS_MAIN(TestLookEffects)
#include "test_look_effects.moc"
