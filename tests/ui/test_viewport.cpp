// The viewport draws what the CPU export renderer draws: same camera mapping, sprite profile,
// blending and sRGB resolve. Runs under Xvfb + Mesa (llvmpipe), which offers GL 4.5 core.
#include "particle_arrays.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "base/rng.h"
#include "viewport.h"

#include <QtTest>
#include <cmath>

using namespace ks;

namespace {

using Cloud = testing::ParticleArrays;

/// A deterministic ring of smoke: enough overlap to exercise blending, some sub-pixel sprites.
Cloud makeCloud(std::size_t n)
{
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        const float u = sim::uniform(7, i, sim::RandomPurpose::SourcePosition, 0);
        const float v = sim::uniform(7, i, sim::RandomPurpose::SourcePosition, 1);
        const float angle = 6.2831853f * u;
        const float radius = 0.5f + 0.35f * v;
        c.x.push_back(radius * std::cos(angle) + 0.1f);
        c.y.push_back(radius * std::sin(angle) * 0.8f);
        c.z.push_back(sim::uniform(7, i, sim::RandomPurpose::SourcePosition, 2));
        c.r.push_back(0.9f);
        c.g.push_back(0.5f + 0.5f * v);
        c.b.push_back(0.3f + 0.6f * u);
        c.a.push_back(0.35f);
        c.size.push_back(0.005f + 0.03f * sim::uniform(7, i, sim::RandomPurpose::SourceAttribute, 0));
        c.id.push_back(static_cast<std::uint32_t>(i));
    }
    return c;
}

struct Difference
{
    double mean = 0.0;
    int max = 0;
    double litFraction = 0.0; // pixels of the reference brighter than the background
};

Difference compare(const QImage& glImage, const QImage& cpuImage)
{
    const QImage a = glImage.convertToFormat(QImage::Format_RGB32);
    const QImage b = cpuImage.convertToFormat(QImage::Format_RGB32);
    Difference d;
    std::int64_t sum = 0;
    std::int64_t lit = 0;
    const QRgb bg = b.pixel(0, 0);
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb pa = a.pixel(x, y);
            const QRgb pb = b.pixel(x, y);
            const int diffs[] = {std::abs(qRed(pa) - qRed(pb)), std::abs(qGreen(pa) - qGreen(pb)),
                                 std::abs(qBlue(pa) - qBlue(pb))};
            for (int v : diffs) {
                sum += v;
                d.max = std::max(d.max, v);
            }
            if (pb != bg)
                ++lit;
        }
    }
    d.mean = static_cast<double>(sum) / (3.0 * a.width() * a.height());
    d.litFraction = static_cast<double>(lit) / (a.width() * a.height());
    return d;
}

} // namespace

class TestViewport : public QObject
{
    Q_OBJECT

private slots:
    void matchesCpuRenderer_data();
    void matchesCpuRenderer();
    void panAndZoomKeepTheSceneUnderTheCursor();
    void theExportFrameIsDrawnAndOutsideDimmed();
};

void TestViewport::matchesCpuRenderer_data()
{
    QTest::addColumn<int>("blend");
    QTest::newRow("additive") << static_cast<int>(render::BlendMode::Additive);
    QTest::newRow("alpha") << static_cast<int>(render::BlendMode::Alpha);
}

void TestViewport::matchesCpuRenderer()
{
    QFETCH(int, blend);
    QString why;
    if (!ui::Viewport::openGl33Available(&why))
        QFAIL(qPrintable(QStringLiteral("no GL 3.3 on this display: ") + why));

    const Cloud cloud = makeCloud(3000);
    render::RenderSettings settings;
    settings.background = {0.02f, 0.03f, 0.05f, 1.0f};
    settings.blend = static_cast<render::BlendMode>(blend);
    settings.threads = 1;

    ui::Viewport viewport;
    viewport.resize(320, 240);
    viewport.setRenderSettings(settings);
    viewport.setOverlayVisible(false);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.fitTo(QRectF(-1.0, -1.0, 2.0, 2.0));
    const bool backToFront = settings.blend == render::BlendMode::Alpha;
    viewport.setFrame(ui::SpriteFrame::fromView(cloud.view(), 12, backToFront));
    const QImage glImage = viewport.grabFramebuffer();
    QVERIFY2(viewport.unavailableReason().isEmpty(), qPrintable(viewport.unavailableReason()));
    QVERIFY(!glImage.isNull());

    render::SplatRenderer cpu(settings);
    QString error;
    const QImage cpuImage = cpu.render(cloud.view(), viewport.renderCamera(), &error);
    QVERIFY2(error.isEmpty(), qPrintable(error));
    QCOMPARE(cpuImage.size(), glImage.size());

    const Difference d = compare(glImage, cpuImage);
    if (!qEnvironmentVariableIsEmpty("KEYSWARM_TEST_DUMP")) {
        glImage.save(QStringLiteral("viewport_gl_%1.png").arg(blend));
        cpuImage.save(QStringLiteral("viewport_cpu_%1.png").arg(blend));
    }
    qInfo("mean |diff| %.3f, max %d, lit %.1f%%", d.mean, d.max, d.litFraction * 100.0);
    QVERIFY2(d.litFraction > 0.05, "the reference frame is nearly empty: the test would prove nothing");
    // Half-float accumulation and GPU pow() against the CPU's float and sRGB table: a couple of
    // level or two at most (measured: mean 0.016, max 1 on llvmpipe).
    QVERIFY2(d.mean < 0.5, qPrintable(QString::number(d.mean)));
    QVERIFY2(d.max <= 4, qPrintable(QString::number(d.max)));

    // And the frame is not just the background: the GL frame itself has particles.
    QImage blank(glImage.size(), QImage::Format_RGB32);
    blank.fill(glImage.convertToFormat(QImage::Format_RGB32).pixel(0, 0));
    const Difference fromBlank = compare(glImage, blank);
    QVERIFY(fromBlank.mean > 1.0);
}

