// The viewport draws what the CPU export renderer draws: same camera mapping, sprite profile,
// blending and sRGB resolve. Runs under Xvfb + Mesa (llvmpipe), which offers GL 4.5 core.
#include "base/rng.h"
#include "particle_arrays.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "viewport.h"

#include <Eigen/Core>
#include <QAction>
#include <QMainWindow>
#include <QStatusBar>
#include <QtTest>
#include <cmath>
#include <numbers>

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

bool close(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance = 1e-12)
{
    return (a - b).cwiseAbs().maxCoeff() <= tolerance;
}

QAction* viewAction(const ui::Viewport& viewport, const QString& name)
{
    for (QAction* a : viewport.viewActions())
        if (a->objectName() == name)
            return a;
    return nullptr;
}

/// Lit pixels (brighter than `threshold` in red) along row `y`, from `x0` to `x1`: first, last.
std::pair<int, int> litSpan(const QImage& image, int y, int x0, int x1, int threshold = 40)
{
    int first = -1;
    int last = -1;
    for (int x = x0; x < x1; ++x) {
        if (qRed(image.pixel(x, y)) > threshold) {
            if (first < 0)
                first = x;
            last = x;
        }
    }
    return {first, last};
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
    void theDefaultViewIsTheFrontOrthographic();
    void axisViewsGiveTheKnownAxes();
    void dragsOrbitPanAndDolly();
    void ctrlDragOrbitsAndTheStatusBarSaysHow();
    void numpadKeysPickViewsAndProjection();
    void frameParticlesShowsThemAll();
    void perspectiveSpritesScaleWithDepth();
    void turnedViewsDrawFarToNear();
    void aSlowDisplayDrawsAnEvenSubset();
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

void TestViewport::theDefaultViewIsTheFrontOrthographic()
{
    ui::Viewport viewport;
    const ui::ViewCamera& camera = viewport.camera();
    QVERIFY(camera.isFrontOrthographic());
    // Exactly the 2D mapping: no rounding from the rotation in the default view.
    QCOMPARE(camera.right(), Eigen::Vector3d(1.0, 0.0, 0.0));
    QCOMPARE(camera.up(), Eigen::Vector3d(0.0, 1.0, 0.0));
    QCOMPARE(camera.back(), Eigen::Vector3d(0.0, 0.0, 1.0));
    QVERIFY(!viewAction(viewport, QStringLiteral("actionViewPerspective"))->isChecked());
    // z does not move a particle in the 2D view.
    const QSize widget(400, 300);
    QPointF atZero;
    QPointF atFar;
    QVERIFY(camera.project({0.3, -0.2, 0.0}, widget, &atZero));
    QVERIFY(camera.project({0.3, -0.2, -5.0}, widget, &atFar));
    QCOMPARE(atZero, atFar);
    QCOMPARE(atZero, camera.sceneToWidget(QPointF(0.3, -0.2), widget));
}

void TestViewport::axisViewsGiveTheKnownAxes()
{
    ui::ViewCamera camera;
    camera.setAxisView(ui::AxisView::Top); // looking down -y, the far side (-z) at the top
    QVERIFY(close(camera.right(), {1, 0, 0}));
    QVERIFY(close(camera.up(), {0, 0, -1}));
    QVERIFY(close(camera.back(), {0, 1, 0}));
    camera.setAxisView(ui::AxisView::Side); // from +x looking down -x, the far side (-z) on the right
    QVERIFY(close(camera.right(), {0, 0, -1}));
    QVERIFY(close(camera.up(), {0, 1, 0}));
    QVERIFY(close(camera.back(), {1, 0, 0}));
    camera.setAxisView(ui::AxisView::Front);
    QCOMPARE(camera.back(), Eigen::Vector3d(0, 0, 1));

    // Camera space of a known point in the side view, and its pixel: -z shows right of centre.
    camera.setAxisView(ui::AxisView::Side);
    camera.setTarget({0, 0, 0});
    camera.setViewHeight(2.0);
    QVERIFY(close(camera.toView({0.5, 0.25, -0.75}), {0.75, 0.25, 0.5}));
    QPointF pixel;
    QVERIFY(camera.project({0.5, 0.25, -0.75}, QSize(400, 200), &pixel));
    QVERIFY(std::abs(pixel.x() - (200 + 0.75 * 100)) < 1e-9);
    QVERIFY(std::abs(pixel.y() - (100 - 0.25 * 100)) < 1e-9);

    // Perspective: the eye stands where the target plane shows viewHeight; a point halfway to the
    // eye appears twice as far from the centre.
    camera.setAxisView(ui::AxisView::Front);
    camera.setPerspective(true);
    camera.setFieldOfView(90.0);
    QVERIFY(std::abs(camera.distance() - 1.0) < 1e-12);
    QVERIFY(close(camera.eye(), {0, 0, 1}));
    QVERIFY(camera.project({0.5, 0.0, 0.0}, QSize(200, 200), &pixel));
    QVERIFY(std::abs(pixel.x() - 150.0) < 1e-9);
    QVERIFY(camera.project({0.5, 0.0, 0.5}, QSize(200, 200), &pixel));
    QVERIFY(std::abs(pixel.x() - 200.0) < 1e-9);
    QVERIFY(!camera.project({0.0, 0.0, 1.5}, QSize(200, 200), &pixel)); // behind the eye
    camera.setFieldOfView(std::nan(""));
    camera.setFieldOfView(500.0);
    QVERIFY(camera.fieldOfView() > 0.0 && camera.fieldOfView() < 180.0);
}

void TestViewport::dragsOrbitPanAndDolly()
{
    ui::Viewport viewport;
    viewport.resize(400, 300);
    viewport.setOverlayVisible(false);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.fitTo(QRectF(-1.0, -1.0, 2.0, 2.0));
    const ui::ViewCamera& camera = viewport.camera();
    const int h = viewport.height();
    const QPoint start(100, 100);

    // Middle-drag across half the height: a quarter turn, the eye moving left around the target.
    QTest::mousePress(&viewport, Qt::MiddleButton, {}, start);
    QTest::mouseMove(&viewport, start + QPoint(h / 2, 0));
    QTest::mouseRelease(&viewport, Qt::MiddleButton, {}, start + QPoint(h / 2, 0));
    QVERIFY2(std::abs(camera.yaw() + std::numbers::pi / 2 * (h / 2) * 2.0 / h) < 1e-12,
             qPrintable(QString::number(camera.yaw())));
    QVERIFY(std::abs(camera.pitch()) < 1e-12);
    QVERIFY(!camera.isFrontOrthographic());

    // Alt+left-drag down a quarter of the height: tilted to look from above by 45 degrees.
    viewport.setAxisView(ui::AxisView::Front);
    QTest::mousePress(&viewport, Qt::LeftButton, Qt::AltModifier, start);
    QTest::mouseMove(&viewport, start + QPoint(0, h / 4));
    QTest::mouseRelease(&viewport, Qt::LeftButton, Qt::AltModifier, start + QPoint(0, h / 4));
    QVERIFY(std::abs(camera.pitch() - std::numbers::pi * (h / 4) / h) < 1e-12);
    QVERIFY(std::abs(camera.yaw()) < 1e-12);
    QVERIFY(camera.back().y() > 0.0); // the eye is above the target

    // Shift+middle-drag pans along the turned view's own axes; the orientation stays.
    const Eigen::Vector3d before = camera.target();
    const double upp = camera.unitsPerPixel(viewport.size());
    const double pitch = camera.pitch();
    QTest::mousePress(&viewport, Qt::MiddleButton, Qt::ShiftModifier, start);
    QTest::mouseMove(&viewport, start + QPoint(40, 0));
    QTest::mouseRelease(&viewport, Qt::MiddleButton, Qt::ShiftModifier, start + QPoint(40, 0));
    QVERIFY(close(camera.target(), before - camera.right() * 40 * upp, 1e-9));
    QCOMPARE(camera.pitch(), pitch);

    // Alt+right-drag up dollies in toward the target.
    const double height = camera.viewHeight();
    const Eigen::Vector3d target = camera.target();
    QTest::mousePress(&viewport, Qt::RightButton, Qt::AltModifier, start);
    QTest::mouseMove(&viewport, start + QPoint(0, -50));
    QTest::mouseRelease(&viewport, Qt::RightButton, Qt::AltModifier, start + QPoint(0, -50));
    QVERIFY(std::abs(camera.viewHeight() - height / std::exp(0.5)) < 1e-9);
    QVERIFY(close(camera.target(), target, 1e-9));

    if (!qEnvironmentVariableIsEmpty("KEYSWARM_TEST_DUMP")) {
        viewport.setFrame(ui::SpriteFrame::fromView(makeCloud(3000).view(), 0, false));
        viewport.camera().setOrientation(-0.6, 0.4);
        viewport.setPerspective(true);
        viewport.frameParticles();
        viewport.grabFramebuffer().save(QStringLiteral("viewport_orbited.png"));
    }
}

void TestViewport::ctrlDragOrbitsAndTheStatusBarSaysHow()
{
    // Alt+drag belongs to the window manager on most desktops (it moves the window), so the view
    // orbits with Ctrl+left-drag (and middle-drag) too, and says so where an artist looks.
    QMainWindow window;
    auto* viewport = new ui::Viewport;
    viewport->setOverlayVisible(false);
    window.setCentralWidget(viewport);
    window.statusBar()->showMessage(QStringLiteral("ready"));
    window.resize(420, 340);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.activateWindow(); // focus needs the active window (Xvfb has no window manager)
    QVERIFY(QTest::qWaitForWindowActive(&window));
    viewport->fitTo(QRectF(-1.0, -1.0, 2.0, 2.0));
    const ui::ViewCamera& camera = viewport->camera();
    const int h = viewport->height();
    const QPoint start(100, 100);

    // The pointer coming over the viewport: the status bar tells the controls (its status tip).
    QTest::mouseMove(window.statusBar(), QPoint(5, 5));
    window.statusBar()->showMessage(QStringLiteral("ready"));
    QTest::mouseMove(viewport, start);
    QTRY_VERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("Ctrl+left-drag to orbit")),
                 qPrintable(window.statusBar()->currentMessage()));
    // A click gives it focus, and says it again.
    window.statusBar()->showMessage(QStringLiteral("ready"));
    QTest::mouseClick(viewport, Qt::LeftButton, {}, start);
    QTRY_VERIFY(viewport->hasFocus());
    QVERIFY2(window.statusBar()->currentMessage().contains(QStringLiteral("Ctrl+left-drag to orbit")),
             qPrintable(window.statusBar()->currentMessage()));
    QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("middle-drag")));

    // Ctrl+left-drag right across half the height: a quarter turn, as middle-drag does.
    QVERIFY(camera.isFrontOrthographic());
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ControlModifier, start);
    QTest::mouseMove(viewport, start + QPoint(h / 2, 0));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ControlModifier, start + QPoint(h / 2, 0));
    QVERIFY2(std::abs(camera.yaw() + std::numbers::pi / 2 * (h / 2) * 2.0 / h) < 1e-12,
             qPrintable(QString::number(camera.yaw())));
    QVERIFY(!camera.isFrontOrthographic());
    // Down a quarter of the height: tilted to look from above.
    viewport->setAxisView(ui::AxisView::Front);
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ControlModifier, start);
    QTest::mouseMove(viewport, start + QPoint(0, h / 4));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ControlModifier, start + QPoint(0, h / 4));
    QVERIFY(std::abs(camera.pitch() - std::numbers::pi * (h / 4) / h) < 1e-12);
    QVERIFY(camera.back().y() > 0.0);

    // Ctrl+right-drag up dollies in; a plain drag still pans.
    const double height = camera.viewHeight();
    QTest::mousePress(viewport, Qt::RightButton, Qt::ControlModifier, start);
    QTest::mouseMove(viewport, start + QPoint(0, -50));
    QTest::mouseRelease(viewport, Qt::RightButton, Qt::ControlModifier, start + QPoint(0, -50));
    QVERIFY(std::abs(camera.viewHeight() - height / std::exp(0.5)) < 1e-9);
    const double pitch = camera.pitch();
    const Eigen::Vector3d before = camera.target();
    QTest::mousePress(viewport, Qt::LeftButton, {}, start);
    QTest::mouseMove(viewport, start + QPoint(30, 0));
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, start + QPoint(30, 0));
    QCOMPARE(camera.pitch(), pitch);
    QVERIFY((camera.target() - before).norm() > 0.0);
}

