// The editor end to end on the offscreen platform: drawing, the text tool, keyframes on the
// timeline and scrubbing, undo/redo, save/reopen, autosave + crash recovery, bad files.
#include "autosave.h"
#include "canvas.h"
#include "document/commands/keyframe_commands.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "editor_app.h"
#include "inspector.h"
#include "item_bounds.h"
#include "main_window.h"
#include "playback_controller.h"
#include "timeline.h"

#include <QComboBox>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QSpinBox>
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

/// Answers the next modal dialog named `name` with `answer` once it is the active modal widget
/// (it runs inside the dialog's own event loop). `*seen` tells the test it was there.
void whenModal(const char* name, std::function<void(QWidget*)> answer, bool* seen)
{
    *seen = false;
    auto* timer = new QTimer;
    timer->setInterval(10);
    QObject::connect(timer, &QTimer::timeout, [timer, name, answer = std::move(answer), seen] {
        QWidget* modal = QApplication::activeModalWidget();
        if (!modal || modal->objectName() != QLatin1String(name))
            return;
        timer->stop();
        timer->deleteLater();
        *seen = true;
        answer(modal);
    });
    timer->start();
}

void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers mods = {})
{
    QTest::mousePress(w, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 4; ++i) {
        const QPoint at = from + (to - from) * i / 4;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton,
                         Qt::LeftButton, mods);
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, {}, to);
}

