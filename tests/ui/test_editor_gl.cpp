// The editor as a user first sees it, under Xvfb + Mesa: the default scene (howdy) opens already
// playing in the GL viewport. With KEYSWARM_SCREENSHOT=file.png it also saves a window grab
// (the README screenshot comes from here); KEYSWARM_SCREENSHOT_EXAMPLE=name shows that example
// instead, KEYSWARM_SCREENSHOT_DARK=1 runs in a dark Fusion palette (with QT_SCALE_FACTOR=2 for
// HiDPI), for looking at the colours.
#include "canvas.h"
#include "document/document.h"
#include "inspector.h"
#include "item_selection.h"
#include "key_button.h"
#include "editor_app.h"
#include "main_window.h"
#include "playback_controller.h"
#include "sim/auto_handles.h"
#include "timeline.h"
#include "viewport.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QPushButton>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

class TestEditorGl : public QObject
{
    Q_OBJECT

private slots:
    void opensOnTheDefaultScenePlaying();
    void aColdJumpShowsProgressAndPausedSaysSo();
    void anOrbitedViewBecomesTheRenderCameraInOneUndoStep();
    void theCameraIsKeyedFromTheViewAndItsKeysRemoved();
    void cameraKeysFromTheViewMenuAreSmooth();
    void aSelectedMeshIsGhostedAndFramed();
};

void TestEditorGl::opensOnTheDefaultScenePlaying()
{
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openDefaultScene();
    QVERIFY(window.playback()->isPlaying());
    QVERIFY(window.viewport());
    QVERIFY(!window.document()->scene().keyframes.empty());
    QVERIFY(window.windowTitle().contains(QStringLiteral("howdy")));
    // Playing: the playhead moves on its own.
    QTRY_VERIFY_WITH_TIMEOUT(window.playback()->currentFrame() > 3, 30000);
    const int particles = window.playback()->shownFrame()
                              ? static_cast<int>(window.playback()->shownFrame()->sprites.size())
                              : 0;
    QVERIFY(particles > 1000);

    const QString shot = qEnvironmentVariable("KEYSWARM_SCREENSHOT");
    if (!shot.isEmpty()) {
        const QString example = qEnvironmentVariable("KEYSWARM_SCREENSHOT_EXAMPLE");
        if (!example.isEmpty())
            QVERIFY(window.openExample(example));
        // Show an obstacle selected (its handles on the canvas, its fields in the inspector).
        if (!window.document()->scene().obstacles.empty())
            window.canvas()->select(ui::Canvas::Selection{doc::ItemKind::Obstacle,
                                                          window.document()->scene().obstacles[0].def.id});
        window.playback()->pause();
        const int frame = qEnvironmentVariableIntValue("KEYSWARM_SCREENSHOT_FRAME");
        window.playback()->seek(frame > 0 ? frame : 150);
        QTRY_VERIFY_WITH_TIMEOUT(window.playback()->shownFrame() && window.playback()->shownFrame()->frame ==
                                                                        window.playback()->currentFrame(),
                                 60000);
        QTest::qWait(300);
        QVERIFY(window.grab().save(shot));
    }
    window.document()->undoStack()->setClean();
}

void TestEditorGl::aColdJumpShowsProgressAndPausedSaysSo()
{
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openExample(QStringLiteral("howdy")));
    ui::Viewport* viewport = window.viewport();
    QVERIFY(viewport);
    ui::PlaybackController* playback = window.playback();
    QTRY_VERIFY_WITH_TIMEOUT(playback->shownFrame() && playback->shownFrame()->frame == 0, 60000);
    QVERIFY2(viewport->overlayText().startsWith(QStringLiteral("paused")),
             qPrintable(viewport->overlayText()));
    QVERIFY(viewport->exportFrame().isValid());

    // Nothing cached near frame 200: while it is simulated the viewport says so, and the frame it
    // still shows is never the one asked for.
    QStringList seen;
    bool passedOff = false;
    connect(playback, &ui::PlaybackController::simulating, this, [&](int reached, int target) {
        seen << viewport->overlayText();
        passedOff |= !viewport->isShowingProgress() || reached >= target ||
                     (viewport->frame() && viewport->frame()->frame == target);
    });
    playback->seek(200);
    QTRY_VERIFY_WITH_TIMEOUT(playback->shownFrame() && playback->shownFrame()->frame == 200, 120000);
    QVERIFY(!seen.isEmpty());
    QVERIFY2(seen.first().contains(QStringLiteral("simulating frame")) &&
                 seen.first().contains(QStringLiteral("of 200")),
             qPrintable(seen.first()));
    QVERIFY(!passedOff);
    QVERIFY(!viewport->isShowingProgress());
    QVERIFY(!viewport->overlayText().contains(QStringLiteral("simulating")));

    playback->play();
    QTRY_VERIFY_WITH_TIMEOUT(viewport->overlayText().startsWith(QStringLiteral("playing")), 30000);
    playback->pause();
    QTRY_VERIFY_WITH_TIMEOUT(viewport->overlayText().startsWith(QStringLiteral("paused")), 30000);
    window.document()->undoStack()->setClean();
}

