// Issue 24, the volumetric look: a dense cloud lit by a directional or point light is bright on
// the lit side and dark behind (the light-space attenuation map), frames are the same bytes on any
// number of threads, the additive look is untouched, and bad look values are refused by name.

#include "particle_arrays.h"
#include "base/rng.h"
#include "document/document_error.h"
#include "document/fields/settings_fields.h"
#include "render/depth_sort.h"
#include "render/splat_renderer.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

using namespace ks;
using namespace ks::render;

namespace {

using Particles = ks::testing::ParticleArrays;

/// n white particles spread evenly through the unit ball at the origin.
Particles ball(std::size_t n, float radius = 0.06f, float opacity = 0.6f)
{
    Particles p;
    using sim::RandomPurpose;
    for (std::size_t i = 0; p.count() < n; ++i) {
        auto u = [&](std::uint64_t c) { return sim::uniform(7, i, RandomPurpose::SourcePosition, c) * 2.0f - 1.0f; };
        const float x = u(0), y = u(1), z = u(2);
        if (x * x + y * y + z * z > 1.0f)
            continue;
        p.add(x, y, radius, 1.0f, 1.0f, 1.0f, opacity, z, static_cast<std::uint32_t>(p.count() + 1));
    }
    return p;
}

Camera ballCamera()
{
    Camera camera;
    camera.visibleHeight = 3.0;
    camera.width = 120;
    camera.height = 120;
    return camera;
}

RenderSettings litFrom(const Light& light)
{
    RenderSettings s;
    s.shading = Shading::Volumetric;
    s.lights = {light};
    s.ambient = {0.02f, 0.02f, 0.02f};
    s.absorption = 1.0f;
    s.threads = 2;
    return s;
}

Light directional(double x, double y, double z)
{
    Light l;
    l.kind = LightKind::Directional;
    l.direction = {x, y, z};
    return l;
}

/// Mean linear brightness of the ball's left (x < 0) and right halves, pixels within 0.8 of the
/// centre (inside the silhouette).
std::pair<double, double> halves(SplatRenderer& renderer, const Particles& p, const Camera& camera)
{
    QString error;
    const QImage image = renderer.render(p.view(), camera, &error);
    if (image.isNull())
        qFatal("render: %s", qPrintable(error));
    const std::vector<float> frame = renderer.linearFrame();
    double left = 0.0, right = 0.0;
    int nl = 0, nr = 0;
    const double ppu = camera.pixelsPerUnit();
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const double sx = (x + 0.5 - camera.width / 2.0) / ppu;
            const double sy = (y + 0.5 - camera.height / 2.0) / ppu;
            if (sx * sx + sy * sy > 0.64 || std::fabs(sx) < 0.1)
                continue;
            const float* px = frame.data() + (static_cast<std::size_t>(y) * camera.width + x) * 4;
            const double lum = (px[0] + px[1] + px[2]) / 3.0;
            (sx < 0 ? left : right) += lum;
            (sx < 0 ? nl : nr) += 1;
        }
    return {left / nl, right / nr};
}

QJsonObject settingsJson(const QJsonObject& look)
{
    return QJsonObject{{"fps", 30}, {"substeps", 4}, {"durationFrames", 10}, {"look", look}};
}

} // namespace

class TestVolumetricShading : public QObject
{
    Q_OBJECT

private slots:
    void denseBallIsBrightOnItsLitSide()
    {
        const Particles p = ball(20000);
        SplatRenderer renderer(litFrom(directional(-1, 0, 0))); // from +x, travelling to -x
        const auto [left, right] = halves(renderer, p, ballCamera());
        QVERIFY2(right >= 3.0 * left, qPrintable(QStringLiteral("lit %1, far %2").arg(right).arg(left)));
        QVERIFY(right > 0.05);

        renderer.setSettings(litFrom(directional(1, 0, 0))); // reversed: the shadow changes side
        const auto [left2, right2] = halves(renderer, p, ballCamera());
        QVERIFY2(left2 >= 3.0 * right2, qPrintable(QStringLiteral("lit %1, far %2").arg(left2).arg(right2)));
    }

    void pointLightShadowsTheFarSide()
    {
        const Particles p = ball(20000);
        Light light;
        light.kind = LightKind::Point;
        light.position = {4.0, 0.0, 0.0};
        light.intensity = 16.0; // 1 at the ball's centre
        SplatRenderer renderer(litFrom(light));
        const auto [left, right] = halves(renderer, p, ballCamera());
        QVERIFY2(right >= 3.0 * left, qPrintable(QStringLiteral("lit %1, far %2").arg(right).arg(left)));

        light.position = {-4.0, 0.0, 0.0};
        renderer.setSettings(litFrom(light));
        const auto [left2, right2] = halves(renderer, p, ballCamera());
        QVERIFY2(left2 >= 3.0 * right2, qPrintable(QStringLiteral("lit %1, far %2").arg(left2).arg(right2)));
    }