int itemsTagged(ui::Canvas* canvas, const QString& tag)
{
    int n = 0;
    for (const QGraphicsItem* item : canvas->scene()->items())
        n += item->data(0).toString() == tag ? 1 : 0;
    return n;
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
    void importingAMeshMakesA3dTarget();
    void aMeshShowsOnTheCanvasAsItsProjection();
    void autosaveAndRecoveryAfterAKill();
    void aDragIsOneUndoStepAndTwoDragsAreTwo();
    void closePromptSaveDiscardCancel();
    void recoveryQuestionRestoreAndDiscard();
    void handlesScaleAndRotateTheSelectedShape();
    void sourceRegionsAreDrawnAndDragged();
    void densityAreasFromShapesAreShown();
    void obstaclesAreDrawnSelectedAndEdited();
    void canvasColoursFollowThePalette();
    void inspectorShowsPlausibilityMorphAndDiagnostics();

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
    QCOMPARE(shapes[0].paths.paths.size(), std::size_t(1));
    QCOMPARE(shapes[0].paths.paths[0].nodes.size(), std::size_t(4));
    // The clicked points, within a pixel, y up.
    const double tolerance =
        2.0 * canvas->toScene(QPoint(1, 0)).x() - 2.0 * canvas->toScene(QPoint(0, 0)).x();
    const double area = geometry::area(geometry::fillOf(shapes[0].paths));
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
    const auto& moved = m_window->document()->scene().shapes[1].paths.paths[0].nodes;
    QVERIFY(std::any_of(moved.begin(), moved.end(),
                        [](const geometry::PathNode& n) { return n.p.x() > 1.02 && n.p.y() > 0.42; }));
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
    // The message speaks the artist's words: the item's name and the field's label.
    QVERIFY2(inspector->lastError().startsWith(QStringLiteral("Source \u201c%1\u201d: Particles must be in")
                                                   .arg(QString::fromStdString(m_window->document()->scene().sources[0].def.name))),
             qPrintable(inspector->lastError()));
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

void TestEditor::importingAMeshMakesA3dTarget()
{
    // File > Import Mesh's path: the mesh becomes a shape, and a position keyframe on it (Add menu,
    // the shape selected) is a 3D target; a file that is no mesh is refused with no undo step.
    QVERIFY(m_window->findChild<QAction*>(QStringLiteral("actionImportMesh")));
    const QString torus = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/resources/examples/torus.ply");
    const auto id = m_window->canvas()->importFile(doc::ShapeOrigin::Mesh, torus);
    QVERIFY(id);
    QCOMPARE(m_window->document()->scene().shapes.back().origin, doc::ShapeOrigin::Mesh);
    m_window->findChild<QAction*>(QStringLiteral("actionAddPositionKeyframe"))->trigger();
    const doc::Scene& scene = m_window->document()->scene();
    QVERIFY(!scene.keyframes.empty());
    QCOMPARE(scene.keyframes.back().target.shape, *id);
    const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
    QCOMPARE(def.keyframes.back().target.kind, sim::TargetKind::Mesh);

    const int undoCount = m_window->document()->undoStack()->count();
    const QString data = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/tests/data/");
    QVERIFY(!m_window->canvas()->importFile(doc::ShapeOrigin::Mesh, data + QStringLiteral("broken.svg")));
    QCOMPARE(m_window->document()->undoStack()->count(), undoCount);
}

void TestEditor::aMeshShowsOnTheCanvasAsItsProjection()
{
    // The torus lies in the drawing plane (axis z): the canvas shows its ring, so a click in the
    // hole misses it, a click on the ring selects it, a drag moves it (one undo step), and Frame
    // Selected gets the mesh's 3D box.
    const QString torus = qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/resources/examples/torus.ply");
    ui::Canvas* canvas = m_window->canvas();
    const auto id = canvas->importFile(doc::ShapeOrigin::Mesh, torus);
    QVERIFY(id);
    canvas->setTool(ui::Canvas::Tool::Select);
    canvas->fitFrame();
    const doc::Scene& scene = m_window->document()->scene();
    const auto box = ui::itemBounds(scene, {doc::ItemKind::Shape, *id}, QDir::current());
    QVERIFY(box);
    const Eigen::Vector3d lo = (*box)[0], hi = (*box)[1];
    QVERIFY(hi.z() - lo.z() > 0.1 * (hi.x() - lo.x())); // a 3D box, not the flat outline
    const QPointF centre(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()));
    // The ring's middle: the major radius is 1 / 1.35 of the outer one.
    const QPointF onRing(centre.x() + 0.5 * (hi.x() - lo.x()) / 1.35, centre.y());
    canvas->selectShape(std::nullopt);
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(centre));
    QVERIFY(!canvas->selectedShape());
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(onRing));
    QCOMPARE(canvas->selectedShape(), id);

    const doc::Placement before = scene.findShape(*id)->placement;
    const int steps = m_window->document()->undoStack()->count();
    drag(canvas->viewport(), canvas->toWidget(onRing), canvas->toWidget(onRing) + QPoint(40, 0));
    QCOMPARE(m_window->document()->undoStack()->count(), steps + 1);
    const doc::Placement after = m_window->document()->scene().findShape(*id)->placement;
    QVERIFY(after.offsetX > before.offsetX);
    const auto moved = ui::itemBounds(m_window->document()->scene(), {doc::ItemKind::Shape, *id}, QDir::current());
    QVERIFY(moved && (*moved)[0].x() > lo.x());
    m_window->document()->undoStack()->undo();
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

