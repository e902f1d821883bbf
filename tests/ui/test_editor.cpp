// The editor end to end on the offscreen platform: drawing, the text tool, keyframes on the
// timeline and scrubbing, undo/redo, save/reopen, autosave + crash recovery, bad files.
#include "autosave.h"
#include "canvas.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "editor_app.h"
#include "inspector.h"
#include "main_window.h"
#include "playback_controller.h"
#include "timeline.h"

#include <QMessageBox>
#include <QProcess>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

bool waitForShownFrame(ui::PlaybackController* c, int frame, int timeoutMs = 60000)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (c->shownFrame() && c->shownFrame()->frame == frame)
            return true;
        QTest::qWait(2);
    }
    return false;
}

/// A small scene (fast to simulate) with one source and one force, no shapes.
doc::Scene smallScene()
{
    doc::Scene scene;
    scene.settings.durationFrames = 120;
    doc::Source s;
    s.def.id = 1;
    s.def.name = "ball";
    s.def.count = 500;
    s.def.radius = 0.3;
    s.def.size = 0.01;
    scene.sources.push_back(s);
    doc::Force f;
    f.def.id = 2;
    f.def.name = "drag";
    f.def.kind = sim::ForceKind::Drag;
    scene.forces.push_back(f);
    return scene;
}

} // namespace

class TestEditor : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void drawingAPolygonCreatesAShape();
    void textToolMakesFivePartsForHowdy();
    void addingAKeyframeAndScrubbingChangesTheFrame();
    void undoRedoRestoresTheDocumentExactly();
    void saveAndReopenRoundTrip();
    void anInvalidFileShowsAnErrorAndChangesNothing();
    void inspectorEditsAreValidatedCommands();
    void importingAnSvgAddsAShape();
    void autosaveAndRecoveryAfterAKill();

private:
    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestEditor::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestEditor::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1200, 800);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->document()->resetScene(smallScene());
}

void TestEditor::cleanup()
{
    m_window->document()->undoStack()->setClean(); // no unsaved-changes prompt in tests
    delete m_window;
    m_window = nullptr;
}

void TestEditor::drawingAPolygonCreatesAShape()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Polygon);
    const QVector<QPointF> corners{{-0.5, -0.3}, {0.4, -0.35}, {0.5, 0.4}, {-0.4, 0.3}};
    for (const QPointF& p : corners)
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(p));
    QCOMPARE(m_window->document()->scene().shapes.size(), std::size_t(0)); // still drafting
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(corners.first())); // close
    const auto& shapes = m_window->document()->scene().shapes;
    QCOMPARE(shapes.size(), std::size_t(1));
    QCOMPARE(shapes[0].origin, doc::ShapeOrigin::Drawn);
    QCOMPARE(shapes[0].polygons.parts.size(), std::size_t(1));
    QCOMPARE(shapes[0].polygons.parts[0].outer.points.size(), std::size_t(4));
    // The clicked points, within a pixel, y up.
    const double tolerance =
        2.0 * canvas->toScene(QPoint(1, 0)).x() - 2.0 * canvas->toScene(QPoint(0, 0)).x();
    const double area = geometry::area(shapes[0].polygons);
    QVERIFY2(std::abs(area - 0.6275) < 0.05 + tolerance, qPrintable(QString::number(area)));
    QCOMPARE(canvas->selectedShape(), std::optional<std::uint32_t>(shapes[0].id));

    // Enter closes too, and a drag moves a vertex as one undo step.
    canvas->setTool(ui::Canvas::Tool::Polygon);
    for (const QPointF& p : {QPointF(0.8, 0.0), QPointF(1.2, 0.0), QPointF(1.0, 0.4)})
        QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(p));
    QTest::keyClick(canvas, Qt::Key_Return);
    QCOMPARE(m_window->document()->scene().shapes.size(), std::size_t(2));
    canvas->setTool(ui::Canvas::Tool::Select);
    const int before = m_window->document()->undoStack()->count();
    const QPoint vertex = canvas->toWidget(QPointF(1.0, 0.4));
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, vertex);
    QTest::mouseMove(canvas->viewport(), vertex + QPoint(10, 0));
    QTest::mouseMove(canvas->viewport(), vertex + QPoint(20, -10));
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, vertex + QPoint(20, -10));
    QCOMPARE(m_window->document()->undoStack()->count(), before + 1);
    const auto& moved = m_window->document()->scene().shapes[1].polygons.parts[0].outer.points;
    QVERIFY(std::any_of(moved.begin(), moved.end(),
                        [](const geometry::Point& p) { return p.x() > 1.02 && p.y() > 0.42; }));
}