void TestEditorGl::anOrbitedViewBecomesTheRenderCameraInOneUndoStep()
{
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openDefaultScene();
    window.playback()->pause();
    QVERIFY(window.viewport());
    QVERIFY(window.viewport()->camera().isFrontOrthographic()); // a document opens in the 2D view
    QVERIFY(!window.document()->scene().settings.camera);
    ui::Viewport* viewport = window.viewport();
    const QPoint start(viewport->width() / 2, viewport->height() / 2);
    QTest::mousePress(viewport, Qt::MiddleButton, {}, start);
    QTest::mouseMove(viewport, start + QPoint(60, 40));
    QTest::mouseRelease(viewport, Qt::MiddleButton, {}, start + QPoint(60, 40));
    QVERIFY(!viewport->camera().isFrontOrthographic());
    viewport->setPerspective(true);

    QAction* use = window.findChild<QAction*>(QStringLiteral("actionUseViewAsCamera"));
    QVERIFY(use);
    const int steps = window.document()->undoStack()->count();
    use->trigger();
    QCOMPARE(window.document()->undoStack()->count(), steps + 1);
    const auto& camera = window.document()->scene().settings.camera;
    QVERIFY(camera);
    QVERIFY((camera->position - viewport->camera().eye()).norm() < 1e-9);
    QCOMPARE(camera->projection, render::Projection::Perspective);
    QVERIFY(camera->validate().isEmpty());
    window.document()->undoStack()->undo();
    QVERIFY(!window.document()->scene().settings.camera);
}

void TestEditorGl::theCameraIsKeyedFromTheViewAndItsKeysRemoved()
{
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openDefaultScene();
    window.playback()->pause();
    ui::Viewport* viewport = window.viewport();
    QVERIFY(viewport);
    viewport->setPerspective(true);
    QAction* set = window.findChild<QAction*>(QStringLiteral("actionSetCameraKey"));
    QAction* remove = window.findChild<QAction*>(QStringLiteral("actionRemoveCameraKey"));
    QVERIFY(set && remove);
    QUndoStack* undo = window.document()->undoStack();

    window.playback()->seek(0);
    const int steps = undo->count();
    QCOMPARE(undo->index(), steps);
    set->trigger();
    QCOMPARE(undo->count(), steps + 1); // the first key also makes the camera: still one step
    const QPoint start(viewport->width() / 2, viewport->height() / 2);
    QTest::mousePress(viewport, Qt::MiddleButton, {}, start);
    QTest::mouseMove(viewport, start + QPoint(80, 30));
    QTest::mouseRelease(viewport, Qt::MiddleButton, {}, start + QPoint(80, 30));
    window.playback()->seek(40);
    QTRY_COMPARE(window.playback()->currentFrame(), 40);
    set->trigger();
    QCOMPARE(undo->count(), steps + 2);
    // Each camera field is keyed at 0 and 40 (issue 25): ordinary animations.
    const doc::Settings& s = window.document()->scene().settings;
    const sim::Animation& position = s.animations.at("camera.position");
    QCOMPARE(position.keys.size(), std::size_t{2});
    QCOMPARE(position.keys[1].time, 40.0);
    const Eigen::Vector3d eye = viewport->camera().eye();
    QVERIFY(std::abs(position.keys[1].value[0] - eye.x()) + std::abs(position.keys[1].value[2] - eye.z()) < 1e-9);
    QVERIFY(std::abs(position.keys[0].value[0] - position.keys[1].value[0]) > 1e-3
            || std::abs(position.keys[0].value[2] - position.keys[1].value[2]) > 1e-3);
    QCOMPARE(s.animations.at("camera.fov").keys.size(), std::size_t{2});

    // The inspector shows them on the camera fields' key buttons: on a key at the playhead.
    window.inspector()->showItem(doc::ItemKind::Settings, 0);
    QVERIFY(window.inspector()->keyButton(QStringLiteral("camera.position")));
    QCOMPARE(window.inspector()->keyButton(QStringLiteral("camera.position"))->state(), ui::KeyState::OnKey);
    // The menu removes every field's key at the playhead, in one step.
    remove->trigger();
    QCOMPARE(undo->count(), steps + 3);
    QCOMPARE(window.document()->scene().settings.animations.at("camera.position").keys.size(), std::size_t{1});
    undo->undo();
    QCOMPARE(window.document()->scene().settings.animations.at("camera.position").keys.size(), std::size_t{2});
    undo->setIndex(steps);
    QVERIFY(!window.document()->scene().settings.camera);
    undo->setClean();
}