void TestEditor::aDragIsOneUndoStepAndTwoDragsAreTwo()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(-0.2, -0.2)), canvas->toWidget(QPointF(0.2, 0.2)));
    canvas->setTool(ui::Canvas::Tool::Select);
    QUndoStack* undo = m_window->document()->undoStack();
    const int count = undo->count();
    const auto offset = [&] {
        const doc::Placement& p = m_window->document()->scene().shapes[0].placement;
        return QPointF(p.offsetX, p.offsetY);
    };
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.0, 0.0)), canvas->toWidget(QPointF(0.1, 0.0)));
    const QPointF afterFirst = offset();
    QVERIFY(afterFirst.x() > 0.05);
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.1, 0.0)), canvas->toWidget(QPointF(0.1, 0.1)));
    QVERIFY(offset().y() > 0.05);
    QCOMPARE(undo->count(), count + 2); // two drags, two steps (each of several moves)
    undo->undo();
    QCOMPARE(offset(), afterFirst);
    undo->undo();
    QCOMPARE(offset(), QPointF(0.0, 0.0));

    // The same on the timeline: two drags of one lane are two steps.
    doc::Keyframe k;
    k.id = m_window->document()->scene().nextId();
    k.activation = 20;
    k.arrival = 80;
    k.target.kind = doc::TargetKind::Shape;
    k.target.shape = m_window->document()->scene().shapes[0].id;
    undo->push(new doc::AddKeyframe(m_window->document(), k));
    ui::Timeline* timeline = m_window->timeline();
    timeline->setPixelsPerFrame(4.0);
    const int before = undo->count();
    const int laneY = timeline->laneTop(0) + timeline->laneHeight() / 2;
    drag(timeline, QPoint(int(timeline->frameToX(40)), laneY), QPoint(int(timeline->frameToX(45)), laneY));
    drag(timeline, QPoint(int(timeline->frameToX(45)), laneY), QPoint(int(timeline->frameToX(50)), laneY));
    QCOMPARE(m_window->document()->scene().keyframes[0].activation, 30.0);
    QCOMPARE(undo->count(), before + 2);
    undo->undo();
    QCOMPARE(m_window->document()->scene().keyframes[0].activation, 25.0);
}

void TestEditor::closePromptSaveDiscardCancel()
{
    const QString path = m_tmp.filePath(QStringLiteral("close.keyswarm"));
    QVERIFY(m_window->saveTo(path));
    auto* inspector = m_window->findChild<ui::Inspector*>();
    const auto countOnDisk = [&] { return doc::SceneReader::readFile(path).sources[0].def.count; };
    inspector->showItem(doc::ItemKind::Source, 1);

    // Cancel (Escape): the window stays open and modified.
    QVERIFY(inspector->edit(QStringLiteral("count"), 700));
    bool seen = false;
    whenModal(
        ui::MainWindow::kUnsavedChangesDialog, [](QWidget* box) { QTest::keyClick(box, Qt::Key_Escape); },
        &seen);
    QVERIFY(!m_window->close());
    QVERIFY(seen);
    QVERIFY(m_window->isVisible());
    QVERIFY(m_window->isWindowModified());
    QCOMPARE(countOnDisk(), std::uint64_t(500));

    // Discard (a click on the button): closes, the file keeps its old contents.
    whenModal(
        ui::MainWindow::kUnsavedChangesDialog,
        [](QWidget* box) {
            QTest::mouseClick(static_cast<QMessageBox*>(box)->button(QMessageBox::Discard), Qt::LeftButton);
        },
        &seen);
    QVERIFY(m_window->close());
    QVERIFY(seen);
    QCOMPARE(countOnDisk(), std::uint64_t(500));

    // Save (Enter on the default button): writes the edit, then closes.
    m_window->show();
    QVERIFY(inspector->edit(QStringLiteral("count"), 900));
    whenModal(
        ui::MainWindow::kUnsavedChangesDialog, [](QWidget* box) { QTest::keyClick(box, Qt::Key_Return); },
        &seen);
    QVERIFY(m_window->close());
    QVERIFY(seen);
    QCOMPARE(countOnDisk(), std::uint64_t(900));
    QVERIFY(!m_window->isWindowModified());
}