void TestEditor::textToolMakesFivePartsForHowdy()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTextOptions(QStringLiteral("Howdy"), QStringLiteral("DejaVu Sans"), 0.5);
    canvas->setTool(ui::Canvas::Tool::Text);
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.0, 0.0)));
    const doc::Scene& scene = m_window->document()->scene();
    QCOMPARE(scene.shapes.size(), std::size_t(1));
    QCOMPARE(scene.shapes[0].origin, doc::ShapeOrigin::Text);
    QCOMPARE(scene.shapes[0].text.text, QStringLiteral("Howdy"));
    const doc::ResolvedShape resolved = doc::resolveShape(scene, 0, QDir::current());
    QCOMPARE(resolved.shape.parts.size(), std::size_t(5)); // H, o, w, d, y
    const geometry::Bounds b = geometry::bounds(resolved.shape);
    QVERIFY(b.max.y() - b.min.y() <= 0.5 + 1e-6);
    QVERIFY(std::abs((b.min.x() + b.max.x()) / 2) < 0.05);
}

void TestEditor::addingAKeyframeAndScrubbingChangesTheFrame()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.5, 0.2)));
    QTest::mouseMove(canvas->viewport(), canvas->toWidget(QPointF(0.9, 0.6)));
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.9, 0.6)));
    QCOMPARE(m_window->document()->scene().shapes.size(), std::size_t(1));

    ui::Timeline* timeline = m_window->timeline();
    timeline->setPixelsPerFrame(5.0);
    const int y = timeline->laneTop(static_cast<int>(timeline->lanes().size())) + timeline->laneHeight() / 2;
    QTest::mouseDClick(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(10)), y));
    const doc::Scene& scene = m_window->document()->scene();
    QCOMPARE(scene.keyframes.size(), std::size_t(1));
    QCOMPARE(scene.keyframes[0].activation, 10.0);
    QCOMPARE(scene.keyframes[0].target.shape, scene.shapes[0].id);
    QVERIFY(m_window->sceneError().isEmpty());

    // Scrub on the ruler to frame 80 (after arrival at 70): the particles sit in the rectangle.
    ui::PlaybackController* playback = m_window->playback();
    const int ry = timeline->rulerHeight() / 2;
    QTest::mousePress(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(40)), ry));
    QTest::mouseMove(timeline, QPoint(int(timeline->frameToX(80)), ry));
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(80)), ry));
    QCOMPARE(playback->currentFrame(), 80);
    QVERIFY(waitForShownFrame(playback, 80));
    const ui::SpriteFramePtr formed = playback->shownFrame();
    int inside = 0;
    for (const ui::SpriteInstance& s : formed->sprites)
        inside += (s.x >= 0.49 && s.x <= 0.91 && s.y >= 0.19 && s.y <= 0.61) ? 1 : 0;
    QVERIFY2(inside == static_cast<int>(formed->sprites.size()), qPrintable(QString::number(inside)));

    // Back to frame 5 (before activation): a different frame, the ball.
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(5)), ry));
    QVERIFY(waitForShownFrame(playback, 5));
    QVERIFY(playback->shownFrame()->sprites.front().x != formed->sprites.front().x);

    // Dragging the lane moves the keyframe: one undo step for the whole gesture.
    const int count = m_window->document()->undoStack()->count();
    const int laneY = timeline->laneTop(0) + timeline->laneHeight() / 2;
    QTest::mousePress(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(30)), laneY));
    QTest::mouseMove(timeline, QPoint(int(timeline->frameToX(35)), laneY));
    QTest::mouseMove(timeline, QPoint(int(timeline->frameToX(40)), laneY));
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(40)), laneY));
    QCOMPARE(m_window->document()->scene().keyframes[0].activation, 20.0);
    QCOMPARE(m_window->document()->scene().keyframes[0].arrival, 80.0);
    QCOMPARE(m_window->document()->undoStack()->count(), count + 1);
}