void TestViewport::numpadKeysPickViewsAndProjection()
{
    ui::Viewport viewport;
    viewport.resize(320, 240);
    viewport.show();
    viewport.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&viewport)); // shortcuts go to the active window
    QTest::keyClick(&viewport, Qt::Key_7, Qt::KeypadModifier);
    QVERIFY(close(viewport.camera().back(), {0, 1, 0}));
    QTest::keyClick(&viewport, Qt::Key_3, Qt::KeypadModifier);
    QVERIFY(close(viewport.camera().back(), {1, 0, 0}));
    QTest::keyClick(&viewport, Qt::Key_5, Qt::KeypadModifier);
    QVERIFY(viewport.camera().isPerspective());
    QVERIFY(viewAction(viewport, QStringLiteral("actionViewPerspective"))->isChecked());
    QTest::keyClick(&viewport, Qt::Key_5, Qt::KeypadModifier);
    QVERIFY(!viewport.camera().isPerspective());
    QTest::keyClick(&viewport, Qt::Key_1, Qt::KeypadModifier);
    QVERIFY(viewport.camera().isFrontOrthographic());
}

void TestViewport::frameParticlesShowsThemAll()
{
    ui::Viewport viewport;
    viewport.resize(400, 300);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    // A cloud far from the origin and deep in z, seen from a turned perspective view.
    Cloud cloud;
    for (int i = 0; i < 64; ++i)
        cloud.add(10.0f + (i % 4), -3.0f + (i / 4 % 4), 0.01f, 1, 1, 1, 1, -20.0f + (i / 16) * 2.0f);
    viewport.setFrame(ui::SpriteFrame::fromView(cloud.view(), 0, false));
    viewport.camera().setOrientation(0.7, -0.3);
    viewport.setPerspective(true);
    viewport.frameParticles();
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const ui::SpriteInstance& s : viewport.frame()->sprites) {
        QPointF pixel;
        QVERIFY(viewport.camera().project({s.x, s.y, s.z}, viewport.size(), &pixel));
        minX = std::min(minX, pixel.x());
        maxX = std::max(maxX, pixel.x());
        minY = std::min(minY, pixel.y());
        maxY = std::max(maxY, pixel.y());
    }
    QVERIFY(minX >= 0 && maxX <= viewport.width() && minY >= 0 && maxY <= viewport.height());
    // Framed, not lost in a corner: the cloud spans a good part of the view.
    QVERIFY2(std::max((maxX - minX) / viewport.width(), (maxY - minY) / viewport.height()) > 0.4,
             qPrintable(QStringLiteral("%1 x %2").arg(maxX - minX).arg(maxY - minY)));
    QVERIFY(close(viewport.camera().target(), {11.5, -1.5, -17.0}, 0.02));
}

