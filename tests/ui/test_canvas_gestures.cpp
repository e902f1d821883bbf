// Issue 23's rough edges of a real session, with real mouse and key events in a real MainWindow,
// each checked in the saved document: one-shot tools hand the canvas back to Select (Shift keeps
// them, Escape always leaves them); the selection wins over what is drawn on top of it, and
// Alt+click goes through what is under the pointer, saying so in the status bar; Add > Source and
// Add > Force cover the whole shot whatever the playhead; and a bare ball source renders as soft
// smoke, not a solid white disc.
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/scene_builder.h"
#include "geometry/shape.h"
#include "main_window.h"
#include "playback_controller.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"
#include "timeline.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMenuBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

QAction* actionNamed(QWidget* w, const QString& text)
{
    for (QAction* a : w->actions())
        if (a->text().remove(QLatin1Char('&')) == text)
            return a;
    return nullptr;
}

} // namespace

class TestCanvasGestures : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void oneShotToolsHandBackToSelect();
    void shiftKeepsTheToolAndEscapeLeavesIt();
    void theSelectionWinsOverWhatIsOnTop();
    void altClickGoesThroughWhatIsUnderThePointer();
    void newSourcesAndForcesCoverTheWholeShot();
    void aBareBallSourceLooksLikeSmoke();
    void aSourceFromTextIsSizedByTheGlyphs();

private:
    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }
    ui::Canvas* canvas() const { return m_window->canvas(); }
    QPoint at(double x, double y) const { return canvas()->toWidget(QPointF(x, y)); }
    /// Saves with the editor's own Save and reads the file back as JSON.
    QJsonObject saved();
    /// Clicks through the menu bar: the menu, then each submenu, then the entry, by their words.
    void clickMenu(const QStringList& path);
    int textShapes();

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
    int m_saves = 0;
};

void TestCanvasGestures::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestCanvasGestures::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow(); // shortcuts go to the active window (no window manager here)
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(testing::authoringScene());
    m_window->playback()->pause();
}

void TestCanvasGestures::cleanup()
{
    undo()->setClean();
    delete m_window;
    m_window = nullptr;
}

QJsonObject TestCanvasGestures::saved()
{
    const QString path = m_tmp.filePath(QStringLiteral("saved%1.keyswarm").arg(++m_saves));
    if (!m_window->saveTo(path))
        return {};
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object();
}

int TestCanvasGestures::textShapes()
{
    int n = 0;
    for (const QJsonValue& s : saved().value(QStringLiteral("shapes")).toArray())
        n += s.toObject().value(QStringLiteral("origin")).toString() == QLatin1String("text") ? 1 : 0;
    return n;
}

void TestCanvasGestures::clickMenu(const QStringList& path)
{
    QMenuBar* bar = m_window->menuBar();
    QAction* top = actionNamed(bar, path.front());
    QVERIFY2(top && top->menu(), qPrintable(path.front()));
    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(top).center());
    QMenu* menu = top->menu();
    QTRY_VERIFY(menu->isVisible());
    for (qsizetype i = 1; i < path.size(); ++i) {
        QAction* a = actionNamed(menu, path[i]);
        QVERIFY2(a, qPrintable(path[i]));
        QTest::mouseMove(menu, menu->actionGeometry(a).center());
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(a).center());
        if (i + 1 < path.size()) {
            QVERIFY2(a->menu(), qPrintable(path[i]));
            menu = a->menu();
            QTRY_VERIFY(menu->isVisible());
        }
    }
    QTRY_VERIFY(!top->menu()->isVisible()); // the entry was triggered and the menus closed
}