void TestEditor::undoRedoRestoresTheDocumentExactly()
{
    const doc::Scene original = m_window->document()->scene();
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Ellipse);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(-0.5, -0.5)));
    QTest::mouseMove(canvas->viewport(), canvas->toWidget(QPointF(0.0, 0.0)));
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.0, 0.0)));
    QVERIFY(m_window->addKeyframeForSelection(12));
    QVERIFY(m_window->isWindowModified());
    const doc::Scene edited = m_window->document()->scene();
    QUndoStack* undo = m_window->document()->undoStack();
    QCOMPARE(undo->count(), 2);
    m_window->action(QStringLiteral("actionUndo"))->trigger();
    m_window->action(QStringLiteral("actionUndo"))->trigger();
    QVERIFY(m_window->document()->scene() == original);
    QVERIFY(!m_window->isWindowModified());
    m_window->action(QStringLiteral("actionRedo"))->trigger();
    m_window->action(QStringLiteral("actionRedo"))->trigger();
    QVERIFY(m_window->document()->scene() == edited);
    QCOMPARE(doc::SceneWriter::write(m_window->document()->scene()), doc::SceneWriter::write(edited));
}

void TestEditor::saveAndReopenRoundTrip()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(-0.2, -0.2)));
    QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(0.3, 0.25)));
    QVERIFY(m_window->addKeyframeForSelection(3));
    const QString path = m_tmp.filePath(QStringLiteral("roundtrip.keyswarm"));
    QVERIFY(m_window->saveTo(path));
    QVERIFY(!m_window->isWindowModified());
    QVERIFY(m_window->windowTitle().contains(QStringLiteral("roundtrip.keyswarm")));
    const doc::Scene saved = m_window->document()->scene();
    m_window->document()->resetScene(smallScene());
    QVERIFY(m_window->openFile(path));
    QCOMPARE(doc::SceneWriter::write(m_window->document()->scene()), doc::SceneWriter::write(saved));
    QVERIFY(m_window->document()->scene() == saved);
    QCOMPARE(m_window->document()->filePath(), QFileInfo(path).absoluteFilePath());
}