void TestViewport::perspectiveSpritesScaleWithDepth()
{
    render::RenderSettings settings;
    settings.background = {0.0f, 0.0f, 0.0f, 1.0f};
    settings.blend = render::BlendMode::Additive;
    ui::Viewport viewport;
    viewport.resize(320, 240);
    viewport.setRenderSettings(settings);
    viewport.setOverlayVisible(false);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.fitTo(QRectF(-1.0, -1.0, 2.0, 2.0));
    viewport.setPerspective(true);
    const double d = viewport.camera().distance();
    // Two equal particles, the second halfway to the eye: twice as large, twice as far out.
    Cloud cloud;
    cloud.add(-0.5f, 0.0f, 0.05f, 1, 1, 1, 1, 0.0f);
    cloud.add(0.25f, 0.0f, 0.05f, 1, 1, 1, 1, static_cast<float>(d / 2));
    viewport.setFrame(ui::SpriteFrame::fromView(cloud.view(), 0, false));
    const QImage image = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    if (!qEnvironmentVariableIsEmpty("KEYSWARM_TEST_DUMP"))
        image.save(QStringLiteral("viewport_perspective.png"));
    const double dpr = viewport.devicePixelRatioF();
    const int row = static_cast<int>(image.height() / 2);
    const int mid = image.width() / 2;
    const auto [a0, a1] = litSpan(image, row, 0, mid);
    const auto [b0, b1] = litSpan(image, row, mid, image.width());
    QVERIFY(a0 >= 0 && b0 >= 0);
    QPointF pa;
    QPointF pb;
    QVERIFY(viewport.camera().project({-0.5, 0.0, 0.0}, viewport.size(), &pa));
    QVERIFY(viewport.camera().project({0.25, 0.0, d / 2}, viewport.size(), &pb));
    const double centre = 0.5 * viewport.width();
    QVERIFY(std::abs((pb.x() - centre) + (pa.x() - centre)) < 1e-9); // 0.25 at half depth shows as 0.5
    QVERIFY2(std::abs(0.5 * (a0 + a1 + 1) - pa.x() * dpr) <= 1.0, qPrintable(QString::number(a0)));
    QVERIFY2(std::abs(0.5 * (b0 + b1 + 1) - pb.x() * dpr) <= 1.0, qPrintable(QString::number(b0)));
    const double ratio = static_cast<double>(b1 - b0 + 1) / (a1 - a0 + 1);
    qInfo("lit widths %d and %d px", a1 - a0 + 1, b1 - b0 + 1);
    QVERIFY2(ratio > 1.7 && ratio < 2.3, qPrintable(QString::number(ratio)));

    // Orthographic: depth changes neither size nor place.
    viewport.setPerspective(false);
    const QImage flat = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    const auto [c0, c1] = litSpan(flat, row, 0, mid);
    const auto [e0, e1] = litSpan(flat, row, mid, flat.width());
    QCOMPARE(c1 - c0, e1 - e0);
}