namespace {

/// View > Key Camera at Current Frame, clicked in the menu bar and the menu.
void keyCameraFromTheMenu(ui::MainWindow& window)
{
    QMenuBar* bar = window.menuBar();
    QAction* key = window.findChild<QAction*>(QStringLiteral("actionSetCameraKey"));
    QVERIFY(key);
    QMenu* view = nullptr;
    for (QAction* top : bar->actions())
        if (top->menu() && top->menu()->actions().contains(key))
            view = top->menu();
    QVERIFY(view);
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(view->menuAction()).center());
    QTRY_VERIFY(view->isVisible());
    QTest::mouseMove(view, view->actionGeometry(key).center());
    QTest::mouseClick(view, Qt::LeftButton, {}, view->actionGeometry(key).center());
    QTRY_VERIFY(!view->isVisible());
}

/// The playhead to `frame`, typed into the timeline's frame box.
void typeFrame(ui::MainWindow& window, int frame)
{
    QSpinBox* box = window.timeline()->frameBox();
    QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(6, box->height() / 2));
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QTRY_COMPARE(window.playback()->currentFrame(), frame);
}

/// An orbit of the view by a middle-button drag.
void orbit(ui::Viewport* viewport, QPoint by)
{
    const QPoint start(viewport->width() / 2, viewport->height() / 2);
    QTest::mousePress(viewport, Qt::MiddleButton, {}, start);
    QTest::mouseMove(viewport, start + by);
    QTest::mouseRelease(viewport, Qt::MiddleButton, {}, start + by);
}

} // namespace

