// An artist's first effect, end to end with mouse and keys and no file opened: File > New picks
// "Smoke forms text", a typed word, the colour set through the inspector's colour button, save and
// reopen, then an export whose last frame shows the word in that colour (checked by pixels against
// a raster of the text shape). The Add menu puts every kind of item where the playhead says.
//
// KEYSWARM_TUTORIAL_SHOTS=DIR saves window grabs of each step for docs/tutorials.md
// (docs/take_tutorial_screenshots.sh runs this under Xvfb).
#include "canvas.h"
#include "document/commands/item_commands.h"
#include "document/document.h"
#include "document/fields/item_fields.h"
#include "document/scene_builder.h"
#include "document/templates.h"
#include "export_dialog.h"
#include "inspector.h"
#include "main_window.h"
#include "playback_controller.h"
#include "render/camera.h"
#include "template_gallery.h"
#include "timeline.h"

#include <QColorDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>
#include <functional>

using namespace ks;

namespace {

constexpr int kTimeoutMs = 120000;

/// Runs `answer` on the next modal widget that `matches`, inside that widget's own event loop.
void whenModal(std::function<bool(QWidget*)> matches, std::function<void(QWidget*)> answer, bool* seen)
{
    *seen = false;
    auto* timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout,
                     [timer, matches = std::move(matches), answer = std::move(answer), seen] {
                         QWidget* modal = QApplication::activeModalWidget();
                         if (!modal || !matches(modal))
                             return;
                         timer->stop();
                         timer->deleteLater();
                         *seen = true;
                         answer(modal);
                     });
    timer->start();
}

bool named(QWidget* w, const char* name)
{
    return w->objectName() == QLatin1String(name);
}

/// Replaces a line edit's or spin box's text as a user does: click, select all, type.
void typeInto(QWidget* field, const QString& text)
{
    QTest::mouseClick(field, Qt::LeftButton);
    QTest::keyClick(field, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(field, text);
}

void shoot(QWidget* w, const QString& name)
{
    const QString dir = qEnvironmentVariable("KEYSWARM_TUTORIAL_SHOTS");
    if (dir.isEmpty())
        return;
    QDir().mkpath(dir);
    QTest::qWait(300); // let the viewport draw the frame it was given
    w->grab().save(QDir(dir).filePath(name + QStringLiteral(".png")));
}

/// Hue in degrees of an sRGB colour.
double hueOf(double r, double g, double b)
{
    return QColor::fromRgbF(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b)).hueF() *
           360.0;
}

double hueDistance(double a, double b)
{
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360.0 - d);
}

} // namespace

class TestAuthoring : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(m_tmp.isValid());
        QStandardPaths::setTestModeEnabled(true);
    }

    void init()
    {
        m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
        m_window->resize(1280, 800);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window));
        m_window->activateWindow(); // shortcuts go to the active window (Xvfb has no window manager)
        QVERIFY(QTest::qWaitForWindowActive(m_window));
    }

    void cleanup()
    {
        m_window->document()->undoStack()->setClean(); // no unsaved-changes prompt
        delete m_window;
        m_window = nullptr;
    }

    void fromFileNewToAnExportedWordInColour();
    void theAddMenuPutsItemsAtThePlayhead();

