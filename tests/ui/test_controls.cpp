// The editor's controls as a user hits them, with real key and wheel events on the offscreen
// platform: redo by both Linux shortcuts, Save As by Ctrl+Shift+S, the wheel over value widgets
// that do not have focus, K near the end of the scene, what a start opens, the keyframe and play
// range keys, and what the viewport overlay says.
#include "canvas.h"
#include "document/commands/item_commands.h"
#include "document/document.h"
#include "main_window.h"
#include "number_format.h"
#include "playback_controller.h"
#include "timeline.h"
#include "viewport.h"
#include "wheel_guard.h"

#include <QComboBox>
#include <QFileDialog>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QVBoxLayout>
#include <QtTest/qtestspontaneevent.h>
#include <QtTest>

using namespace ks;

namespace {

doc::Scene smallScene(std::int64_t frames = 120)
{
    doc::Scene scene;
    scene.settings.durationFrames = frames;
    doc::Source s;
    s.def.id = 1;
    s.def.name = "ball";
    s.def.count = 300;
    s.def.radius = 0.3;
    s.def.size = 0.01;
    scene.sources.push_back(s);
    return scene;
}

doc::Force namedForce(std::uint32_t id, const char* name)
{
    doc::Force f;
    f.def.id = id;
    f.def.name = name;
    f.def.kind = sim::ForceKind::Drag;
    return f;
}

/// A wheel notch over `w` at `pos`, spontaneous like one from the window system (QTest does the
/// same for mouse and key events), so Qt propagates it to the parents as it does a real wheel.
void wheel(QWidget* w, QPoint pos, int notches = -1)
{
    QWheelEvent event(QPointF(pos), QPointF(w->mapToGlobal(pos)), QPoint(), QPoint(0, 120 * notches),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QSpontaneKeyEvent::setSpontaneous(&event);
    qApp->notify(w, &event);
    QCoreApplication::processEvents();
}

/// The widget keys go to, as they would from a keyboard.
QWidget* keyTarget(QWidget* window)
{
    QWidget* focus = QApplication::focusWidget();
    return focus && focus->window() == window ? focus : window;
}

} // namespace

class TestControls : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void redoWorksWithCtrlShiftZAndCtrlY();
    void saveAsIsCtrlShiftS();
    void theWheelScrollsPastValueWidgetsWithoutFocus();
    void theWheelLeavesTheStatusBarSpinBoxesAlone();
    void keyframeNearTheEndExtendsTheSceneInOneUndoStep();
    void aStartOpensTheDefaultSceneThenTheLastDocument();
    void keyframeKeysAndThePlayRange();
    void theOverlaySaysPausedDroppingAndSimulating();
    void numbersReadAsAnArtistReadsThem();
    void theStatusBarSaysWhenPlaybackDropsFrames();

private:
    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestControls::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestControls::init()
{
    QSettings().remove(QStringLiteral("recentFiles"));
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1200, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(smallScene());
}

void TestControls::cleanup()
{
    m_window->document()->undoStack()->setClean();
    delete m_window;
    m_window = nullptr;
}

void TestControls::redoWorksWithCtrlShiftZAndCtrlY()
{
    QUndoStack* undo = m_window->document()->undoStack();
    undo->push(new doc::AddForce(m_window->document(), namedForce(10, "one")));
    undo->push(new doc::AddForce(m_window->document(), namedForce(11, "two")));
    QCOMPARE(undo->index(), 2);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 1);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(undo->index(), 2);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(undo->index(), 1);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(undo->index(), 2);
    QCOMPARE(m_window->document()->scene().forces.size(), std::size_t(2));
}

void TestControls::saveAsIsCtrlShiftS()
{
    const QList<QKeySequence> keys = m_window->action(QStringLiteral("actionSaveAs"))->shortcuts();
    QVERIFY(keys.contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)));
    QCOMPARE(keys.count(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S)), 1);
    // The key opens the save dialog; cancel it from inside its own event loop.
    bool seen = false;
    QTimer closer;
    closer.setInterval(10);
    connect(&closer, &QTimer::timeout, this, [&] {
        if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
            seen = dialog->acceptMode() == QFileDialog::AcceptSave;
            dialog->reject();
        }
    });
    closer.start();
    QTest::keyClick(keyTarget(m_window), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
    QTRY_VERIFY_WITH_TIMEOUT(seen, 20000);
}