void TestCanvasGestures::oneShotToolsHandBackToSelect()
{
    QAction* select = m_window->action(QStringLiteral("actionToolSelect"));
    QVERIFY(select);
    // Text: T, one click places the text; the next click selects instead of making a second one.
    QTest::keyClick(canvas(), Qt::Key_T);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Text);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(-0.2, -0.7));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QVERIFY(select->isChecked());
    QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("back to Select")),
             qPrintable(m_window->statusBar()->currentMessage()));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(1.2, 0.8));
    QCOMPARE(textShapes(), 1);

    // Ball source (B), box source (X) and obstacle circle (O): one drag each, then Select.
    const std::size_t sources = scene().sources.size();
    QTest::keyClick(canvas(), Qt::Key_B);
    testing::drag(canvas()->viewport(), at(0.0, -0.5), at(0.2, -0.5));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QTest::keyClick(canvas(), Qt::Key_X);
    testing::drag(canvas()->viewport(), at(-1.2, -0.8), at(-0.9, -0.6));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QTest::keyClick(canvas(), Qt::Key_O);
    testing::drag(canvas()->viewport(), at(1.0, -0.5), at(1.1, -0.5));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QVERIFY(select->isChecked());
    // A drag on empty canvas with Select adds nothing more.
    testing::drag(canvas()->viewport(), at(1.5, 0.9), at(1.6, 0.9));
    const QJsonObject doc = saved();
    QCOMPARE(doc.value(QStringLiteral("sources")).toArray().size(), qsizetype(sources + 1 + 1));
    QCOMPARE(doc.value(QStringLiteral("obstacles")).toArray().size(), qsizetype(2));

    // A tiny drag places nothing, so the tool stays armed for the real one.
    QTest::keyClick(canvas(), Qt::Key_B);
    testing::drag(canvas()->viewport(), at(0.0, 0.7), at(0.0, 0.7) + QPoint(1, 0));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::SourceBall);
}

void TestCanvasGestures::shiftKeepsTheToolAndEscapeLeavesIt()
{
    QTest::keyClick(canvas(), Qt::Key_T);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ShiftModifier, at(-0.8, -0.7));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Text);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(0.8, -0.7));
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QCOMPARE(textShapes(), 2);

    QTest::keyClick(canvas(), Qt::Key_B);
    testing::drag(canvas()->viewport(), at(0.0, -0.5), at(0.2, -0.5), Qt::ShiftModifier);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::SourceBall);
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QVERIFY(m_window->action(QStringLiteral("actionToolSelect"))->isChecked());

    // Escape leaves a drawing tool too, dropping the half-drawn polygon.
    QTest::keyClick(canvas(), Qt::Key_P);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Polygon);
    const std::size_t shapes = scene().shapes.size();
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(-1.0, 0.6));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(-0.8, 0.6));
    QTest::keyClick(canvas(), Qt::Key_Escape);
    QCOMPARE(canvas()->tool(), ui::Canvas::Tool::Select);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(-0.8, 0.8));
    QCOMPARE(scene().shapes.size(), shapes);
    QCOMPARE(saved().value(QStringLiteral("sources")).toArray().size(), qsizetype(3));
}

/// Over the ball source (1, centre (-0.5, 0), radius 0.2): a square shape "cover" drawn on top of
/// it and a small circle obstacle "pebble" at (-0.45, 0.05).
static void coverTheBall(doc::Document* document)
{
    doc::Shape cover;
    cover.id = document->scene().nextId();
    cover.name = "cover";
    cover.origin = doc::ShapeOrigin::Drawn;
    cover.paths = geometry::pathsFrom(
        geometry::Shape{{{geometry::Ring{{{-0.75, -0.25}, {-0.25, -0.25}, {-0.25, 0.25}, {-0.75, 0.25}}}, {}}}});
    document->undoStack()->push(new doc::AddShape(document, cover));
    doc::Obstacle pebble;
    pebble.def.id = document->scene().nextId();
    pebble.def.name = "pebble";
    pebble.def.kind = sim::ObstacleKind::Circle;
    pebble.def.center = sim::Vec3(-0.45, 0.05, 0.0);
    pebble.def.radius = 0.06;
    document->undoStack()->push(new doc::AddObstacle(document, pebble));
}