void TestEditor::recoveryQuestionRestoreAndDiscard()
{
    // Orphans as a killed editor leaves them: a session file whose lock nobody holds.
    const QString folder = m_window->autosave()->folder();
    doc::Scene crashed = smallScene();
    crashed.sources[0].def.count = 1234;
    const QString first = folder + QStringLiteral("/session-orphan-a.keyswarm");
    doc::SceneWriter::writeFile(crashed, first);
    QCOMPARE(ui::Autosave::orphans(folder).size(), 1);

    bool seen = false;
    whenModal(
        ui::MainWindow::kRecoveryDialog,
        [](QWidget* box) {
            QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("restoreButton")), Qt::LeftButton);
        },
        &seen);
    m_window->offerRecovery();
    QVERIFY(seen);
    QCOMPARE(m_window->document()->scene().sources[0].def.count, std::uint64_t(1234));
    QVERIFY(m_window->isWindowModified());
    QVERIFY(!QFileInfo::exists(first));

    crashed.sources[0].def.count = 4321;
    const QString second = folder + QStringLiteral("/session-orphan-b.keyswarm");
    doc::SceneWriter::writeFile(crashed, second);
    whenModal(
        ui::MainWindow::kRecoveryDialog,
        [](QWidget* box) {
            QTest::mouseClick(box->findChild<QPushButton*>(QStringLiteral("discardButton")), Qt::LeftButton);
        },
        &seen);
    m_window->offerRecovery();
    QVERIFY(seen);
    QCOMPARE(m_window->document()->scene().sources[0].def.count, std::uint64_t(1234)); // untouched
    QVERIFY(!QFileInfo::exists(second));
    QCOMPARE(ui::Autosave::orphans(folder).size(), 0);
}

void TestEditor::handlesScaleAndRotateTheSelectedShape()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.1, 0.1)), canvas->toWidget(QPointF(0.5, 0.3)));
    canvas->setTool(ui::Canvas::Tool::Select);
    QVERIFY(canvas->selectedShape());
    QUndoStack* undo = m_window->document()->undoStack();
    const int count = undo->count();
    const doc::Shape& shape = m_window->document()->scene().shapes[0];
    const double pixel = canvas->toScene(QPoint(1, 0)).x() - canvas->toScene(QPoint(0, 0)).x();

    // Scale: drag the top-right corner twice as far from the centre.
    const QPointF corner = *canvas->handlePosition(ui::Canvas::Handle::ScaleTopRight);
    const QPointF centre(0.3, 0.2);
    QVERIFY(std::abs(corner.x() - 0.5) < 2 * pixel && std::abs(corner.y() - 0.3) < 2 * pixel);
    drag(canvas->viewport(), canvas->toWidget(corner), canvas->toWidget(centre + 2.0 * (corner - centre)));
    QCOMPARE(undo->count(), count + 1);
    QVERIFY2(std::abs(m_window->document()->scene().shapes[0].placement.scale - 2.0) < 0.03,
             qPrintable(QString::number(m_window->document()->scene().shapes[0].placement.scale)));
    const QPointF scaledCorner = *canvas->handlePosition(ui::Canvas::Handle::ScaleTopRight);
    QVERIFY(std::abs(scaledCorner.x() - 0.7) < 0.02 && std::abs(scaledCorner.y() - 0.4) < 0.02);
    undo->undo();
    QCOMPARE(m_window->document()->scene().shapes[0].placement.scale, 1.0);

    // Rotate: from the handle above the shape to its right, with Shift: exactly -90 degrees.
    const QPointF rotate = *canvas->handlePosition(ui::Canvas::Handle::Rotate);
    const double r = rotate.y() - centre.y();
    drag(canvas->viewport(), canvas->toWidget(rotate), canvas->toWidget(centre + QPointF(r, 0.01)),
         Qt::ShiftModifier);
    QCOMPARE(undo->count(), count + 1);
    QCOMPARE(m_window->document()->scene().shapes[0].placement.rotationDegrees, -90.0);
    // The centre stays: the bounds are the 0.4 x 0.2 rectangle turned about (0.3, 0.2), whose
    // top right corner is (0.4, 0.4) (within the pixels the rectangle was drawn to).
    const QPointF turnedCorner = *canvas->handlePosition(ui::Canvas::Handle::ScaleTopRight);
    QVERIFY2(std::abs(turnedCorner.x() - 0.4) < 3 * pixel && std::abs(turnedCorner.y() - 0.4) < 3 * pixel,
             qPrintable(QStringLiteral("%1 %2").arg(turnedCorner.x()).arg(turnedCorner.y())));
    undo->undo();
    QCOMPARE(m_window->document()->scene().shapes[0].placement.rotationDegrees, 0.0);
    QCOMPARE(shape.placement.offsetX, 0.0);
}