void TestEditor::anInvalidFileShowsAnErrorAndChangesNothing()
{
    m_window->canvas()->setTool(ui::Canvas::Tool::Rectangle);
    QTest::mousePress(m_window->canvas()->viewport(), Qt::LeftButton, {},
                      m_window->canvas()->toWidget(QPointF(0, 0)));
    QTest::mouseRelease(m_window->canvas()->viewport(), Qt::LeftButton, {},
                        m_window->canvas()->toWidget(QPointF(0.3, 0.3)));
    const doc::Scene before = m_window->document()->scene();
    const int undoCount = m_window->document()->undoStack()->count();

    doc::Scene bad = smallScene();
    QByteArray json = doc::SceneWriter::write(bad);
    json.replace("\"durationFrames\": 120", "\"durationFrames\": -5");
    const QString path = m_tmp.filePath(QStringLiteral("bad.keyswarm"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(json);
    file.close();

    QVERIFY(!m_window->openFile(path));
    QVERIFY(m_window->lastError());
    QVERIFY(m_window->lastError()->isVisible());
    const QString text = m_window->lastError()->text();
    QVERIFY2(text.contains(QStringLiteral("durationFrames")), qPrintable(text));
    QVERIFY(m_window->document()->scene() == before);
    QCOMPARE(m_window->document()->undoStack()->count(), undoCount);
    QVERIFY(m_window->document()->filePath().isEmpty());
}

void TestEditor::inspectorEditsAreValidatedCommands()
{
    ui::Inspector* inspector = m_window->findChild<ui::Inspector*>();
    QVERIFY(inspector);
    inspector->showItem(doc::ItemKind::Source, 1);
    QVERIFY(inspector->edit(QStringLiteral("count"), 800));
    QCOMPARE(m_window->document()->scene().sources[0].def.count, std::uint64_t(800));
    QVERIFY(!inspector->edit(QStringLiteral("count"), -3));
    QVERIFY(inspector->lastError().contains(QStringLiteral("count")));
    QCOMPARE(m_window->document()->scene().sources[0].def.count, std::uint64_t(800));
    m_window->action(QStringLiteral("actionUndo"))->trigger();
    QCOMPARE(m_window->document()->scene().sources[0].def.count, std::uint64_t(500));
}

void TestEditor::importingAnSvgAddsAShape()
{
    const QString data = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/tests/data/");
    QSignalSpy rejected(m_window->canvas(), &ui::Canvas::editRejected);
    const auto id =
        m_window->canvas()->importFile(doc::ShapeOrigin::Svg, data + QStringLiteral("groups_evenodd.svg"));
    QVERIFY(id);
    const doc::Scene& scene = m_window->document()->scene();
    QCOMPARE(scene.shapes.size(), std::size_t(1));
    QCOMPARE(scene.shapes[0].origin, doc::ShapeOrigin::Svg);
    QVERIFY(geometry::area(doc::resolveShape(scene, 0, QDir::current()).shape) > 0.0);
    // A broken file: a message, no shape, no undo step.
    const int undoCount = m_window->document()->undoStack()->count();
    QVERIFY(!m_window->canvas()->importFile(doc::ShapeOrigin::Svg, data + QStringLiteral("broken.svg")));
    QCOMPARE(rejected.count(), 1);
    QCOMPARE(m_window->document()->scene().shapes.size(), std::size_t(1));
    QCOMPARE(m_window->document()->undoStack()->count(), undoCount);
}

void TestEditor::autosaveAndRecoveryAfterAKill()
{
    // A child editor makes an edit, autosaves, and is killed; the next editor finds the file.
    const QString folder = m_tmp.filePath(QStringLiteral("crash-recovery"));
    QProcess child;
    child.setProgram(QCoreApplication::applicationFilePath());
    child.setArguments({QStringLiteral("--autosave-child"), folder});
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start();
    QVERIFY(child.waitForStarted());
    QVERIFY(child.waitForReadyRead(60000));
    const QByteArray line = child.readLine().trimmed();
    QCOMPARE(line, QByteArray("autosaved"));
    child.kill(); // SIGKILL: no clean exit, the recovery file stays
    QVERIFY(child.waitForFinished());

    const QList<ui::RecoveryFile> orphans = ui::Autosave::orphans(folder);
    QCOMPARE(orphans.size(), 1);
    QVERIFY(QFileInfo::exists(orphans[0].path));
    ui::MainWindow next(folder);
    QVERIFY(next.restoreRecovery(orphans[0].path, orphans[0].originalPath));
    QCOMPARE(next.document()->scene().sources.size(), std::size_t(1));
    QCOMPARE(next.document()->scene().sources[0].def.count, std::uint64_t(4321));
    QVERIFY(next.isWindowModified());
    ui::Autosave::remove(orphans[0]);
    QCOMPARE(ui::Autosave::orphans(folder).size(), 0);
    next.document()->undoStack()->setClean();
}

/// The child side of autosaveAndRecoveryAfterAKill: edit, autosave, report, wait to be killed.
static int autosaveChild(int argc, char** argv)
{
    ui::prepareEditorEnvironment();
    QApplication app(argc, argv);
    ui::MainWindow window(QString::fromLocal8Bit(argv[2]));
    window.document()->resetScene(smallScene());
    window.findChild<ui::Inspector*>()->showItem(doc::ItemKind::Source, 1);
    window.findChild<ui::Inspector*>()->edit(QStringLiteral("count"), 4321);
    if (!window.autosave()->saveNow())
        return 3;
    std::fputs("autosaved\n", stdout);
    std::fflush(stdout);
    return app.exec();
}

int main(int argc, char** argv)
{
    if (argc >= 3 && std::strcmp(argv[1], "--autosave-child") == 0)
        return autosaveChild(argc, argv);
    QApplication app(argc, argv);
    TestEditor test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "test_editor.moc"