    void noAbsorptionMeansNoShadow()
    {
        const Particles p = ball(20000);
        RenderSettings s = litFrom(directional(-1, 0, 0));
        s.absorption = 0.0f;
        SplatRenderer renderer(s);
        const auto [left, right] = halves(renderer, p, ballCamera());
        QVERIFY2(std::fabs(left - right) < 0.05 * right, qPrintable(QStringLiteral("%1 %2").arg(left).arg(right)));
    }

    void sameBytesOnAnyThreadCount()
    {
        const Particles p = ball(30000, 0.04f, 0.4f);
        RenderSettings s = litFrom(directional(-1, -0.5, -0.3));
        Light point;
        point.kind = LightKind::Point;
        point.position = {0.5, 2.0, 1.5};
        point.color = {1.0, 0.6, 0.3};
        point.intensity = 4.0;
        s.lights.push_back(point);
        s.phaseG = 0.4f;
        s.emission = 0.1f;
        std::vector<QImage> images;
        std::vector<std::vector<float>> frames;
        for (int threads : {1, 2, 5}) {
            s.threads = threads;
            SplatRenderer renderer(s);
            images.push_back(renderer.render(p.view(), ballCamera()).copy());
            frames.push_back(renderer.linearFrame());
        }
        QVERIFY(!images[0].isNull());
        for (std::size_t k = 1; k < images.size(); ++k) {
            QVERIFY(images[k] == images[0]);
            QVERIFY(frames[k] == frames[0]);
        }
        // And with a perspective camera (the phase angle then varies over the cloud).
        Camera camera = ballCamera();
        camera.view3d = Camera3D{};
        camera.view3d->position = {1.0, 0.5, 4.0};
        std::vector<QImage> views;
        for (int threads : {1, 5}) {
            s.threads = threads;
            SplatRenderer renderer(s);
            views.push_back(renderer.render(p.view(), camera).copy());
        }
        QVERIFY(!views[0].isNull());
        QVERIFY(views[0] == views[1]);
    }

    void radixSortIsTheComparisonOrder()
    {
        // Ties on the key (including -0 and +0) and on the id, negative and huge keys, ids past 16 bits.
        std::vector<DepthKey> keys;
        for (std::uint32_t i = 0; i < 50000; ++i) {
            const float u = sim::uniform(3, i, sim::RandomPurpose::SourcePosition, 0);
            float key = std::round((u - 0.5f) * 200.0f) * 0.25f;
            if (i % 97 == 0)
                key = (i % 2) ? -0.0f : 0.0f;
            if (i % 1001 == 0)
                key = -3e30f;
            const std::uint32_t id = (i * 2654435761u) % 70001u + (i % 3 == 0 ? 0x10000u * 7 : 0u);
            keys.push_back({key, id, i});
        }
        std::vector<DepthKey> expected = keys;
        std::sort(expected.begin(), expected.end());
        sortDepthKeys(keys, 2);
        for (std::size_t k = 0; k < keys.size(); ++k)
            QVERIFY(keys[k].index == expected[k].index);
    }

    void additiveIgnoresTheVolumetricFields()
    {
        const Particles p = ball(5000, 0.03f, 0.3f);
        RenderSettings plain;
        RenderSettings withLights = litFrom(directional(-1, 0, 0));
        withLights.shading = Shading::Additive;
        withLights.threads = 0;
        const QImage a = SplatRenderer(plain).render(p.view(), ballCamera());
        const QImage b = SplatRenderer(withLights).render(p.view(), ballCamera());
        QVERIFY(!a.isNull());
        QVERIFY(a == b);
    }

    void badLookValuesAreRefused()
    {
        RenderSettings s = litFrom(directional(-1, 0, 0));
        s.phaseG = 1.0f;
        QVERIFY(s.validate().contains(QStringLiteral("phase.g")));
        s = litFrom(directional(0, 0, 0));
        QVERIFY(s.validate().contains(QStringLiteral("lights[0].direction")));
        s = litFrom(directional(-1, 0, 0));
        s.lights[0].intensity = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(s.validate().contains(QStringLiteral("lights[0].intensity")));
        s = litFrom(directional(-1, 0, 0));
        s.lights.resize(kMaxLights + 1, s.lights[0]);
        QVERIFY(s.validate().contains(QStringLiteral("lights")));
    }