void TestEditor::sourceRegionsAreDrawnAndDragged()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Select);
    QCOMPARE(itemsTagged(canvas, QStringLiteral("source")), 1); // the ball of smallScene
    auto* inspector = m_window->findChild<ui::Inspector*>();
    QUndoStack* undo = m_window->document()->undoStack();
    const int count = undo->count();
    const auto& src = [&]() -> const sim::SourceDef& { return m_window->document()->scene().sources[0].def; };

    // Drag the body: the centre moves by the drag; the inspector shows the source.
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.1, 0.05)), canvas->toWidget(QPointF(0.3, 0.15)));
    QCOMPARE(canvas->selection()->kind, doc::ItemKind::Source);
    QCOMPARE(inspector->kind(), doc::ItemKind::Source);
    QVERIFY(std::abs(src().center.x() - 0.2) < 0.01 && std::abs(src().center.y() - 0.1) < 0.01);
    // Drag the size handle out: the radius follows.
    const QPointF size = *canvas->handlePosition(ui::Canvas::Handle::Size);
    QVERIFY(std::abs(size.x() - (src().center.x() + 0.3)) < 1e-9);
    drag(canvas->viewport(), canvas->toWidget(size),
         canvas->toWidget(QPointF(src().center.x() + 0.5, size.y())));
    QVERIFY(std::abs(src().radius - 0.5) < 0.01);
    QCOMPARE(undo->count(), count + 2);
    undo->undo();
    undo->undo();
    QCOMPARE(src().radius, 0.3);
    QCOMPARE(src().center.x(), 0.0);

    // A new source from a drawn shape (Points from its fill).
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.5, 0.5)), canvas->toWidget(QPointF(0.7, 0.7)));
    m_window->action(QStringLiteral("actionSourceFromShape"))->trigger();
    QCOMPARE(m_window->document()->scene().sources.size(), std::size_t(2));
    QCOMPARE(m_window->document()->scene().sources[1].fromShape, canvas->selectedShape());
    QVERIFY(m_window->sceneError().isEmpty());
}

void TestEditor::densityAreasFromShapesAreShown()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(-0.6, -0.2)), canvas->toWidget(QPointF(-0.3, 0.2)));
    const std::uint32_t left = *canvas->selectedShape();
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.3, -0.2)), canvas->toWidget(QPointF(0.6, 0.2)));
    const std::uint32_t right = *canvas->selectedShape();
    doc::Keyframe k;
    k.id = m_window->document()->scene().nextId();
    k.kind = sim::KeyframeKind::Density;
    k.activation = 10;
    k.arrival = 60;
    k.density.areas.push_back(doc::DensityArea{left, 0.0, 0, 1.0});
    m_window->document()->undoStack()->push(new doc::AddKeyframe(m_window->document(), k));
    canvas->setFocusKeyframe(k.id);
    QCOMPARE(itemsTagged(canvas, QStringLiteral("densityArea")), 1);
    canvas->selectShape(right);
    QVERIFY(canvas->addDensityAreaFromSelectedShape(k.id));
    const auto& areas = m_window->document()->scene().findKeyframe(k.id)->density.areas;
    QCOMPARE(areas.size(), std::size_t(2));
    QCOMPARE(areas[1].shape, right);
    QCOMPARE(itemsTagged(canvas, QStringLiteral("densityArea")), 2);
    QVERIFY(!canvas->addDensityAreaFromSelectedShape(k.id)); // already an area
    m_window->document()->undoStack()->undo();
    QCOMPARE(itemsTagged(canvas, QStringLiteral("densityArea")), 1);
}