void TestCanvasGestures::theSelectionWinsOverWhatIsOnTop()
{
    coverTheBall(m_window->document());
    const std::uint32_t cover = scene().shapes.back().id;
    // Pick the ball in the outliner's way (the selection), then drag its centre handle: the ball
    // moves, the square drawn over it does not.
    canvas()->select(ui::Canvas::Selection{doc::ItemKind::Source, 1});
    testing::drag(canvas()->viewport(), at(-0.5, 0.0), at(-0.5, -0.3));
    QJsonObject doc = saved();
    QJsonObject ball = doc.value(QStringLiteral("sources")).toArray().at(0).toObject();
    QJsonArray centre = ball.value(QStringLiteral("center")).toArray();
    QVERIFY2(std::abs(centre.at(1).toDouble() + 0.3) < 0.02, qPrintable(QJsonDocument(ball).toJson()));
    QJsonObject coverJson = doc.value(QStringLiteral("shapes")).toArray().last().toObject();
    QVERIFY2(!coverJson.value(QStringLiteral("placement")).toObject().contains(QStringLiteral("offset")),
             qPrintable(QJsonDocument(coverJson).toJson()));

    // Its body too, away from the handles, where the square lies on top: the ball moves again.
    testing::drag(canvas()->viewport(), at(-0.62, -0.18), at(-0.62, 0.02));
    doc = saved();
    ball = doc.value(QStringLiteral("sources")).toArray().at(0).toObject();
    centre = ball.value(QStringLiteral("center")).toArray();
    QVERIFY2(std::abs(centre.at(1).toDouble() + 0.1) < 0.02, qPrintable(QJsonDocument(ball).toJson()));
    QCOMPARE(scene().findShape(cover)->placement, doc::Placement{});
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Source, 1}));

    // A click that does not drag picks what is on top, and a drag then moves that.
    const double ballY = scene().findSource(1)->def.center.y();
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(-0.62, 0.02));
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Shape, cover}));
    testing::drag(canvas()->viewport(), at(-0.62, 0.02), at(-0.42, 0.02));
    QVERIFY(std::abs(scene().findShape(cover)->placement.offsetX - 0.2) < 0.02);
    QCOMPARE(scene().findSource(1)->def.center.y(), ballY);
}

void TestCanvasGestures::altClickGoesThroughWhatIsUnderThePointer()
{
    coverTheBall(m_window->document());
    const std::uint32_t cover = scene().shapes.back().id;
    const std::uint32_t pebble = scene().obstacles.back().def.id;
    const QPoint here = at(-0.45, 0.05); // the cover, the pebble and the ball
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Shape, cover}));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Obstacle, pebble}));
    QCOMPARE(m_window->statusBar()->currentMessage(),
             QString::fromUtf8("Alt+click: 2 of 3 under the pointer \u2014 obstacle \u201cpebble\u201d"));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Source, 1}));
    QCOMPARE(m_window->statusBar()->currentMessage(),
             QString::fromUtf8("Alt+click: 3 of 3 under the pointer \u2014 source \u201cball\u201d"));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Shape, cover}));
    QVERIFY(m_window->statusBar()->currentMessage().startsWith(QStringLiteral("Alt+click: 1 of 3")));
    // Ctrl+click does the same where the window manager takes Alt+click for moving windows.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ControlModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Obstacle, pebble}));
    QCOMPARE(m_window->statusBar()->currentMessage(),
             QString::fromUtf8("Ctrl+click: 2 of 3 under the pointer \u2014 obstacle \u201cpebble\u201d"));
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ControlModifier, here);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::ControlModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Shape, cover}));

    // Alt+click to the ball, then drag it from there: the ball moves under the other two.
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, here);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, Qt::AltModifier, here);
    QCOMPARE(canvas()->selection(), std::optional(ui::Canvas::Selection{doc::ItemKind::Source, 1}));
    testing::drag(canvas()->viewport(), here, at(-0.45, 0.35));
    const QJsonObject doc = saved();
    const QJsonArray centre =
        doc.value(QStringLiteral("sources")).toArray().at(0).toObject().value(QStringLiteral("center")).toArray();
    QVERIFY(std::abs(centre.at(1).toDouble() - 0.3) < 0.02);
    QVERIFY(std::abs(scene().findObstacle(pebble)->def.center.y() - 0.05) < 1e-12);
    QCOMPARE(scene().findShape(cover)->placement, doc::Placement{});
}