void TestControls::theWheelScrollsPastValueWidgetsWithoutFocus()
{
    ui::WheelGuard::install();
    QScrollArea area;
    auto* content = new QWidget;
    auto* layout = new QVBoxLayout(content);
    auto* spin = new QSpinBox;
    spin->setRange(0, 100);
    spin->setValue(10);
    auto* combo = new QComboBox;
    combo->addItems({QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")});
    auto* other = new QSpinBox; // where focus is
    layout->addWidget(other);
    layout->addWidget(spin);
    layout->addWidget(combo);
    layout->addSpacing(2000);
    area.setWidget(content);
    area.resize(300, 200);
    area.show();
    QVERIFY(QTest::qWaitForWindowExposed(&area));
    area.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&area));
    other->setFocus();
    QTRY_VERIFY(other->hasFocus());

    QScrollBar* bar = area.verticalScrollBar();
    QCOMPARE(bar->value(), 0);
    wheel(spin, spin->rect().center());
    QCOMPARE(spin->value(), 10);
    QVERIFY(bar->value() > 0); // the panel scrolled instead
    QVERIFY(!spin->hasFocus());

    bar->setValue(0);
    wheel(combo, combo->rect().center());
    QCOMPARE(combo->currentIndex(), 0);
    QVERIFY(bar->value() > 0);

    // With focus (clicked), the wheel is the widget's again.
    bar->setValue(0);
    QTest::mouseClick(spin, Qt::LeftButton, {}, QPoint(8, spin->height() / 2));
    QTRY_VERIFY(spin->hasFocus());
    wheel(spin, spin->rect().center(), 1);
    QCOMPARE(spin->value(), 11);
}

void TestControls::theWheelLeavesTheStatusBarSpinBoxesAlone()
{
    auto* interval = m_window->findChild<QSpinBox*>(QStringLiteral("cacheInterval"));
    QVERIFY(interval);
    m_window->timeline()->setFocus();
    QTRY_VERIFY(m_window->timeline()->hasFocus());
    const int before = interval->value();
    wheel(interval, interval->rect().center(), 1);
    wheel(interval, interval->rect().center(), 1);
    QCOMPARE(interval->value(), before);
    QVERIFY(interval->focusPolicy() != Qt::WheelFocus);
}

void TestControls::keyframeNearTheEndExtendsTheSceneInOneUndoStep()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.5, 0.2)));
    QTest::mouseMove(canvas->viewport(), canvas->toWidget(QPointF(0.9, 0.6)));
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.9, 0.6)));
    const doc::Scene& scene = m_window->document()->scene();
    QCOMPARE(scene.shapes.size(), std::size_t(1));
    QVERIFY(canvas->selectedShape());

    m_window->playback()->seek(110); // 10 frames before the end of a 120-frame scene
    m_window->timeline()->setFocus();
    QUndoStack* undo = m_window->document()->undoStack();
    const int steps = undo->count();
    QTest::keyClick(keyTarget(m_window), Qt::Key_K);
    QCOMPARE(scene.keyframes.size(), std::size_t(1));
    const doc::Keyframe& k = scene.keyframes[0];
    QCOMPARE(k.activation, 110.0);
    QCOMPARE(k.arrival, 170.0); // the full travel, not squeezed onto the last frame
    QCOMPARE(k.hold.durationFrames, 30.0);
    QCOMPARE(scene.settings.durationFrames, std::int64_t(201));
    QCOMPARE(m_window->timeline()->frameCount(), 201);
    const QString message = m_window->statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("extended to 201 frames")), qPrintable(message));
    QVERIFY2(!message.contains(QStringLiteral(".0")), qPrintable(message));
    QCOMPARE(undo->count(), steps + 1);

    QTest::keyClick(keyTarget(m_window), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(scene.keyframes.size(), std::size_t(0));
    QCOMPARE(scene.settings.durationFrames, std::int64_t(120));

    // Early enough: nothing to extend, no message about it.
    m_window->statusBar()->clearMessage();
    m_window->playback()->seek(10);
    QTest::keyClick(keyTarget(m_window), Qt::Key_K);
    QCOMPARE(scene.keyframes.size(), std::size_t(1));
    QCOMPARE(scene.settings.durationFrames, std::int64_t(120));
    QVERIFY(m_window->statusBar()->currentMessage().isEmpty());
}

