// Issue 24, the viewport's final-look preview under Xvfb + Mesa: paused on a dense ball lit from
// +x, the viewport shows inside its export frame what the export's renderer draws for that frame
// at that size (bright on the lit side, dark on the far one), the picture follows an edit of the
// light (the shadow changes side), a turned 3D view shows the look through its own camera over the
// whole viewport, a playing viewport shows the reduced look, and View > Preview Final Look turns it
// off. With KEYSWARM_SCREENSHOT=file.png it saves a window grab of the howdy
// example (screenshot()).
#include "canvas.h"
#include "document/commands/light_commands.h"
#include "document/document.h"
#include "document/export_request.h"
#include "document/scene_builder.h"
#include "main_window.h"
#include "playback_controller.h"
#include "render/look_renderer.h"
#include "render/srgb.h"
#include "sim/world.h"
#include "viewport.h"

#include <QAction>
#include <QUndoStack>
#include <QtTest>
#include <cmath>

using namespace ks;

namespace {

render::Light fromSide(double x)
{
    render::Light light;
    light.kind = render::LightKind::Directional;
    light.direction = {x, 0.0, 0.0};
    return light;
}

/// 20000 dense white particles through a ball of radius 1 at the origin, still, lit from +x
/// (light travelling toward -x), in a square export frame 3 units tall.
doc::Scene litBall()
{
    doc::Scene scene;
    scene.settings.durationFrames = 20;
    scene.settings.width = 400;
    scene.settings.height = 400;
    scene.settings.viewHeight = 3.0;
    scene.settings.shading = render::Shading::Volumetric;
    scene.settings.lights = {fromSide(-1.0)};
    scene.settings.ambient = {0.02, 0.02, 0.02};
    doc::Source ball;
    ball.def.id = 1;
    ball.def.name = "ball";
    ball.def.count = 20000;
    ball.def.radius = 1.0;
    ball.def.size = 0.06;
    ball.def.color = sim::Vec4(1.0, 1.0, 1.0, 0.6);
    scene.sources.push_back(ball);
    return scene;
}

/// Mean linear brightness of the ball's left and right halves in an 8-bit sRGB picture of the
/// export frame (3 units tall): pixels within 0.8 of the centre and more than 0.1 off its middle.
std::pair<double, double> halves(const QImage& frame)
{
    const QImage image = frame.convertToFormat(QImage::Format_RGB32);
    const double ppu = image.height() / 3.0;
    double left = 0.0, right = 0.0;
    int nl = 0, nr = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const double sx = (x + 0.5 - image.width() / 2.0) / ppu;
            const double sy = (y + 0.5 - image.height() / 2.0) / ppu;
            if (sx * sx + sy * sy > 0.64 || std::fabs(sx) < 0.1)
                continue;
            const QRgb p = image.pixel(x, y);
            const double lum = (render::srgb8ToLinear(static_cast<std::uint8_t>(qRed(p))) +
                                render::srgb8ToLinear(static_cast<std::uint8_t>(qGreen(p))) +
                                render::srgb8ToLinear(static_cast<std::uint8_t>(qBlue(p)))) /
                               3.0;
            (sx < 0 ? left : right) += lum;
            (sx < 0 ? nl : nr) += 1;
        }
    return {left / std::max(nl, 1), right / std::max(nr, 1)};
}

} // namespace

class TestFinalLook : public QObject
{
    Q_OBJECT

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;