void TestCanvasGestures::newSourcesAndForcesCoverTheWholeShot()
{
    m_window->document()->resetScene(doc::Scene{});
    auto* frameBox = m_window->timeline()->findChild<QSpinBox*>(QStringLiteral("timelineFrameBox"));
    QVERIFY(frameBox);
    QTest::mouseDClick(frameBox, Qt::LeftButton);
    QTest::keyClick(frameBox, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(frameBox, QStringLiteral("114"));
    QTest::keyClick(frameBox, Qt::Key_Return);
    QTRY_COMPARE(m_window->playback()->currentFrame(), 114);

    clickMenu({QStringLiteral("Add"), QStringLiteral("Source"), QStringLiteral("Add Ball Source")});
    clickMenu({QStringLiteral("Add"), QStringLiteral("Force"), QStringLiteral("Turbulence")});
    clickMenu({QStringLiteral("Add"), QStringLiteral("Keyframe"), QStringLiteral("Colour Keyframe")});
    const QJsonObject doc = saved();
    const QJsonArray sources = doc.value(QStringLiteral("sources")).toArray();
    const QJsonArray forces = doc.value(QStringLiteral("forces")).toArray();
    const QJsonArray keyframes = doc.value(QStringLiteral("keyframes")).toArray();
    QCOMPARE(sources.size(), qsizetype(1));
    QCOMPARE(forces.size(), qsizetype(1));
    QCOMPARE(keyframes.size(), qsizetype(1));
    QCOMPARE(forces.at(0).toObject().value(QStringLiteral("kind")).toString(), QStringLiteral("turbulence"));
    // The whole shot: frame 0 (the written default, so left out) and no end.
    QCOMPARE(sources.at(0).toObject().value(QStringLiteral("startFrame")).toDouble(0.0), 0.0);
    QCOMPARE(forces.at(0).toObject().value(QStringLiteral("startFrame")).toDouble(0.0), 0.0);
    QVERIFY(!forces.at(0).toObject().contains(QStringLiteral("endFrame")));
    // A keyframe still starts at the playhead.
    QCOMPARE(keyframes.at(0).toObject().value(QStringLiteral("activation")).toDouble(), 114.0);
}

void TestCanvasGestures::aBareBallSourceLooksLikeSmoke()
{
    // Add > Ball Source on an empty scene, and the ball tool's drawn ball: frame 0 through the CPU
    // renderer with the scene's own look (additive blending).
    m_window->document()->resetScene(doc::Scene{});
    m_window->action(QStringLiteral("actionAddSourceBall"))->trigger();
    QCOMPARE(scene().sources.size(), std::size_t(1));
    QTest::keyClick(canvas(), Qt::Key_B);
    const doc::Source added = scene().sources.front();
    const QPointF drawnAt(1.1, -0.5);
    testing::drag(canvas()->viewport(), at(drawnAt.x(), drawnAt.y()), at(drawnAt.x() + 0.3, drawnAt.y()));
    QCOMPARE(scene().sources.size(), std::size_t(2));
    const doc::Source drawn = scene().sources.back();

    for (const doc::Source& source : {added, drawn}) {
        doc::Scene one;
        one.sources.push_back(source);
        const sim::SceneDef def = doc::toSceneDef(one, QDir::current());
        sim::World world(def, {2});
        world.advanceTo(one.settings.substeps); // frame 1
        render::SplatRenderer renderer(doc::renderSettingsOf(one.settings));
        const render::Camera camera = doc::cameraOf(one.settings);
        const QImage image = renderer.render(render::ParticleView::fromBuffer(world.particles()), camera);
        QVERIFY(!image.isNull());
        const QString name = QStringLiteral("bare_%1.png").arg(QString::fromStdString(source.def.name).replace(' ', '_'));
        image.save(name);
        // Inside the ball seen from the front: mean linear value and the share of pixels at white.
        const std::vector<float> linear = renderer.linearFrame();
        const QPointF c(source.def.center.x(), source.def.center.y());
        const double r = source.def.radius;
        double sum = 0.0;
        std::size_t inside = 0, white = 0;
        for (int y = 0; y < camera.height; ++y)
            for (int x = 0; x < camera.width; ++x) {
                const double dx = camera.toPixelX(c.x()) - (x + 0.5);
                const double dy = camera.toPixelY(c.y()) - (y + 0.5);
                if (std::hypot(dx, dy) > 0.8 * r * camera.pixelsPerUnit())
                    continue;
                const float* px = &linear[(static_cast<std::size_t>(y) * camera.width + x) * 4];
                const double v = (px[0] + px[1] + px[2]) / 3.0;
                sum += v;
                ++inside;
                white += std::min({px[0], px[1], px[2]}) >= 1.0f ? 1 : 0;
            }
        QVERIFY(inside > 100);
        const double mean = sum / static_cast<double>(inside);
        const double whiteShare = static_cast<double>(white) / static_cast<double>(inside);
        qInfo("%s: %zu particles, size %.4f, opacity %.3f: mean %.3f inside 0.8 r, %.4f of it at white (%s)",
              source.def.name.c_str(), static_cast<std::size_t>(source.def.count), source.def.size,
              source.def.color.w(), mean, whiteShare, qPrintable(name));
        QVERIFY2(mean < 0.6, qPrintable(QString::number(mean)));
        QVERIFY2(mean > 0.1, qPrintable(QString::number(mean))); // still smoke, not nothing
        QVERIFY2(whiteShare < 0.01, qPrintable(QString::number(whiteShare)));
    }

    // Add > Colour Keyframe on that ball: after its blend the whole ball is orange, not a white
    // disc with an orange rim.
    m_window->document()->undoStack()->undo(); // the drawn ball
    m_window->action(QStringLiteral("actionAddColorKeyframe"))->trigger();
    QCOMPARE(scene().keyframes.size(), std::size_t(1));
    const doc::Keyframe colour = scene().keyframes.front();
    const sim::SceneDef def = doc::toSceneDef(scene(), QDir::current());
    sim::World world(def, {2});
    world.advanceTo(static_cast<std::int64_t>(colour.arrival + 1.0) * scene().settings.substeps);
    render::SplatRenderer renderer(doc::renderSettingsOf(scene().settings));
    const render::Camera camera = doc::cameraOf(scene().settings);
    renderer.render(render::ParticleView::fromBuffer(world.particles()), camera).save(QStringLiteral("bare_colour.png"));
    const std::vector<float> linear = renderer.linearFrame();
    const doc::Source& ball = scene().sources.front();
    double red = 0.0, blue = 0.0;
    std::size_t inside = 0, white = 0;
    for (int y = 0; y < camera.height; ++y)
        for (int x = 0; x < camera.width; ++x) {
            const double dx = camera.toPixelX(ball.def.center.x()) - (x + 0.5);
            const double dy = camera.toPixelY(ball.def.center.y()) - (y + 0.5);
            if (std::hypot(dx, dy) > 0.5 * ball.def.radius * camera.pixelsPerUnit())
                continue; // the middle of the ball, where a saturated disc is white
            const float* px = &linear[(static_cast<std::size_t>(y) * camera.width + x) * 4];
            red += px[0];
            blue += px[2];
            ++inside;
            white += std::min({px[0], px[1], px[2]}) >= 1.0f ? 1 : 0;
        }
    qInfo("colour keyframe: middle of the ball red %.3f, blue %.3f, %zu of %zu pixels white", red / inside,
          blue / inside, white, inside);
    QVERIFY(red > 4.0 * blue);
    QCOMPARE(white, std::size_t(0));
}

void TestCanvasGestures::aSourceFromTextIsSizedByTheGlyphs()
{
    // A text is fitted into a box far wider than its glyphs: a source filling it takes its particle
    // size from the glyphs' area (measured on the canvas outline), not from the box.
    m_window->document()->resetScene(doc::Scene{});
    canvas()->setTextOptions(QStringLiteral("Hi"), QStringLiteral("DejaVu Sans"), 0.5);
    QTest::keyClick(canvas(), Qt::Key_T);
    QTest::mouseClick(canvas()->viewport(), Qt::LeftButton, {}, at(0.0, 0.0));
    QCOMPARE(scene().shapes.size(), std::size_t(1));
    const std::uint32_t text = scene().shapes.front().id;
    const double glyphs = geometry::area(doc::resolveShape(scene(), 0, QDir::current()).shape);
    const auto measured = canvas()->shapeArea(text);
    QVERIFY(measured);
    QVERIFY2(std::abs(*measured - glyphs) < 0.05 * glyphs,
             qPrintable(QStringLiteral("%1 vs %2").arg(*measured).arg(glyphs)));
    const geometry::Bounds& fit = *scene().shapes.front().placement.fit;
    QVERIFY(glyphs < 0.2 * (fit.max.x() - fit.min.x()) * (fit.max.y() - fit.min.y()));

    canvas()->selectShape(text);
    m_window->action(QStringLiteral("actionAddSourceFromShape"))->trigger(); // Add > Source from Shape
    canvas()->selectShape(text);
    m_window->action(QStringLiteral("actionSourceFromShape"))->trigger(); // Draw > New Source from Shape
    QCOMPARE(scene().sources.size(), std::size_t(2));
    for (const doc::Source& s : scene().sources) {
        QCOMPARE(s.fromShape, std::optional(text));
        QVERIFY2(std::abs(s.def.size - 4.0 * std::sqrt(*measured / 6000.0)) < 1e-9, qPrintable(QString::number(s.def.size)));
        QCOMPARE(s.def.color.w(), 0.016);
    }
}

QTEST_MAIN(TestCanvasGestures)
#include "test_canvas_gestures.moc"