void TestControls::aStartOpensTheDefaultSceneThenTheLastDocument()
{
    // A fresh machine: no recent files.
    {
        ui::MainWindow first(m_tmp.filePath(QStringLiteral("recovery-first")));
        first.show();
        first.openStartupDocument();
        QVERIFY(first.windowTitle().contains(QStringLiteral("howdy")));
        QVERIFY(!first.document()->scene().keyframes.empty());
        QVERIFY(first.playback()->isPlaying());
        const QString hint = first.statusBar()->currentMessage();
        QVERIFY2(hint.contains(QStringLiteral("Ctrl+N")) && hint.contains(QStringLiteral("template")),
                 qPrintable(hint));
        const QString path = m_tmp.filePath(QStringLiteral("mine.keyswarm"));
        first.document()->resetScene(smallScene(90));
        QVERIFY(first.saveTo(path));
    }
    // The next start reopens it, playing as the default scene did.
    ui::MainWindow second(m_tmp.filePath(QStringLiteral("recovery-second")));
    second.show();
    second.openStartupDocument();
    QCOMPARE(QFileInfo(second.document()->filePath()).fileName(), QStringLiteral("mine.keyswarm"));
    QCOMPARE(second.document()->scene().settings.durationFrames, std::int64_t(90));
    QVERIFY(second.playback()->isPlaying());
    // Gone since: back to the default scene, no error dialog.
    QVERIFY(QFile::remove(m_tmp.filePath(QStringLiteral("mine.keyswarm"))));
    ui::MainWindow third(m_tmp.filePath(QStringLiteral("recovery-third")));
    third.show();
    third.openStartupDocument();
    QVERIFY(third.windowTitle().contains(QStringLiteral("howdy")));
    QVERIFY(!third.lastError());
    // Opening from the menu behaves the same way: the document plays.
    third.playback()->pause();
    third.document()->undoStack()->setClean();
    QAction* example = nullptr;
    for (QAction* a : third.findChildren<QAction*>())
        if (a->text() == QLatin1String("obstacles"))
            example = a;
    QVERIFY(example);
    example->trigger();
    QVERIFY(third.windowTitle().contains(QStringLiteral("obstacles")));
    QVERIFY(third.playback()->isPlaying());
}

void TestControls::theStatusBarSaysWhenPlaybackDropsFrames()
{
    ui::PlaybackController* playback = m_window->playback();
    auto* label = m_window->findChild<QLabel*>(QStringLiteral("playbackLabel"));
    QVERIFY(label);
    QTRY_VERIFY_WITH_TIMEOUT(playback->shownFrame() && playback->shownFrame()->frame == 0, 30000);
    qint64 now = 0;
    playback->setClock([&now] { return now; });
    playback->play();
    QVERIFY(label->isHidden());
    // Each look at the label, a tenth of a second passes on the clock: three frames at 30 fps, far
    // more than one frame a look shows.
    QTRY_VERIFY_WITH_TIMEOUT((now += 100, label->isVisible()), 30000);
    QVERIFY2(label->text().contains(QStringLiteral("dropping frames")) &&
                 label->text().contains(QStringLiteral("of 30 fps")),
             qPrintable(label->text()));
    playback->pause();
    QVERIFY(label->isHidden());
    playback->setClock({});
}

void TestControls::numbersReadAsAnArtistReadsThem()
{
    QCOMPARE(ui::formatNumber(191.0), QStringLiteral("191"));
    QCOMPARE(ui::formatNumber(191.00004), QStringLiteral("191"));
    QCOMPARE(ui::formatNumber(2.5), QStringLiteral("2.5"));
    QCOMPARE(ui::formatNumber(-0.001), QStringLiteral("0"));
    QCOMPARE(ui::formatNumber(0.1 + 0.2), QStringLiteral("0.3"));
    QCOMPARE(ui::formatSeconds(75, 30), QStringLiteral("2.5 s"));
    QCOMPARE(ui::formatFrames(1240), QStringLiteral("1,240"));
}