void TestEditor::obstaclesAreDrawnSelectedAndEdited()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Obstacle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(-0.6, 0.4)), canvas->toWidget(QPointF(-0.45, 0.4)));
    const auto& obstacles = m_window->document()->scene().obstacles;
    QCOMPARE(obstacles.size(), std::size_t(1));
    QCOMPARE(obstacles[0].def.kind, sim::ObstacleKind::Circle);
    QVERIFY(std::abs(obstacles[0].def.radius - 0.15) < 0.01);
    QCOMPARE(itemsTagged(canvas, QStringLiteral("obstacle")), 1);
    for (const QGraphicsItem* item : canvas->scene()->items())
        if (item->data(0).toString() == QLatin1String("obstacle"))
            QCOMPARE(static_cast<const QAbstractGraphicsShapeItem*>(item)->brush().style(), Qt::BDiagPattern);

    // Selected on creation and in the inspector: restitution is an undoable edit.
    auto* inspector = m_window->findChild<ui::Inspector*>();
    QCOMPARE(canvas->selection()->kind, doc::ItemKind::Obstacle);
    QCOMPARE(inspector->kind(), doc::ItemKind::Obstacle);
    QVERIFY(inspector->edit(QStringLiteral("restitution"), 0.8));
    QCOMPARE(obstacles[0].def.restitution, 0.8);
    QVERIFY(!inspector->edit(QStringLiteral("friction"), 2.0)); // outside [0, 1]
    QVERIFY2(inspector->lastError().contains(QStringLiteral("Friction must be in [0, 1]")), qPrintable(inspector->lastError()));
    m_window->document()->undoStack()->undo();
    QCOMPARE(obstacles[0].def.restitution, 0.3);

    // Select it again by clicking, drag its radius handle.
    canvas->setTool(ui::Canvas::Tool::Select);
    canvas->select(std::nullopt);
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(-0.6, 0.42)));
    QCOMPARE(canvas->selection()->kind, doc::ItemKind::Obstacle);
    const QPointF size = *canvas->handlePosition(ui::Canvas::Handle::Size);
    drag(canvas->viewport(), canvas->toWidget(size), canvas->toWidget(QPointF(-0.35, 0.4)));
    QVERIFY(std::abs(obstacles[0].def.radius - 0.25) < 0.01);

    // A drawn shape becomes a polygon obstacle; the scene still simulates.
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.3, -0.3)), canvas->toWidget(QPointF(0.5, -0.1)));
    const std::uint32_t shape = *canvas->selectedShape();
    m_window->action(QStringLiteral("actionObstacleFromShape"))->trigger();
    QCOMPARE(obstacles.size(), std::size_t(2));
    QCOMPARE(obstacles[1].def.kind, sim::ObstacleKind::Polygon);
    QCOMPARE(obstacles[1].fromShape, std::optional<std::uint32_t>(shape));
    QCOMPARE(itemsTagged(canvas, QStringLiteral("obstacle")), 2);
    QVERIFY2(m_window->sceneError().isEmpty(), qPrintable(m_window->sceneError()));
    m_window->document()->undoStack()->undo();
    QCOMPARE(obstacles.size(), std::size_t(1));
}

void TestEditor::canvasColoursFollowThePalette()
{
    ui::Canvas* canvas = m_window->canvas();
    QPalette dark;
    dark.setColor(QPalette::Base, QColor(28, 28, 30));
    dark.setColor(QPalette::Window, QColor(45, 45, 48));
    dark.setColor(QPalette::Text, QColor(230, 230, 230));
    dark.setColor(QPalette::Mid, QColor(90, 90, 96));
    dark.setColor(QPalette::Highlight, QColor(60, 130, 220));
    const QPalette light(QColor(240, 240, 240));
    for (const QPalette& palette : {light, dark}) {
        canvas->setPalette(palette);
        const QImage image = canvas->viewport()->grab().toImage();
        QCOMPARE(image.pixelColor(2, 2), palette.color(QPalette::Base));
        const ui::Canvas::Colors c = canvas->colors();
        QCOMPARE(c.background, palette.color(QPalette::Base));
        // Every overlay colour stands out from the background by lightness.
        for (const QColor& overlay : {c.shapeLine, c.source, c.obstacle, c.densityArea})
            QVERIFY(std::abs(overlay.lightness() - c.background.lightness()) >= 60);
    }
}

