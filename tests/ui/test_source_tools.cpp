// Drawing sources on the canvas with real mouse and key events: the ball tool (B, drag from the
// centre) and the box tool (X, drag a rectangle), each one undo step; a source that emits from a
// shape is drawn as that shape's outline and selected with Alt+click, so the inspector edits it.
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/document.h"
#include "inspector.h"
#include "item_selection.h"
#include "main_window.h"
#include "outliner.h"
#include "outliner_model.h"

#include <QGraphicsPathItem>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

class TestSourceTools : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void ballToolDrawsABallSource();
    void boxToolDrawsABoxSource();
    void aTinyDragAddsNothing();
    void aShapeSourceIsDrawnAndSelectable();

private:
    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }
    double pixel() const
    {
        ui::Canvas* c = m_window->canvas();
        return std::abs(c->toScene(QPoint(1, 0)).x() - c->toScene(QPoint(0, 0)).x());
    }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestSourceTools::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestSourceTools::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(testing::authoringScene());
}

void TestSourceTools::cleanup()
{
    undo()->setClean();
    delete m_window;
    m_window = nullptr;
}

void TestSourceTools::ballToolDrawsABallSource()
{
    ui::Canvas* canvas = m_window->canvas();
    QTest::keyClick(canvas, Qt::Key_B); // the tool's shortcut
    QCOMPARE(canvas->tool(), ui::Canvas::Tool::SourceBall);
    const int steps = undo()->count();
    testing::drag(canvas->viewport(), canvas->toWidget(QPointF(0.0, -0.5)),
                  canvas->toWidget(QPointF(0.25, -0.5)));
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(scene().sources.size(), std::size_t(3));
    const doc::Source& ball = scene().sources.back();
    QCOMPARE(ball.def.shape, sim::SourceShape::Ball);
    QVERIFY(!ball.fromShape);
    QVERIFY(std::abs(ball.def.center.x()) < 2 * pixel() && std::abs(ball.def.center.y() + 0.5) < 2 * pixel());
    QVERIFY2(std::abs(ball.def.radius - 0.25) < 2 * pixel(), qPrintable(QString::number(ball.def.radius)));
    // Selected on the canvas, in the inspector and the outliner; the scene still simulates.
    QCOMPARE(canvas->selection()->id, ball.def.id);
    QCOMPARE(m_window->inspector()->itemId(), ball.def.id);
    QCOMPARE(m_window->selection()->current(),
             std::optional(ui::ItemRef{doc::ItemKind::Source, ball.def.id}));
    QCOMPARE(m_window->outliner()->model()->itemAt(m_window->outliner()->view()->currentIndex()),
             std::optional(ui::ItemRef{doc::ItemKind::Source, ball.def.id}));
    QVERIFY2(m_window->sceneError().isEmpty(), qPrintable(m_window->sceneError()));
    // Its size handle is where the drag ended.
    const QPointF size = *canvas->handlePosition(ui::Canvas::Handle::Size);
    QVERIFY(std::abs(size.x() - 0.25) < 2 * pixel());
    undo()->undo();
    QCOMPARE(scene().sources.size(), std::size_t(2));
}

void TestSourceTools::boxToolDrawsABoxSource()
{
    ui::Canvas* canvas = m_window->canvas();
    QTest::keyClick(canvas, Qt::Key_X);
    QCOMPARE(canvas->tool(), ui::Canvas::Tool::SourceBox);
    const int steps = undo()->count();
    testing::drag(canvas->viewport(), canvas->toWidget(QPointF(-0.6, -0.6)),
                  canvas->toWidget(QPointF(-0.2, -0.4)));
    QCOMPARE(undo()->count(), steps + 1);
    const doc::Source& box = scene().sources.back();
    QCOMPARE(box.def.shape, sim::SourceShape::Rectangle);
    QVERIFY(std::abs(box.def.center.x() + 0.4) < 2 * pixel() &&
            std::abs(box.def.center.y() + 0.5) < 2 * pixel());
    QVERIFY(std::abs(box.def.halfExtents.x() - 0.2) < 2 * pixel());
    QVERIFY(std::abs(box.def.halfExtents.y() - 0.1) < 2 * pixel());
    QCOMPARE(box.def.halfExtents.z(), 0.0);
    QCOMPARE(testing::itemsTagged(canvas, QStringLiteral("source")), 3);
    QVERIFY2(m_window->sceneError().isEmpty(), qPrintable(m_window->sceneError()));
}

void TestSourceTools::aTinyDragAddsNothing()
{
    ui::Canvas* canvas = m_window->canvas();
    QTest::keyClick(canvas, Qt::Key_B);
    const int steps = undo()->count();
    const QPoint at = canvas->toWidget(QPointF(0.0, -0.5));
    testing::drag(canvas->viewport(), at, at + QPoint(1, 0));
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(scene().sources.size(), std::size_t(2));
}

void TestSourceTools::aShapeSourceIsDrawnAndSelectable()
{
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Select);
    // Drawn: the ball's circle and source 7's outline, which is the square's.
    QCOMPARE(testing::itemsTagged(canvas, QStringLiteral("source")), 2);
    bool outlined = false;
    for (QGraphicsItem* item : canvas->scene()->items())
        if (item->data(0).toString() == QLatin1String("source"))
            if (auto* path = dynamic_cast<QGraphicsPathItem*>(item))
                outlined = outlined || path->path().boundingRect().contains(QRectF(0.25, -0.15, 0.3, 0.3));
    QVERIFY(outlined);

    // A click inside picks the shape; Alt+click there picks the source under it.
    const QPoint inside = canvas->toWidget(QPointF(0.4, 0.0));
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, inside);
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Shape, 3}));
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, Qt::AltModifier, inside);
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Source, 7}));
    QCOMPARE(m_window->inspector()->kind(), doc::ItemKind::Source);
    QCOMPARE(m_window->inspector()->itemId(), 7u);
    QCOMPARE(m_window->outliner()->view()->currentIndex().data().toString(), QStringLiteral("fill"));
    // Alt+click again goes round to the shape.
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, Qt::AltModifier, inside);
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Shape, 3}));

    // Its count is edited in the inspector.
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, Qt::AltModifier, inside);
    QVERIFY(m_window->inspector()->edit(QStringLiteral("count"), 500));
    QCOMPARE(scene().findSource(7)->def.count, 500u);
}

QTEST_MAIN(TestSourceTools)
#include "test_source_tools.moc"