    void documentRefusesBadLooksWithTheirPath_data()
    {
        QTest::addColumn<QJsonObject>("look");
        QTest::addColumn<QString>("path");
        const QJsonObject light{{"kind", "directional"}, {"direction", QJsonArray{-1, 0, 0}}};
        QTest::newRow("g = 1") << QJsonObject{{"phase", QJsonObject{{"g", 1.0}}}}
                               << QStringLiteral("settings.look.phase.g");
        QTest::newRow("g = -1.5") << QJsonObject{{"phase", QJsonObject{{"g", -1.5}}}}
                                  << QStringLiteral("settings.look.phase.g");
        QJsonObject nan = light;
        nan.insert("intensity", QStringLiteral("NaN"));
        QTest::newRow("intensity text") << QJsonObject{{"lights", QJsonArray{light, nan}}}
                                        << QStringLiteral("settings.look.lights[1].intensity");
        QJsonObject negative = light;
        negative.insert("intensity", -2.0);
        QTest::newRow("negative intensity") << QJsonObject{{"lights", QJsonArray{negative}}}
                                            << QStringLiteral("settings.look.lights[0].intensity");
        QJsonArray many;
        for (int i = 0; i < 1000; ++i)
            many.append(light);
        QTest::newRow("too many lights") << QJsonObject{{"lights", many}} << QStringLiteral("settings.look.lights");
        QTest::newRow("zero direction")
            << QJsonObject{{"lights", QJsonArray{QJsonObject{{"kind", "directional"}, {"direction", QJsonArray{0, 0, 0}}}}}}
            << QStringLiteral("settings.look.lights[0].direction");
        QTest::newRow("position on a directional light")
            << QJsonObject{{"lights", QJsonArray{QJsonObject{{"kind", "directional"}, {"position", QJsonArray{0, 0, 1}}}}}}
            << QStringLiteral("settings.look.lights[0].position");
        QTest::newRow("unknown kind") << QJsonObject{{"lights", QJsonArray{QJsonObject{{"kind", "spot"}}}}}
                                      << QStringLiteral("settings.look.lights[0].kind");
        QTest::newRow("unknown shading") << QJsonObject{{"shading", "toon"}} << QStringLiteral("settings.look.shading");
        QTest::newRow("negative absorption") << QJsonObject{{"absorption", -1.0}}
                                             << QStringLiteral("settings.look.absorption");
    }

    void documentRefusesBadLooksWithTheirPath()
    {
        QFETCH(QJsonObject, look);
        QFETCH(QString, path);
        try {
            doc::settings_fields::read(settingsJson(look), QStringLiteral("settings"));
            QFAIL("accepted");
        } catch (const doc::DocumentError& e) {
            QVERIFY2(e.path() == path, qPrintable(e.path() + QStringLiteral(": ") + e.message()));
        }
    }

    void documentLookRoundTrips()
    {
        const QJsonObject look{
            {"shading", "volumetric"},
            {"lights", QJsonArray{QJsonObject{{"kind", "directional"}, {"direction", QJsonArray{-1, -0.5, 0}},
                                              {"color", QJsonArray{1, 0.9, 0.8}}, {"intensity", 2.5}},
                                  QJsonObject{{"kind", "point"}, {"position", QJsonArray{0, 2, 1}}}}},
            {"ambient", QJsonArray{0.1, 0.1, 0.2}},
            {"absorption", 3.0},
            {"phase", QJsonObject{{"g", 0.3}}},
            {"emission", 0.25}};
        const doc::Settings s = doc::settings_fields::read(settingsJson(look), QStringLiteral("settings"));
        QCOMPARE(s.shading, Shading::Volumetric);
        QCOMPARE(s.lights.size(), std::size_t(2));
        QCOMPARE(s.lights[0].intensity, 2.5);
        QCOMPARE(s.lights[1].kind, LightKind::Point);
        QCOMPARE(s.lights[1].position.y(), 2.0);
        QCOMPARE(s.phaseG, 0.3);
        QCOMPARE(s.absorption, 3.0);
        QCOMPARE(s.emission, 0.25);
        const QJsonObject written = doc::settings_fields::write(s);
        QCOMPARE(doc::settings_fields::read(written, QStringLiteral("settings")), s);
        QCOMPARE(written.value("look").toObject().value("phase").toObject().value("g").toDouble(), 0.3);
        // The renderer gets every field.
        const RenderSettings r = doc::renderSettingsOf(s);
        QCOMPARE(r.shading, Shading::Volumetric);
        QCOMPARE(r.lights, s.lights);
        QCOMPARE(r.emission, 0.25f);
        // A default document writes none of them.
        const QJsonObject plain = doc::settings_fields::write(doc::Settings{});
        for (const char* key : {"shading", "lights", "ambient", "absorption", "phase", "emission"})
            QVERIFY2(!plain.value("look").toObject().contains(QLatin1String(key)), key);
    }
};

QTEST_GUILESS_MAIN(TestVolumetricShading)
#include "test_volumetric_shading.moc"