void TestViewport::panAndZoomKeepTheSceneUnderTheCursor()
{
    ui::ViewCamera camera;
    const QSize widget(400, 300);
    camera.fit(QRectF(-2, -1, 4, 2), widget, 0.0);
    const QPointF cursor(100, 80);
    const QPointF before = camera.widgetToScene(cursor, widget);
    camera.zoomAt(cursor, 2.0, widget);
    const QPointF after = camera.widgetToScene(cursor, widget);
    QVERIFY(std::abs(before.x() - after.x()) < 1e-9 && std::abs(before.y() - after.y()) < 1e-9);
    QVERIFY(std::abs(camera.viewHeight() - 1.5) < 1e-12); // 4x2 fitted in 4:3 is 3 tall; 2x zoom
    // Pixel <-> scene round trip, y up in the scene.
    const QPointF pixel = camera.sceneToWidget(QPointF(0.5, 0.5), widget);
    const QPointF back = camera.widgetToScene(pixel, widget);
    QVERIFY(std::abs(back.x() - 0.5) < 1e-9 && std::abs(back.y() - 0.5) < 1e-9);
    QVERIFY(camera.sceneToWidget(QPointF(0, 1), widget).y() <
            camera.sceneToWidget(QPointF(0, 0), widget).y());
    camera.zoomAt(cursor, std::nan(""), widget);
    QVERIFY(std::isfinite(camera.viewHeight()));
}

void TestViewport::theExportFrameIsDrawnAndOutsideDimmed()
{
    QString why;
    if (!ui::Viewport::openGl33Available(&why))
        QFAIL(qPrintable(QStringLiteral("no GL 3.3 on this display: ") + why));
    render::RenderSettings settings;
    settings.background = {0.5f, 0.5f, 0.5f, 1.0f}; // mid grey: dimming shows
    ui::Viewport viewport;
    viewport.resize(400, 200);
    viewport.setRenderSettings(settings);
    viewport.setOverlayVisible(false);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    // A 16:9 frame shown in a 2:1 view with room around it.
    const QRectF frame(-0.8, -0.45, 1.6, 0.9);
    viewport.fitTo(QRectF(-1.0, -0.5, 2.0, 1.0));
    viewport.setExportFrame(frame);
    const QImage image = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    if (!qEnvironmentVariableIsEmpty("KEYSWARM_TEST_DUMP"))
        image.save(QStringLiteral("viewport_export_frame.png"));
    const double dpr = viewport.devicePixelRatioF();
    const auto px = [&](QPointF scene) {
        const QPointF w = viewport.camera().sceneToWidget(scene, viewport.size()) * dpr;
        return image.pixelColor(w.toPoint());
    };
    const QColor inside = px(QPointF(0.0, 0.0));
    const QColor outside = px(QPointF(-0.9, 0.0)); // left of the frame
    QVERIFY2(outside.lightness() + 20 < inside.lightness(),
             qPrintable(QStringLiteral("%1 vs %2").arg(outside.name(), inside.name())));
    // The frame's edge and the safe area (90%) are drawn lighter than the grey inside.
    const QPointF edge = viewport.camera().sceneToWidget(frame.topLeft(), viewport.size()) * dpr;
    const QPointF safe =
        viewport.camera().sceneToWidget(QPointF(frame.left() + frame.width() * 0.05, 0.0), viewport.size()) *
        dpr;
    bool edgeLit = false;
    bool safeLit = false;
    for (int dx = -1; dx <= 1; ++dx) {
        edgeLit |=
            image.pixelColor(int(edge.x()) + dx, int(std::lround(viewport.height() * dpr / 2))).lightness() >
            inside.lightness() + 10;
        for (int dy = -4; dy <= 4; ++dy) // the safe area is dashed
            safeLit |= image.pixelColor(int(safe.x()) + dx, int(safe.y()) + dy).lightness() >
                       inside.lightness() + 10;
    }
    QVERIFY(edgeLit);
    QVERIFY(safeLit);
}

QTEST_MAIN(TestViewport)
#include "test_viewport.moc"