private:
    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestAuthoring::fromFileNewToAnExportedWordInColour()
{
    const QString word = QStringLiteral("Hey");
    // File > New: the gallery opens with "Smoke forms text" selected; type the word, Enter.
    bool galleryShown = false;
    whenModal([](QWidget* w) { return named(w, ui::TemplateGallery::kObjectName); },
              [&](QWidget* gallery) {
                  auto* list = gallery->findChild<QListWidget*>(QStringLiteral("templateList"));
                  QVERIFY(list);
                  QCOMPARE(list->currentRow(), 0);
                  QCOMPARE(list->currentItem()->text(), QStringLiteral("Smoke forms text"));
                  typeInto(gallery->findChild<QSpinBox*>(QStringLiteral("templateParticles")),
                           QStringLiteral("3000"));
                  auto* text = gallery->findChild<QLineEdit*>(QStringLiteral("templateText"));
                  typeInto(text, word);
                  shoot(gallery, QStringLiteral("tutorial-1-gallery"));
                  QTest::keyClick(text, Qt::Key_Return);
              },
              &galleryShown);
    QTest::keyClick(m_window, Qt::Key_N, Qt::ControlModifier);
    QTRY_VERIFY_WITH_TIMEOUT(galleryShown, kTimeoutMs);

    doc::Document* document = m_window->document();
    const doc::Scene& scene = document->scene();
    QCOMPARE(scene.sources.size(), std::size_t(1));
    QCOMPARE(scene.sources.front().def.count, std::uint64_t(3000));
    QVERIFY(scene.forces.size() >= 2);
    const doc::Keyframe* formed = scene.findKeyframe(doc::kTemplateFormKeyframe);
    QVERIFY(formed && formed->kind == sim::KeyframeKind::Position &&
            formed->target.kind == doc::TargetKind::Shape);
    const doc::Keyframe form = *formed; // a copy: reopening replaces the scene
    const doc::Shape* text = scene.findShape(form.target.shape);
    QVERIFY(text && text->origin == doc::ShapeOrigin::Text);
    QCOMPARE(text->text.text, word);
    QVERIFY(document->filePath().isEmpty());
    const int arrival = static_cast<int>(form.arrival);

    // A new document plays at once; Space pauses it, then scrub to the arrival: drag the playhead
    // along the ruler.
    QTRY_VERIFY_WITH_TIMEOUT(m_window->playback()->isPlaying(), kTimeoutMs);
    ui::Timeline* timeline = m_window->timeline();
    timeline->setFocus();
    QTest::keyClick(timeline, Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(!m_window->playback()->isPlaying(), 20000);
    const int rulerY = timeline->rulerHeight() / 2;
    QTest::mousePress(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(10)), rulerY));
    QTest::mouseMove(timeline, QPoint(int(timeline->frameToX(arrival / 2)), rulerY));
    QTest::mouseMove(timeline, QPoint(int(timeline->frameToX(arrival)), rulerY));
    QTest::mouseRelease(timeline, Qt::LeftButton, {}, QPoint(int(timeline->frameToX(arrival)), rulerY));
    QTRY_COMPARE_WITH_TIMEOUT(m_window->playback()->currentFrame(), arrival, kTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(m_window->playback()->shownFrame() &&
                                 m_window->playback()->shownFrame()->frame == arrival,
                             kTimeoutMs);
    shoot(m_window, QStringLiteral("tutorial-2-formed"));

    // The colour keyframe's lane (the second) shows it in the inspector; its colour button opens
    // QColorDialog, where the colour is typed into the HTML field.
    const int colourLane = 1;
    QCOMPARE(scene.keyframes[colourLane].id, doc::kTemplateColourKeyframe);
    QTest::mouseClick(timeline, Qt::LeftButton, {},
                      QPoint(int(timeline->frameToX((form.activation + form.arrival) / 2)),
                             timeline->laneTop(colourLane) + timeline->laneHeight() / 2));
    auto* inspector = m_window->findChild<ui::Inspector*>();
    QTRY_COMPARE(inspector->itemId(), doc::kTemplateColourKeyframe);
    auto* row = inspector->findChild<QWidget*>(QStringLiteral("field:attributes.color"));
    QVERIFY(row);
    auto* button = row->findChild<QPushButton*>(QStringLiteral("colorButton"));
    QVERIFY(button);
    const QColor chosen(40, 150, 255); // sky blue, sRGB
    bool colourShown = false;
    whenModal([](QWidget* w) { return named(w, "colorDialog"); },
              [&](QWidget* dialog) {
                  QLineEdit* html = nullptr;
                  for (QLineEdit* e : dialog->findChildren<QLineEdit*>())
                      if (e->text().startsWith(QLatin1Char('#')))
                          html = e;
                  QVERIFY(html);
                  // The dialog shows no alpha (the inspector row has its own box): #RRGGBB. Were
                  // it #AARRGGBB, the alpha would be kept.
                  const QString alpha = html->text().size() == 9 ? html->text().mid(1, 2) : QString();
                  typeInto(html, QStringLiteral("#") + alpha + chosen.name().mid(1));
                  shoot(dialog, QStringLiteral("tutorial-3-colour"));
                  QTest::keyClick(html, Qt::Key_Return);
              },
              &colourShown);
    QTest::mouseClick(button, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(colourShown, kTimeoutMs);
    const doc::Keyframe colour = *scene.findKeyframe(doc::kTemplateColourKeyframe);
    QVERIFY(colour.attributes.color);
    QVERIFY2(std::abs((*colour.attributes.color)[2] - 1.0) < 1e-9, "the typed colour reached the document");
    QVERIFY((*colour.attributes.color)[0] < 0.05);

    // Save, reopen: the same document.
    const doc::Scene made = scene;
    const QString path = m_tmp.filePath(QStringLiteral("hey.keyswarm"));
    QVERIFY(m_window->saveTo(path));
    QVERIFY(m_window->openFile(path));
    QCOMPARE(document->scene(), made);

    // Export the ten frames up to the arrival through the export dialog (Ctrl+E).
    const QString out = m_tmp.filePath(QStringLiteral("frames"));
    bool exportShown = false;
    whenModal(
        [](QWidget* w) { return w->findChild<QPushButton*>(QStringLiteral("exportStart")) != nullptr; },
        [&](QWidget* dialog) {
            typeInto(dialog->findChild<QLineEdit*>(QStringLiteral("exportOutputDir")), out);
            typeInto(dialog->findChild<QSpinBox*>(QStringLiteral("exportLastFrame")),
                     QString::number(arrival));
            typeInto(dialog->findChild<QSpinBox*>(QStringLiteral("exportFirstFrame")),
                     QString::number(arrival - 9));
            shoot(dialog, QStringLiteral("tutorial-4-export"));
            QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportStart")), Qt::LeftButton);
            auto* exporter = qobject_cast<ui::ExportDialog*>(dialog);
            QVERIFY(exporter && exporter->isRunning());
            QTRY_VERIFY_WITH_TIMEOUT(!exporter->isRunning(), kTimeoutMs);
            QVERIFY2(exporter->result().ok, qPrintable(exporter->result().error));
            QCOMPARE(exporter->result().framesWritten, std::int64_t(10));
            QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportClose")), Qt::LeftButton);
        },
        &exportShown);
    m_window->activateWindow(); // back from the colour dialog
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    QTest::keyClick(m_window, Qt::Key_E, Qt::ControlModifier);
    QTRY_VERIFY_WITH_TIMEOUT(exportShown, kTimeoutMs);
    const QStringList frames = QDir(out).entryList({QStringLiteral("frame_*.png")}, QDir::Files, QDir::Name);
    QCOMPARE(frames.size(), 10);
    const QImage last(
        QDir(out).filePath(QStringLiteral("frame_%1.png").arg(arrival, 4, 10, QLatin1Char('0'))));
    QVERIFY(!last.isNull());

    // The word's area in the frame: the placed text shape through the export camera, widened by
    // the sprites' radius (a sprite centred on the glyph's edge spills past it).
    const doc::Scene& reopened = document->scene();
    const auto shapeIndex = static_cast<std::size_t>(
        std::find_if(reopened.shapes.begin(), reopened.shapes.end(),
                     [&](const doc::Shape& s) { return s.id == form.target.shape; }) -
        reopened.shapes.begin());
    const geometry::Shape glyphs = doc::resolveShape(reopened, shapeIndex, QDir(m_tmp.path())).shape;
    const render::Camera camera = doc::cameraOf(reopened.settings);
    QCOMPARE(last.size(), QSize(camera.width, camera.height));
    QPainterPath outline;
    outline.setFillRule(Qt::OddEvenFill);
    for (const geometry::PolygonWithHoles& part : glyphs.parts)
        for (const geometry::Ring* ring : [&] {
                 std::vector<const geometry::Ring*> rings{&part.outer};
                 for (const geometry::Ring& h : part.holes)
                     rings.push_back(&h);
                 return rings;
             }()) {
            QPolygonF polygon;
            for (const geometry::Point& p : ring->points)
                polygon << QPointF(camera.toPixelX(p.x()), camera.toPixelY(p.y()));
            outline.addPolygon(polygon);
            outline.closeSubpath();
        }
    QImage area(last.size(), QImage::Format_Grayscale8);
    area.fill(0);
    {
        QPainter p(&area);
        p.setRenderHint(QPainter::Antialiasing);
        const double spill = 2.0 * (*colour.attributes.size) * camera.pixelsPerUnit() + 2.0;
        p.setPen(QPen(Qt::white, spill));
        p.setBrush(Qt::white);
        p.drawPath(outline);
    }
    QImage glyphOnly(last.size(), QImage::Format_Grayscale8);
    glyphOnly.fill(0);
    {
        QPainter p(&glyphOnly);
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        p.drawPath(outline);
    }

    const QImage frame = last.convertToFormat(QImage::Format_RGB32);
    std::size_t coloured = 0, inside = 0, glyphPixels = 0, glyphCovered = 0;
    double sumR = 0, sumG = 0, sumB = 0;
    for (int y = 0; y < frame.height(); ++y) {
        const auto* row = reinterpret_cast<const QRgb*>(frame.constScanLine(y));
        const uchar* in = area.constScanLine(y);
        const uchar* glyph = glyphOnly.constScanLine(y);
        for (int x = 0; x < frame.width(); ++x) {
            const bool lit = std::max({qRed(row[x]), qGreen(row[x]), qBlue(row[x])}) > 40;
            if (glyph[x] > 128) {
                ++glyphPixels;
                glyphCovered += lit ? 1 : 0;
            }
            if (!lit)
                continue;
            ++coloured;
            inside += in[x] > 0 ? 1 : 0;
            sumR += qRed(row[x]);
            sumG += qGreen(row[x]);
            sumB += qBlue(row[x]);
        }
    }
    QVERIFY(coloured > 0 && glyphPixels > 0);
    const double insideFraction = static_cast<double>(inside) / static_cast<double>(coloured);
    const double coverage = static_cast<double>(glyphCovered) / static_cast<double>(glyphPixels);
    const double hue = hueOf(sumR / coloured / 255.0, sumG / coloured / 255.0, sumB / coloured / 255.0);
    qInfo("last exported frame: %.1f%% of %zu lit pixels inside the word, %.1f%% of the glyph area lit, "
          "mean hue %.1f (chosen %.1f)",
          100.0 * insideFraction, coloured, 100.0 * coverage, hue, chosen.hueF() * 360.0);
    QVERIFY2(insideFraction >= 0.8, "the lit pixels form the word");
    QVERIFY2(coverage >= 0.5, "the word is filled, not sprinkled");
    QVERIFY2(hueDistance(hue, chosen.hueF() * 360.0) < 15.0, "the word is in the chosen colour");
}

void TestAuthoring::theAddMenuPutsItemsAtThePlayhead()
{
    bool galleryShown = false;
    whenModal([](QWidget* w) { return named(w, ui::TemplateGallery::kObjectName); },
              [&](QWidget* gallery) {
                  auto* list = gallery->findChild<QListWidget*>(QStringLiteral("templateList"));
                  QTest::keyClick(list, Qt::Key_End); // "Empty"
                  QTest::keyClick(list, Qt::Key_Return);
              },
              &galleryShown);
    QTest::keyClick(m_window, Qt::Key_N, Qt::ControlModifier);
    QTRY_VERIFY_WITH_TIMEOUT(galleryShown, kTimeoutMs);
    doc::Document* document = m_window->document();
    QCOMPARE(document->scene(), doc::Scene{});
    m_window->playback()->pause();

    QMenu* add = m_window->findChild<QMenu*>(QStringLiteral("addMenu"));
    QVERIFY(add && m_window->menuBar()->actions().contains(add->menuAction()));
    const auto trigger = [&](const char* name) {
        QAction* a = m_window->action(QString::fromLatin1(name));
        QVERIFY2(a, name);
        a->trigger();
    };
    QUndoStack* undo = document->undoStack();
    auto* inspector = m_window->findChild<ui::Inspector*>();

    trigger("actionAddSourceBall");
    QCOMPARE(document->scene().sources.size(), std::size_t(1));
    QCOMPARE(inspector->kind(), doc::ItemKind::Source);
    QCOMPARE(inspector->itemId(), document->scene().sources.front().def.id);
    for (const char* name : {"actionAddSourceBox", "actionAddSourceDisk"})
        trigger(name);
    QCOMPARE(document->scene().sources[1].def.shape, sim::SourceShape::Rectangle);
    QCOMPARE(document->scene().sources[2].def.shape, sim::SourceShape::Disk);

    for (const char* name : {"actionAddGravity", "actionAddWind", "actionAddDrag", "actionAddTurbulence",
                             "actionAddVortex", "actionAddAttractor", "actionAddBuoyancy"})
        trigger(name);
    QCOMPARE(document->scene().forces.size(), std::size_t(7));
    QCOMPARE(document->scene().forces.back().def.kind, sim::ForceKind::Buoyancy);
    QCOMPARE(inspector->kind(), doc::ItemKind::Force);

    // Keyframes start at the playhead; one near the end extends the scene in the same undo step.
    m_window->timeline()->setCurrentFrame(200);
    QTRY_COMPARE(m_window->playback()->currentFrame(), 200);
    const int steps = undo->count();
    trigger("actionAddColorKeyframe");
    const doc::Keyframe& colour = document->scene().keyframes.back();
    QCOMPARE(colour.kind, sim::KeyframeKind::Attribute);
    QCOMPARE(colour.activation, 200.0);
    QVERIFY(colour.attributes.color);
    QCOMPARE(document->scene().settings.durationFrames, std::int64_t(240));
    trigger("actionAddOpacityKeyframe");
    trigger("actionAddSizeKeyframe");
    trigger("actionAddVelocityKeyframe");
    QVERIFY(document->scene().keyframes[1].attributes.opacity);
    QVERIFY(document->scene().keyframes[2].attributes.size);
    QVERIFY(document->scene().keyframes[3].attributes.velocity);
    QCOMPARE(undo->count(), steps + 4);

    // Shape-bound items want a selected shape, and say so.
    trigger("actionAddPositionKeyframe");
    QCOMPARE(document->scene().keyframes.size(), std::size_t(4));
    doc::Shape square;
    square.id = document->scene().nextId();
    square.name = "square";
    square.paths = geometry::pathsFrom(
        geometry::Shape{{{geometry::Ring{{{-0.3, -0.3}, {0.3, -0.3}, {0.3, 0.3}, {-0.3, 0.3}}}, {}}}});
    undo->push(new doc::AddShape(document, square));
    m_window->canvas()->selectShape(square.id);
    trigger("actionAddPositionKeyframe");
    const doc::Keyframe& position = document->scene().keyframes.back();
    QCOMPARE(position.target.shape, square.id);
    QCOMPARE(position.activation, 200.0);
    QVERIFY(document->scene().settings.durationFrames >= 200 + 60 + 30);
    undo->undo(); // the keyframe and the extension go together
    QCOMPARE(document->scene().keyframes.size(), std::size_t(4));
    QCOMPARE(document->scene().settings.durationFrames, std::int64_t(240));
    undo->redo();

    trigger("actionAddDensityKeyframe");
    QCOMPARE(document->scene().keyframes.back().kind, sim::KeyframeKind::Density);
    QCOMPARE(document->scene().keyframes.back().density.areas.front().shape, square.id);
    trigger("actionAddSourceFromShape");
    QCOMPARE(document->scene().sources.back().fromShape, std::optional<std::uint32_t>(square.id));
    trigger("actionAddCircleObstacle");
    m_window->canvas()->selectShape(square.id); // the new obstacle took the selection
    trigger("actionAddPolygonObstacle");
    QCOMPARE(document->scene().obstacles.size(), std::size_t(2));
    QCOMPARE(document->scene().obstacles.back().fromShape, std::optional<std::uint32_t>(square.id));
    QCOMPARE(inspector->kind(), doc::ItemKind::Obstacle);
    trigger("actionAddSphereObstacle");
    QCOMPARE(document->scene().obstacles.back().def.kind, sim::ObstacleKind::Sphere);
    trigger("actionAddBoxObstacle");
    QCOMPARE(document->scene().obstacles.back().def.kind, sim::ObstacleKind::Box);
    QCOMPARE(document->scene().obstacles.back().def.halfExtents.z(), 0.1 * document->scene().settings.viewHeight);
    m_window->canvas()->selectShape(square.id);
    trigger("actionAddMeshObstacle"); // a drawn shape is no mesh: nothing added
    QCOMPARE(document->scene().obstacles.size(), std::size_t(4));
    doc::checkScene(document->scene());
    QVERIFY2(m_window->sceneError().isEmpty(), qPrintable(m_window->sceneError()));
}

QTEST_MAIN(TestAuthoring)
#include "test_authoring.moc"
