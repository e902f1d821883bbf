// Motion blur draws a continuous streak at any speed: a particle that travels far more than its
// sprite's diameter while the shutter is open leaves no row of separate ghost dots, in either
// shading and for every sprite kind; its light is conserved; a slow particle is drawn as before;
// every thread count draws the same bits.
#include "render/motion_blur.h"
#include "render/shutter_samples.h"
#include "render/splat_renderer.h"
#include "render/sprite.h"

#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

using namespace ks::render;

namespace {

/// Particles' arrays.
struct Cloud
{
    std::vector<float> x, y, z, r, g, b, a, size, vx, vy, vz;
    void add(float px, float py, float pvx, float pvy, float psize, float alpha = 1.0f)
    {
        x.push_back(px);
        y.push_back(py);
        z.push_back(0.0f);
        r.push_back(1.0f);
        g.push_back(0.5f);
        b.push_back(0.25f);
        a.push_back(alpha);
        size.push_back(psize);
        vx.push_back(pvx);
        vy.push_back(pvy);
        vz.push_back(0.0f);
    }
    ParticleView view()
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
        v.vx = vx.data();
        v.vy = vy.data();
        v.vz = vz.data();
        v.count = x.size();
        return v;
    }
};

Camera flatCamera(int w, int h)
{
    Camera c;
    c.width = w;
    c.height = h;
    c.visibleHeight = 1.0; // h pixels per unit, x = 0 at the centre column
    return c;
}

/// A round picture (for the image sprite).
std::shared_ptr<const SpriteImage> roundSprite()
{
    constexpr int n = 64;
    std::vector<float> c(static_cast<std::size_t>(n) * n, 0.0f);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const double u = (x + 0.5) / n * 2.0 - 1.0, v = (y + 0.5) / n * 2.0 - 1.0;
            if (u * u + v * v < 0.8)
                c[static_cast<std::size_t>(y) * n + x] = 1.0f;
        }
    return SpriteImage::fromCoverage(n, std::move(c));
}

double channelSum(const std::vector<float>& accum, int channel)
{
    double sum = 0.0;
    for (std::size_t i = static_cast<std::size_t>(channel); i < accum.size(); i += 4)
        sum += accum[i];
    return sum;
}

constexpr double kFps = 24.0;
constexpr float kShutter = 180.0f; // open 1/48 s

} // namespace