    ui::Viewport* viewport() const { return m_window->viewport(); }
    /// The preview as the viewport drew it (the framebuffer inside the export frame).
    QImage shownPreview() const { return viewport()->grabFramebuffer().copy(viewport()->finalLookRect()); }
    /// The shown preview is at least 3x brighter on the left (right) half than on the other.
    bool litFromTheLeft() const
    {
        const auto [left, right] = halves(shownPreview());
        return left >= 3.0 * right;
    }
    bool litFromTheRight() const
    {
        const auto [left, right] = halves(shownPreview());
        return right >= 3.0 * left;
    }
    bool showsFullLook() const
    {
        return viewport()->finalLook().status() == QStringLiteral("final look") &&
               !viewport()->finalLookRect().isEmpty();
    }

private slots:
    void init()
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        QVERIFY(viewport());
        m_window->document()->resetScene(litBall());
        m_window->playback()->pause();
        m_window->playback()->seek(5);
    }

    void cleanup()
    {
        m_window->document()->undoStack()->setClean();
        delete m_window;
        m_window = nullptr;
    }

    void pausedShowsTheExportRendererPicture()
    {
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && m_window->playback()->shownFrame() &&
                                     m_window->playback()->shownFrame()->frame == 5,
                                 60000);
        viewport()->repaint();
        const QImage shown = shownPreview();
        const QRect rect = viewport()->finalLookRect();
        QVERIFY2(rect.width() > 100, qPrintable(QString::number(rect.width())));
        const auto [left, right] = halves(shown);
        QVERIFY2(right >= 3.0 * left, qPrintable(QStringLiteral("lit %1, far %2").arg(right).arg(left)));

        // The export's renderer, on the document's own simulation, at the size on screen.
        const doc::Scene& scene = m_window->document()->scene();
        doc::ExportRequest request;
        request.size = rect.size();
        request.videoPath = QString();
        const render::ExportDef def = doc::exportDefOf(scene, request);
        sim::World world(doc::toSceneDef(scene, QDir::current()));
        world.advanceTo(world.def().grid.frameToStep(5));
        render::LookRenderer renderer;
        QString error;
        const QImage exported =
            renderer.render(def, render::ParticleView::fromBuffer(world.particles()), 5, &error)
                .convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!exported.isNull(), qPrintable(error));
        QCOMPARE(exported.size(), shown.size());
        // Inside the safe area's lines (the frame's outline is drawn over the picture).
        const QImage a = shown.convertToFormat(QImage::Format_RGB32);
        const int inset = rect.width() * 7 / 100;
        double sum = 0.0;
        int worst = 0, n = 0;
        for (int y = inset; y < a.height() - inset; ++y)
            for (int x = inset; x < a.width() - inset; ++x) {
                const QRgb p = a.pixel(x, y), q = exported.pixel(x, y);
                const int d = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                                        std::abs(qBlue(p) - qBlue(q))});
                worst = std::max(worst, d);
                sum += d;
                ++n;
            }
        qInfo("preview %dx%d: lit %.4f, far %.4f; against the export render mean %.3f, worst %d of 255",
              rect.width(), rect.height(), right, left, sum / n, worst);
        QVERIFY2(sum / n < 0.5 && worst <= 2,
                 qPrintable(QStringLiteral("mean %1, worst %2 of 255").arg(sum / n).arg(worst)));
    }

    /// KEYSWARM_SCREENSHOT=file.png: the howdy example paused on frame KEYSWARM_SCREENSHOT_FRAME
    /// (160) with its final look in the viewport and its light's gizmo on the canvas.
    void screenshot()
    {
        const QString shot = qEnvironmentVariable("KEYSWARM_SCREENSHOT");
        if (shot.isEmpty())
            QSKIP("KEYSWARM_SCREENSHOT is not set");
        QVERIFY(m_window->openExample(QStringLiteral("howdy")));
        m_window->playback()->pause();
        const int frame = qEnvironmentVariableIsSet("KEYSWARM_SCREENSHOT_FRAME")
                              ? qEnvironmentVariableIntValue("KEYSWARM_SCREENSHOT_FRAME")
                              : 160;
        m_window->playback()->seek(frame);
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && m_window->playback()->shownFrame() &&
                                     m_window->playback()->shownFrame()->frame == frame,
                                 240000);
        QTest::qWait(200);
        QVERIFY(m_window->grab().save(shot));
    }

    void followsAnEditOfTheLight()
    {
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook(), 60000);
        doc::Document* document = m_window->document();
        document->undoStack()->push(doc::ChangeLights::editLight(document, 0, fromSide(1.0))); // from -x now
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && litFromTheLeft(), 60000);
        document->undoStack()->undo();
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && litFromTheRight(), 60000);
    }

    /// A turned 3D view shows the look through its own camera, over the whole viewport: the
    /// export renderer's picture of the frame from that camera, held still.
    void aTurnedViewShowsTheLookThroughItsCamera()
    {
        // Frame 5, the frame rendered below for comparison, with its full look in the export frame.
        const auto onFrame5 = [this] {
            return m_window->playback()->shownFrame() && m_window->playback()->shownFrame()->frame == 5;
        };
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && onFrame5(), 60000);
        const QSize front = viewport()->finalLook().image().size();
        viewport()->camera().setOrientation(0.6, 0.3);
        viewport()->camera().setPerspective(true);
        // A paint hands the turned camera to the preview (each try paints, so none is missed);
        // the front view's picture is the square export frame's size, the turned view's the
        // whole viewport's: until it differs, the picture on screen is still the front view's.
        const auto paintedTurned = [&] {
            viewport()->repaint();
            return showsFullLook() && onFrame5() && viewport()->finalLook().image().size() != front;
        };
        QTRY_VERIFY_WITH_TIMEOUT(paintedTurned(), 60000);
        viewport()->repaint();
        const QRect rect = viewport()->finalLookRect();
        QCOMPARE(rect.size(), viewport()->grabFramebuffer().size()); // the whole viewport
        QVERIFY(viewport()->overlayText().contains(QStringLiteral("final look")));

        const doc::Scene& scene = m_window->document()->scene();
        doc::ExportRequest request;
        request.size = rect.size();
        request.videoPath = QString();
        render::ExportDef def = doc::exportDefOf(scene, request);
        def.camera.view3d = viewport()->camera().toCamera3D();
        def.cameraMotion = {};
        sim::World world(doc::toSceneDef(scene, QDir::current()));
        world.advanceTo(world.def().grid.frameToStep(5));
        render::LookRenderer renderer;
        QString error;
        const QImage exported =
            renderer.render(def, render::ParticleView::fromBuffer(world.particles()), 5, &error)
                .convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!exported.isNull(), qPrintable(error));
        const QImage shown = shownPreview().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(shown.size(), exported.size());
        // The export frame's outline and the canvas overlays are drawn over the picture: count
        // the pixels that differ instead of the worst one.
        int lit = 0, differ = 0;
        for (int y = 0; y < shown.height(); ++y)
            for (int x = 0; x < shown.width(); ++x) {
                const QRgb p = shown.pixel(x, y), q = exported.pixel(x, y);
                const int d = std::max({std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)),
                                        std::abs(qBlue(p) - qBlue(q))});
                differ += d > 2;
                lit += qGreen(q) > 32;
            }
        const double fraction = differ / (static_cast<double>(shown.width()) * shown.height());
        qInfo("turned view %dx%d: %d lit pixels; %.2f%% differ from the export renderer's by more than 2 of 255",
              shown.width(), shown.height(), lit, 100.0 * fraction);
        if (qEnvironmentVariableIsSet("KEYSWARM_TURNED_DUMP")) {
            shown.save(QStringLiteral("/tmp/turned_shown.png"));
            exported.save(QStringLiteral("/tmp/turned_exported.png"));
        }
        QVERIFY(lit > 1000); // the ball is there
        QVERIFY2(fraction < 0.02, qPrintable(QString::number(fraction)));

        // Back to the front view: the export frame again.
        viewport()->camera().setPerspective(false);
        viewport()->camera().setOrientation(0.0, 0.0);
        viewport()->repaint();
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook() && viewport()->finalLookRect().size() !=
                                                        viewport()->grabFramebuffer().size(),
                                 60000);
    }

    void aFrameZoomedFarInIsRenderedAtABoundedSize()
    {
        QCOMPARE(ui::FinalLook::pictureSize(QSize(590, 332)), QSize(590, 332)); // as on screen
        const QSize capped = ui::FinalLook::pictureSize(QSize(16000, 9000));
        QVERIFY(static_cast<double>(capped.width()) * capped.height() <= ui::FinalLook::kMaxPixels * 1.001);
        QVERIFY(std::abs(capped.width() / static_cast<double>(capped.height()) - 16.0 / 9.0) < 0.01);
    }

    void playingShowsTheReducedLookAndTheToggleTurnsItOff()
    {
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook(), 60000);
        m_window->playback()->play();
        QTRY_VERIFY_WITH_TIMEOUT(viewport()->finalLook().status() == QStringLiteral("final look (reduced)"),
                                 60000);
        QVERIFY(viewport()->overlayText().contains(QStringLiteral("final look (reduced)")));
        // Half the export frame's size on screen, drawn scaled up into it.
        viewport()->repaint();
        const QSize reduced = viewport()->finalLook().image().size();
        QVERIFY(viewport()->finalLook().imageIsReduced());
        const QSize onScreen = viewport()->finalLookRect().size();
        QVERIFY2(std::abs(reduced.width() - onScreen.width() / 2) <= 1 &&
                     std::abs(reduced.height() - onScreen.height() / 2) <= 1,
                 qPrintable(QStringLiteral("%1x%2 of %3x%4")
                                .arg(reduced.width())
                                .arg(reduced.height())
                                .arg(onScreen.width())
                                .arg(onScreen.height())));
        m_window->playback()->pause();
        QTRY_VERIFY_WITH_TIMEOUT(showsFullLook(), 60000);

        QAction* toggle = m_window->findChild<QAction*>(QStringLiteral("actionPreviewFinalLook"));
        QVERIFY(toggle && toggle->isChecked());
        toggle->trigger();
        QVERIFY(!viewport()->finalLook().enabled());
        viewport()->repaint();
        QVERIFY(viewport()->finalLookRect().isEmpty());
        QVERIFY(!viewport()->overlayText().contains(QStringLiteral("final look")));
    }
};

QTEST_MAIN(TestFinalLook)
#include "test_final_look.moc"