void TestViewport::turnedViewsDrawFarToNear()
{
    std::vector<ui::SpriteInstance> sprites(4);
    const float xs[] = {0.5f, -1.0f, 2.0f, -1.0f};
    for (int i = 0; i < 4; ++i) {
        sprites[i].x = xs[i];
        sprites[i].r = static_cast<float>(i); // tags the original index
    }
    // Side view (back = +x): the farthest is the most negative x; equal depths keep their order.
    const auto sorted = ui::inViewDepthOrder(sprites, 1.0, 0.0, 0.0);
    QCOMPARE(sorted.size(), std::size_t(4));
    QCOMPARE(sorted[0].r, 1.0f);
    QCOMPARE(sorted[1].r, 3.0f);
    QCOMPARE(sorted[2].r, 0.0f);
    QCOMPARE(sorted[3].r, 2.0f);
}

void TestViewport::aSlowDisplayDrawsAnEvenSubset()
{
    ui::Viewport viewport;
    viewport.resize(400, 300);
    viewport.show();
    QVERIFY(QTest::qWaitForWindowExposed(&viewport));
    viewport.fitTo(QRectF(-1.2, -1.0, 2.4, 2.0));
    // A budget no paint meets: the subset shrinks to its minimum, 200,000 / 4 >= 30,000 sprites.
    viewport.setPaintBudget(1e-6);
    const std::size_t n = 200'000;
    viewport.setFrame(ui::SpriteFrame::fromView(makeCloud(n).view(), 0, false));
    QTRY_COMPARE_WITH_TIMEOUT(viewport.drawnSprites(), n / 4, 60000);
    QCOMPARE(viewport.displayStride(), std::size_t{4});
    QVERIFY2(viewport.overlayText().contains(QStringLiteral("drawing 1 in 4")), qPrintable(viewport.overlayText()));
    // Every 4th particle of the frame's order: the whole ring still shows, in every quadrant.
    const QImage subset = viewport.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    for (const QPoint quadrant : {QPoint(0, 0), QPoint(1, 0), QPoint(0, 1), QPoint(1, 1)}) {
        int lit = 0;
        for (int y = quadrant.y() * 150; y < (quadrant.y() + 1) * 150; ++y)
            for (int x = quadrant.x() * 200; x < (quadrant.x() + 1) * 200; ++x)
                lit += qRed(subset.pixel(x, y)) > 40 ? 1 : 0;
        QVERIFY2(lit > 2000, qPrintable(QStringLiteral("%1 lit pixels in quadrant %2, %3")
                                            .arg(lit)
                                            .arg(quadrant.x())
                                            .arg(quadrant.y())));
    }
    // View > Draw Every Particle: all of them, however slow.
    QAction* every = viewAction(viewport, QStringLiteral("actionDrawEveryParticle"));
    QVERIFY(every && every->isCheckable());
    every->trigger();
    QCOMPARE(viewport.displayLimit(), ui::Viewport::DisplayLimit::AllParticles);
    QTRY_COMPARE_WITH_TIMEOUT(viewport.drawnSprites(), n, 60000);
    QVERIFY(!viewport.overlayText().contains(QStringLiteral("drawing 1 in")));
    // A small frame is never thinned, even on the slowest display.
    every->trigger();
    viewport.setFrame(ui::SpriteFrame::fromView(makeCloud(3000).view(), 1, false));
    QTRY_COMPARE_WITH_TIMEOUT(viewport.drawnSprites(), std::size_t{3000}, 60000);
    QTest::qWait(200);
    QCOMPARE(viewport.drawnSprites(), std::size_t{3000});
}

QTEST_MAIN(TestViewport)
#include "test_viewport.moc"