class TestMotionBlurStreaks : public QObject
{
    Q_OBJECT

private slots:
    void fastParticleDrawsAContinuousStreak_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<bool>("volumetric");
        QTest::newRow("disc") << static_cast<int>(SpriteKind::Disc) << false;
        QTest::newRow("disc volumetric") << static_cast<int>(SpriteKind::Disc) << true;
        QTest::newRow("gaussian") << static_cast<int>(SpriteKind::Gaussian) << false;
        QTest::newRow("gaussian volumetric") << static_cast<int>(SpriteKind::Gaussian) << true;
        QTest::newRow("image") << static_cast<int>(SpriteKind::Image) << false;
        QTest::newRow("image volumetric") << static_cast<int>(SpriteKind::Image) << true;
    }
    void fastParticleDrawsAContinuousStreak()
    {
        QFETCH(int, kind);
        QFETCH(bool, volumetric);
        const int w = 320, h = 60;
        const Camera camera = flatCamera(w, h); // 60 px per unit
        // 200 px across the open shutter (1/48 s), a 3 px radius: 8 instants are 28 px apart.
        const double travelPx = 200.0;
        Cloud one;
        one.add(0.0f, 0.0f, static_cast<float>(travelPx / 60.0 * 48.0), 0.0f, 0.05f);
        RenderSettings look;
        look.threads = 1;
        look.sprite.kind = static_cast<SpriteKind>(kind);
        look.sprite.image = roundSprite();
        if (volumetric) {
            look.shading = Shading::Volumetric;
            Light light;
            light.direction = {0.0, -1.0, 0.0};
            look.lights = {light};
        }

        SplatRenderer still(look);
        MotionBlur blur;
        const ParticleView drawn = blur.expand(one.view(), {kShutter, 8}, kFps, 10.0, camera, {});
        SplatRenderer renderer(look);
        QVERIFY(!renderer.render(drawn, camera).isNull());

        // Along the path, between the streak's ends (a sprite's width in from each): no gap.
        const std::vector<float>& accum = renderer.accumulation();
        const int row = h / 2;
        std::vector<float> along;
        for (int x = w / 2 - 90; x <= w / 2 + 90; ++x)
            along.push_back(accum[(static_cast<std::size_t>(row) * w + x) * 4]);
        std::vector<float> sorted = along;
        std::sort(sorted.begin(), sorted.end());
        const float median = sorted[sorted.size() / 2];
        QVERIFY2(median > 0.0f, "the path is mostly dark: a row of separate dots");
        const auto dip = std::min_element(along.begin(), along.end());
        QVERIFY2(*dip >= 0.5f * median,
                 qPrintable(QStringLiteral("column %1: %2, median %3")
                                .arg(w / 2 - 90 + static_cast<int>(dip - along.begin()))
                                .arg(*dip)
                                .arg(median)));
        // Nor does it ripple much (spaced instants leave bright knots and dim necks).
        QVERIFY2(sorted.back() <= 1.25f * sorted.front(),
                 qPrintable(QStringLiteral("from %1 to %2").arg(sorted.front()).arg(sorted.back())));

        if (!volumetric) {
            // Additive: the streak carries the still dot's light (a picture's sampled light varies
            // a little with where in its pixel the dot falls: the mean over the pixel).
            double before = 0.0;
            for (int k = 0; k < 16; ++k) {
                Cloud dot;
                dot.add(static_cast<float>(k / 16.0 / 60.0), 0.0f, 0.0f, 0.0f, 0.05f);
                QVERIFY(!still.render(dot.view(), camera).isNull());
                before += channelSum(still.accumulation(), 0) / 16.0;
            }
            const double after = channelSum(accum, 0);
            QVERIFY2(std::fabs(after - before) <= 0.01 * before, qPrintable(QString::number(after / before)));
        }
    }

    void fastCameraPanDrawsAContinuousStreak()
    {
        // A still particle seen by a keyed camera that pans fast: the camera's blur is continuous
        // too (the instants in between lie on the chord between two of the camera's instants).
        const int w = 320, h = 240;
        Camera camera;
        camera.width = w;
        camera.height = h;
        Camera3D eye;
        eye.position = {0, 0, 5};
        eye.target = {0, 0, 0};
        camera.view3d = eye;
        const double speed = 3.0; // units per frame, sideways
        const MotionBlur::CameraAt at = [&](double frame) -> std::optional<Camera3D> {
            Camera3D c = eye;
            const double dx = (frame - 3.0) * speed;
            c.position.x() += dx;
            c.target.x() += dx;
            return c;
        };
        const Projector projector(eye, w, h);
        const double streakPx = speed * 0.5 * projector.focalPx / 5.0;
        QVERIFY(streakPx > 60.0); // 8 instants far apart, or the test proves nothing
        Cloud one;
        one.add(0.0f, 0.0f, 0.0f, 0.0f, static_cast<float>(2.0 * 5.0 / projector.focalPx)); // 2 px radius
        RenderSettings look;
        look.threads = 1;
        MotionBlur blur;
        SplatRenderer renderer(look);
        QVERIFY(
            !renderer.render(blur.expand(one.view(), {180.0f, 8}, kFps, 3.0, camera, at), camera).isNull());
        const std::vector<float>& accum = renderer.accumulation();
        const int from = static_cast<int>(std::ceil(w / 2.0 - 0.5 * streakPx + 4.0));
        const int to = static_cast<int>(std::floor(w / 2.0 + 0.5 * streakPx - 4.0));
        std::vector<float> along;
        for (int x = from; x <= to; ++x)
            along.push_back(accum[(static_cast<std::size_t>(h / 2) * w + x) * 4]);
        std::vector<float> sorted = along;
        std::sort(sorted.begin(), sorted.end());
        const float median = sorted[sorted.size() / 2];
        QVERIFY2(median > 0.0f, "the path is mostly dark: a row of separate dots");
        QVERIFY2(sorted.front() >= 0.5f * median,
                 qPrintable(QStringLiteral("dip %1, median %2").arg(sorted.front()).arg(median)));
    }

    void slowParticleIsDrawnAtTheDocumentsInstants()
    {
        // 4 px across the shutter with a 3 px radius: the 8 instants already overlap, and the
        // particle is drawn exactly as 8 still copies at those instants with an eighth each.
        const int w = 160, h = 60;
        const Camera camera = flatCamera(w, h);
        const float x0 = 0.1f, vx = static_cast<float>(4.0 / 60.0 * 48.0);
        Cloud one;
        one.add(x0, 0.0f, vx, 0.0f, 0.05f);
        RenderSettings look;
        look.threads = 1;
        MotionBlur blur;
        SplatRenderer blurred(look);
        const QImage a =
            blurred.render(blur.expand(one.view(), {kShutter, 8}, kFps, 10.0, camera, {}), camera);
        Cloud copies;
        for (int k = 0; k < 8; ++k) {
            const double t = MotionBlur::sampleOffset(k, 8, kShutter) / kFps;
            copies.add(static_cast<float>(static_cast<double>(x0) + static_cast<double>(vx) * t), 0.0f, 0.0f,
                       0.0f, 0.05f, 0.125f);
        }
        SplatRenderer still(look);
        const QImage b = still.render(copies.view(), camera);
        QVERIFY(!a.isNull() && !b.isNull());
        QVERIFY(blurred.accumulation() == still.accumulation());
        QCOMPARE(a, b);
    }

    void instantsAdaptToTheTravel()
    {
        ShutterSamples shutter({-0.01, -0.005, 0.0, 0.005, 0.01});
        // Still or slow: the document's instants.
        QCOMPARE(shutter.instantsFor(0.0, 3.0), 5);
        QCOMPARE(shutter.instantsFor(0.5, 3.0), 5);
        // A segment of 20 px with a 3 px radius: cut into pieces of at most half the footprint's
        // radius (3.5 px / 2), so 12 pieces a segment, 4 segments.
        QCOMPARE(shutter.instantsFor(20.0, 3.0), 4 * 12 + 1);
        // Very fast: capped.
        QCOMPARE(shutter.instantsFor(1e6, 3.0), 4 * ((ShutterSamples::kMaxInstants - 1) / 4) + 1);
        QVERIFY(shutter.instantsFor(1e6, 3.0) <= ShutterSamples::kMaxInstants);
        // Not finite: the document's instants.
        QCOMPARE(shutter.instantsFor(std::nan(""), 3.0), 5);
    }

    void manyFastParticlesShareABudget()
    {
        std::vector<double> seconds;
        for (int k = 0; k < 8; ++k)
            seconds.push_back(MotionBlur::sampleOffset(k, 8, kShutter) / kFps);
        const ShutterSamples shutter(seconds);
        // A few fast ones among a million: they draw all they ask for.
        QCOMPARE(shutter.budgetScale(1'000'000, 100'000), 1.0);
        QCOMPARE(ShutterSamples::scaledPieces(36, 1.0), 36);
        // A million that all ask for 36 pieces a step: scaled into the budget, at least 1.
        const double scale = shutter.budgetScale(1'000'000, 35'000'000);
        QVERIFY(scale < 1.0);
        const int pieces = ShutterSamples::scaledPieces(36, scale);
        QVERIFY(pieces >= 1);
        QVERIFY(std::uint64_t{1'000'000} * static_cast<std::uint64_t>(7 * pieces + 1) <=
                ShutterSamples::kInstantBudget);
        // More particles than the budget at the document's instants alone: those.
        QCOMPARE(ShutterSamples::scaledPieces(36, shutter.budgetScale(3'000'000, 1000)), 1);

        // In a frame of 1.1M particles (still, off frame) the one fast particle still draws a
        // continuous streak: the budget goes to the particles that ask for it.
        const int w = 320, h = 60;
        const Camera camera = flatCamera(w, h);
        Cloud cloud;
        cloud.add(0.0f, 0.0f, static_cast<float>(200.0 / 60.0 * 48.0), 0.0f, 0.05f);
        for (int i = 0; i < 1'100'000; ++i)
            cloud.add(100.0f, 0.0f, 0.0f, 0.0f, 0.05f);
        RenderSettings look;
        look.threads = 2;
        MotionBlur blur;
        SplatRenderer renderer(look);
        QVERIFY(!renderer.render(blur.expand(cloud.view(), {kShutter, 8}, kFps, 10.0, camera, {}), camera)
                     .isNull());
        std::vector<float> along;
        for (int x = w / 2 - 90; x <= w / 2 + 90; ++x)
            along.push_back(renderer.accumulation()[(static_cast<std::size_t>(h / 2) * w + x) * 4]);
        std::sort(along.begin(), along.end());
        QVERIFY2(
            along.front() >= 0.5f * along[along.size() / 2],
            qPrintable(QStringLiteral("dip %1, median %2").arg(along.front()).arg(along[along.size() / 2])));
    }

    void sameBytesForAnyThreadCountUnderTheBudget()
    {
        // 2M particles, 30,000 of them fast: they ask for more pieces than the budget has, and
        // every thread count shares it out the same way.
        const int w = 320, h = 240;
        const Camera camera = flatCamera(w, h);
        Cloud cloud;
        std::uint32_t seed = 777;
        const auto next = [&seed] {
            seed = seed * 1664525u + 1013904223u;
            return static_cast<float>(seed >> 8) / static_cast<float>(1u << 24);
        };
        for (int i = 0; i < 2'000'000; ++i) {
            if (i % 66 == 0)
                cloud.add((next() - 0.5f) * 1.2f, (next() - 0.5f) * 0.9f, (next() - 0.5f) * 48.0f,
                          (next() - 0.5f) * 48.0f, 0.001f, 0.5f);
            else
                cloud.add(100.0f, 0.0f, 0.0f, 0.0f, 0.001f);
        }
        std::vector<float> reference;
        for (int threads : {1, 2, 5}) {
            RenderSettings look;
            look.threads = threads;
            MotionBlur blur;
            const ParticleView drawn = blur.expand(cloud.view(), {kShutter, 8}, kFps, 3.0, camera, {});
            QVERIFY(drawn.shutter && drawn.shutter->budgetScale(drawn.count, 30'000 * 4) < 1.0);
            SplatRenderer renderer(look);
            QVERIFY(!renderer.render(drawn, camera).isNull());
            if (reference.empty())
                reference = renderer.accumulation();
            else
                QVERIFY2(renderer.accumulation() == reference,
                         qPrintable(QStringLiteral("%1 threads").arg(threads)));
        }
    }

    void sameBytesForAnyThreadCount_data()
    {
        QTest::addColumn<bool>("volumetric");
        QTest::newRow("additive") << false;
        QTest::newRow("volumetric") << true;
    }
    void sameBytesForAnyThreadCount()
    {
        QFETCH(bool, volumetric);
        const int w = 320, h = 240;
        const Camera camera = flatCamera(w, h); // 240 px per unit
        Cloud cloud;
        std::uint32_t seed = 12345;
        const auto next = [&seed] {
            seed = seed * 1664525u + 1013904223u;
            return static_cast<float>(seed >> 8) / static_cast<float>(1u << 24);
        };
        for (int i = 0; i < 3000; ++i)
            cloud.add((next() - 0.5f) * 1.3f, (next() - 0.5f) * 1.0f, (next() - 0.5f) * 40.0f,
                      (next() - 0.5f) * 40.0f, 0.002f + 0.01f * next(), 0.3f + 0.7f * next());
        std::vector<float> reference;
        QImage referenceImage;
        for (int threads : {1, 2, 5}) {
            RenderSettings look;
            look.threads = threads;
            if (volumetric) {
                look.shading = Shading::Volumetric;
                look.lights = {Light{}};
            }
            MotionBlur blur;
            SplatRenderer renderer(look);
            const QImage image =
                renderer.render(blur.expand(cloud.view(), {270.0f, 8}, kFps, 3.0, camera, {}), camera);
            QVERIFY(!image.isNull());
            if (reference.empty()) {
                reference = renderer.accumulation();
                referenceImage = image;
                continue;
            }
            QVERIFY2(renderer.accumulation() == reference,
                     qPrintable(QStringLiteral("%1 threads").arg(threads)));
            QCOMPARE(image, referenceImage);
        }
    }
};

QTEST_MAIN(TestMotionBlurStreaks)
#include "test_motion_blur_streaks.moc"