void TestEditorGl::cameraKeysFromTheViewMenuAreSmooth()
{
    // Keyed from the view at three frames, the camera moves smoothly through the middle one:
    // Bézier keys with automatic handles, as the camera's old key list always moved.
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openDefaultScene();
    window.playback()->pause();
    ui::Viewport* viewport = window.viewport();
    QVERIFY(viewport);
    viewport->setPerspective(true);
    QUndoStack* undo = window.document()->undoStack();
    const int steps = undo->count();
    typeFrame(window, 0);
    keyCameraFromTheMenu(window);
    orbit(viewport, QPoint(60, 0));
    typeFrame(window, 30);
    keyCameraFromTheMenu(window);
    orbit(viewport, QPoint(60, 20));
    typeFrame(window, 90);
    keyCameraFromTheMenu(window);
    QCOMPARE(undo->count(), steps + 3);

    const QString path = tmp.filePath(QStringLiteral("keyed.keyswarm"));
    QVERIFY(window.saveTo(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject camera
        = QJsonDocument::fromJson(file.readAll()).object()[QStringLiteral("settings")].toObject()[QStringLiteral("camera")].toObject();
    const QJsonArray keys = camera[QStringLiteral("position")].toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 3);
    const double frames[3] = {0, 30, 90};
    for (int i = 0; i < 3; ++i) {
        const QJsonObject k = keys[i].toObject();
        QCOMPARE(k[QStringLiteral("frame")].toDouble(), frames[i]);
        QCOMPARE(k[QStringLiteral("interpolation")].toString(), QStringLiteral("bezier"));
    }
    // The handles are a third of each segment long; the middle key's are the limited Catmull-Rom
    // tangent of each coordinate (flat where it is a peak or a valley), as sim/auto_handles.h says.
    const QJsonObject middle = keys[1].toObject();
    const QJsonArray in = middle[QStringLiteral("in")].toArray(), out = middle[QStringLiteral("out")].toArray();
    QCOMPARE(in[0].toDouble(), -10.0);
    QCOMPARE(out[0].toDouble(), 20.0);
    QCOMPARE(keys[0].toObject()[QStringLiteral("out")].toArray()[0].toDouble(), 10.0);
    QCOMPARE(keys[2].toObject()[QStringLiteral("in")].toArray()[0].toDouble(), -20.0);
    const auto value = [&](int key, int c) { return keys[key].toObject()[QStringLiteral("value")].toArray()[c].toDouble(); };
    bool someSlope = false;
    for (int c = 0; c < 3; ++c) {
        const double dl = (value(1, c) - value(0, c)) / 30.0, dr = (value(2, c) - value(1, c)) / 60.0;
        const double expected = dl * dr > 0.0 ? std::clamp((value(2, c) - value(0, c)) / 90.0,
                                                           -3.0 * std::min(std::abs(dl), std::abs(dr)),
                                                           3.0 * std::min(std::abs(dl), std::abs(dr)))
                                              : 0.0;
        QVERIFY(std::abs(out[c + 1].toDouble() - expected * 20.0) < 1e-9);
        QVERIFY(std::abs(in[c + 1].toDouble() + expected * 10.0) < 1e-9);
        someSlope = someSlope || expected != 0.0;
    }
    QVERIFY(someSlope); // the orbit moved the eye on through the middle key: it does not stop there
    for (const auto& [field, animation] : window.document()->scene().settings.animations)
        for (std::size_t i = 0; i < animation.keys.size(); ++i)
            QVERIFY2(sim::hasAutoHandles(animation, i), field.c_str());

    // Undo takes the last key away and gives the frame-30 key back its handles of before.
    undo->undo();
    const sim::Animation& two = window.document()->scene().settings.animations.at("camera.position");
    QCOMPARE(two.keys.size(), std::size_t{2});
    QCOMPARE(two.keys[1].out.time, 0.0); // the last key again: flat, no handle forward
    QCOMPARE(two.keys[1].interpolation, sim::Interpolation::Bezier);
    undo->setIndex(steps);
    QVERIFY(!window.document()->scene().settings.camera);
    undo->setClean();
}

void TestEditorGl::aSelectedMeshIsGhostedAndFramed()
{
    QTemporaryDir tmp;
    ui::MainWindow window(tmp.filePath(QStringLiteral("recovery")));
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openDefaultScene();
    window.playback()->pause();
    ui::Viewport* viewport = window.viewport();
    QVERIFY(viewport);
    const QString torus = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/resources/examples/torus.ply");
    const auto id = window.canvas()->importFile(doc::ShapeOrigin::Mesh, torus);
    QVERIFY(id);
    window.selection()->select(ui::ItemRef{doc::ItemKind::Shape, *id});
    // The torus's 48 x 16 quads as triangles: 48 * 16 * 3 distinct edges.
    QCOMPARE(viewport->ghostEdges(), std::size_t{48 * 16 * 3});
    const double before = viewport->camera().viewHeight();
    window.findChild<QAction*>(QStringLiteral("actionFitView"))->trigger(); // F: frame the torus
    QVERIFY(viewport->camera().viewHeight() != before);
    window.selection()->select(std::nullopt);
    QCOMPARE(viewport->ghostEdges(), std::size_t{0});
    window.document()->undoStack()->setClean();
}

int main(int argc, char** argv)
{
    ui::prepareEditorEnvironment();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("keyswarm-test"));
    if (qEnvironmentVariableIntValue("KEYSWARM_SCREENSHOT_DARK")) {
        QApplication::setStyle(QStringLiteral("Fusion"));
        QPalette dark;
        dark.setColor(QPalette::Window, QColor(45, 45, 48));
        dark.setColor(QPalette::WindowText, QColor(220, 220, 220));
        dark.setColor(QPalette::Base, QColor(30, 30, 32));
        dark.setColor(QPalette::AlternateBase, QColor(40, 40, 44));
        dark.setColor(QPalette::Text, QColor(220, 220, 220));
        dark.setColor(QPalette::Button, QColor(50, 50, 54));
        dark.setColor(QPalette::ButtonText, QColor(220, 220, 220));
        dark.setColor(QPalette::Mid, QColor(90, 90, 96));
        dark.setColor(QPalette::Highlight, QColor(60, 130, 220));
        dark.setColor(QPalette::HighlightedText, QColor(255, 255, 255));
        QApplication::setPalette(dark);
    }
    TestEditorGl test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_editor_gl.moc"