void TestControls::keyframeKeysAndThePlayRange()
{
    doc::Scene scene = smallScene();
    doc::Shape shape;
    shape.id = 5;
    shape.name = "box";
    geometry::PolygonWithHoles square;
    square.outer.points = {{0.1, 0.1}, {0.4, 0.1}, {0.4, 0.4}, {0.1, 0.4}};
    shape.paths = geometry::pathsFrom(geometry::Shape{{square}});
    scene.shapes.push_back(shape);
    doc::Keyframe k;
    k.id = 6;
    k.name = "form box";
    k.activation = 10;
    k.arrival = 40;
    k.hold.durationFrames = 20;
    k.target.kind = doc::TargetKind::Shape;
    k.target.shape = 5;
    scene.keyframes.push_back(k);
    scene.forces.push_back(namedForce(7, "drag"));
    m_window->document()->resetScene(scene);
    ui::Timeline* timeline = m_window->timeline();
    ui::PlaybackController* playback = m_window->playback();
    QCOMPARE(timeline->keyFrames(), (QVector<int>{10, 40, 60}));
    // Lanes grouped by kind: a header row above each group.
    QCOMPARE(timeline->laneTop(0), timeline->rulerHeight() + timeline->laneHeight());
    QCOMPARE(timeline->laneTop(1), timeline->laneTop(0) + 2 * timeline->laneHeight());

    timeline->setFocus();
    QTest::keyClick(keyTarget(m_window), Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(playback->currentFrame(), 10);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(playback->currentFrame(), 40);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Right, Qt::ControlModifier);
    QCOMPARE(playback->currentFrame(), 60);
    QTest::keyClick(keyTarget(m_window), Qt::Key_Left, Qt::ControlModifier);
    QCOMPARE(playback->currentFrame(), 40);

    // In at 40, out at 45: playing loops inside it.
    QTest::keyClick(keyTarget(m_window), Qt::Key_BracketLeft);
    playback->seek(45);
    QTest::keyClick(keyTarget(m_window), Qt::Key_BracketRight);
    QCOMPARE(timeline->inFrame(), 40);
    QCOMPARE(timeline->outFrame(), 45);
    QCOMPARE(playback->playStart(), 40);
    QCOMPARE(playback->playEnd(), 45);
    QSignalSpy frames(playback, &ui::PlaybackController::currentFrameChanged);
    playback->play();
    QTRY_VERIFY_WITH_TIMEOUT(std::any_of(frames.begin(), frames.end(),
                                         [](const QList<QVariant>& a) { return a.at(0).toInt() == 40; }),
                             30000);
    playback->pause();
    for (const QList<QVariant>& a : frames)
        QVERIFY2(a.at(0).toInt() >= 40 && a.at(0).toInt() <= 45, qPrintable(a.at(0).toString()));

    // The frame box: type a frame.
    QSpinBox* box = timeline->frameBox();
    QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(6, box->height() / 2));
    QTRY_VERIFY(box->hasFocus());
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("73"));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(playback->currentFrame(), 73);
    QCOMPARE(timeline->currentFrame(), 73);
}

void TestControls::theOverlaySaysPausedDroppingAndSimulating()
{
    ui::Viewport viewport;
    ui::PlaybackStatus status;
    status.playing = false;
    viewport.setPlaybackStatus(status);
    QVERIFY2(viewport.overlayText().startsWith(QStringLiteral("paused")), qPrintable(viewport.overlayText()));
    status.playing = true;
    status.shownFps = 30.0;
    status.sceneFps = 30;
    viewport.setPlaybackStatus(status);
    QVERIFY(viewport.overlayText().startsWith(QStringLiteral("playing 30 fps")));
    status.shownFps = 12.4;
    status.keepingUp = false;
    viewport.setPlaybackStatus(status);
    QVERIFY2(viewport.overlayText().contains(QStringLiteral("12 of 30 fps: dropping frames")),
             qPrintable(viewport.overlayText()));

    // A far jump: the old frame is not passed off as the wanted one.
    auto shown = std::make_shared<ui::SpriteFrame>();
    shown->frame = 12;
    viewport.setFrame(shown);
    viewport.setWantedFrame(200);
    viewport.setSimulationProgress(150, 200, 12);
    QVERIFY(viewport.isShowingProgress());
    QVERIFY2(viewport.overlayText().contains(QStringLiteral("frame 12   simulating frame 150 of 200")),
             qPrintable(viewport.overlayText()));
    auto arrived = std::make_shared<ui::SpriteFrame>();
    arrived->frame = 200;
    viewport.setFrame(arrived);
    QVERIFY(!viewport.isShowingProgress());
    QVERIFY(!viewport.overlayText().contains(QStringLiteral("simulating")));
    // After an edit the frame on screen has the wanted number but the old scene: still not passed off.
    viewport.setSimulationProgress(30, 200, 10);
    QVERIFY(viewport.isShowingProgress());
    viewport.setFrame(arrived);
    QVERIFY(!viewport.isShowingProgress());
}

int main(int argc, char** argv)
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates)); // the texts compared
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("keyswarm-test-controls"));
    TestControls test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "test_controls.moc"