void TestEditor::inspectorShowsPlausibilityMorphAndDiagnostics()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Rectangle);
    drag(canvas->viewport(), canvas->toWidget(QPointF(-0.3, -0.2)), canvas->toWidget(QPointF(0.3, 0.2)));
    const std::uint32_t square = *canvas->selectedShape();
    drag(canvas->viewport(), canvas->toWidget(QPointF(0.4, 0.3)), canvas->toWidget(QPointF(0.6, 0.5)));
    const std::uint32_t small = *canvas->selectedShape();
    doc::Keyframe k;
    k.id = m_window->document()->scene().nextId();
    k.name = "form";
    k.activation = 5;
    k.arrival = 40;
    k.target.kind = doc::TargetKind::Shape;
    k.target.shape = square;
    k.plausibility.enabled = true;
    k.plausibility.window = 8;
    k.plausibility.cadence = 4;
    m_window->document()->undoStack()->push(new doc::AddKeyframe(m_window->document(), k));

    // Pick the lane: the inspector shows the keyframe with its plausibility fields in steps.
    ui::Timeline* timeline = m_window->timeline();
    const int laneY = timeline->laneTop(0) + timeline->laneHeight() / 2;
    QTest::mouseClick(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(20)), laneY));
    auto* inspector = m_window->findChild<ui::Inspector*>();
    QCOMPARE(inspector->kind(), doc::ItemKind::Keyframe);
    QCOMPARE(inspector->itemId(), k.id);
    auto* windowRow = inspector->findChild<QWidget*>(QStringLiteral("field:plausibility.window"));
    QVERIFY(windowRow);
    auto* window = windowRow->findChild<QDoubleSpinBox*>();
    QVERIFY(window);
    QCOMPARE(window->value(), 8);
    QVERIFY(window->suffix().contains(QStringLiteral("steps")));
    QVERIFY(inspector->edit(QStringLiteral("plausibility.cadence"), 2));
    QCOMPARE(m_window->document()->scene().findKeyframe(k.id)->plausibility.cadence, std::int64_t(2));
    QVERIFY(!inspector->edit(QStringLiteral("plausibility.maxAttempts"), 0));
    QVERIFY2(inspector->lastError().contains(QStringLiteral("Candidates must be in [1, 64]")), qPrintable(inspector->lastError()));
    // The morph source: a shape chosen by name, undoable.
    auto* morph = inspector->findChild<QWidget*>(QStringLiteral("field:target.morphFrom"))->findChild<QComboBox*>();
    QVERIFY(morph);
    QVERIFY(inspector->edit(QStringLiteral("target.morphFrom"), static_cast<double>(small)));
    QCOMPARE(m_window->document()->scene().findKeyframe(k.id)->target.morphFrom,
             std::optional<std::uint32_t>(small));
    m_window->document()->undoStack()->undo();
    QVERIFY(!m_window->document()->scene().findKeyframe(k.id)->target.morphFrom);

    // Diagnostics from the simulation at the playhead.
    m_window->playback()->seek(30);
    QVERIFY(waitForShownFrame(m_window->playback(), 30));
    QTRY_VERIFY(inspector->diagnosticsText().contains(QStringLiteral("mean g")));
    const auto& all = m_window->playback()->shownFrame()->diagnostics;
    const auto d = std::find_if(all.begin(), all.end(), [&](const auto& x) { return x.keyframeId == k.id; });
    QVERIFY(d != all.end());
    QVERIFY(d->evaluations > 0);
    QVERIFY2(inspector->diagnosticsText().contains(QStringLiteral("(%1 evaluations)").arg(d->evaluations)),
             qPrintable(inspector->diagnosticsText()));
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
    window.autosave()->flush();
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
