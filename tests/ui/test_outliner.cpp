// The outliner dock with real mouse and key events: selection shared both ways with the canvas, the
// timeline and the inspector; rename in place, the enable check box, delete + undo, duplicate and
// reorder (each one undo step), and the tree following every document change.
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/document.h"
#include "inspector.h"
#include "item_selection.h"
#include "main_window.h"
#include "outliner.h"
#include "outliner_model.h"
#include "timeline.h"

#include <QLineEdit>
#include <QMenu>
#include <QMimeData>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>
#include <functional>
#include <memory>

using namespace ks;

class TestOutliner : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void groupsShowEveryItemByName();
    void selectionIsSharedBothWays();
    void renameInPlaceIsOneUndoStep();
    void checkBoxEnablesAndDisables();
    void deleteAndUndo();
    void aShapeInUseIsNotDeleted();
    void duplicatePlacesACopyAfterIt();
    void moveUpAndDownReorderWithinTheGroup();
    void dragAndDropReorders();
    void contextMenuOffersTheItemActions();

private:
    QModelIndex rowOf(doc::ItemKind kind, std::uint32_t id) const;
    void clickRow(const QModelIndex& index);
    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
    QTreeView* m_tree = nullptr;
};

void TestOutliner::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestOutliner::init()
{
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(testing::authoringScene());
    m_tree = m_window->outliner()->view();
    QVERIFY(m_tree->isVisible());
}

void TestOutliner::cleanup()
{
    undo()->setClean();
    delete m_window;
    m_window = nullptr;
}

QModelIndex TestOutliner::rowOf(doc::ItemKind kind, std::uint32_t id) const
{
    return m_window->outliner()->model()->indexOf(ui::ItemRef{kind, id});
}

void TestOutliner::clickRow(const QModelIndex& index)
{
    QVERIFY(index.isValid());
    m_tree->scrollTo(index);
    const QRect r = m_tree->visualRect(index);
    QVERIFY(!r.isEmpty());
    // Right of the check box, on the name.
    QTest::mouseClick(m_tree->viewport(), Qt::LeftButton, {},
                      QPoint(r.left() + r.width() / 2, r.center().y()));
}

void TestOutliner::groupsShowEveryItemByName()
{
    ui::OutlinerModel* model = m_window->outliner()->model();
    QCOMPARE(model->rowCount(), 5);
    QCOMPARE(model->index(0, 0).data().toString(), QStringLiteral("Sources (2)"));
    QCOMPARE(model->index(3, 0).data().toString(), QStringLiteral("Keyframes (2)"));
    QCOMPARE(rowOf(doc::ItemKind::Source, 7).data().toString(), QStringLiteral("fill"));
    QCOMPARE(rowOf(doc::ItemKind::Keyframe, 5).row(), 1);
    // Only items with an `enabled` field have a check box.
    QCOMPARE(rowOf(doc::ItemKind::Force, 2).data(Qt::CheckStateRole).toInt(), int(Qt::Checked));
    QVERIFY(!rowOf(doc::ItemKind::Source, 1).data(Qt::CheckStateRole).isValid());
    QVERIFY(!rowOf(doc::ItemKind::Shape, 3).data(Qt::CheckStateRole).isValid());
    // An unnamed item is shown by kind and id; the tree follows a rename from elsewhere.
    m_window->inspector()->showItem(doc::ItemKind::Obstacle, 6);
    QVERIFY(m_window->inspector()->edit(QStringLiteral("name"), QString()));
    QCOMPARE(rowOf(doc::ItemKind::Obstacle, 6).data().toString(), QStringLiteral("obstacle 6"));
}

void TestOutliner::selectionIsSharedBothWays()
{
    // Outliner -> timeline, inspector.
    clickRow(rowOf(doc::ItemKind::Force, 2));
    QCOMPARE(m_window->timeline()->selectedLane(), std::optional<std::uint32_t>(2));
    QCOMPARE(m_window->inspector()->kind(), doc::ItemKind::Force);
    QCOMPARE(m_window->inspector()->itemId(), 2u);
    // Outliner -> canvas.
    clickRow(rowOf(doc::ItemKind::Obstacle, 6));
    QCOMPARE(m_window->canvas()->selection()->kind, doc::ItemKind::Obstacle);
    QCOMPARE(m_window->timeline()->selectedLane(), std::optional<std::uint32_t>());

    // Canvas -> outliner: a click on the ball source.
    ui::Canvas* canvas = m_window->canvas();
    canvas->setTool(ui::Canvas::Tool::Select);
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(-0.5, 0.05)));
    QCOMPARE(m_tree->currentIndex(), rowOf(doc::ItemKind::Source, 1));
    QVERIFY(m_tree->selectionModel()->isSelected(rowOf(doc::ItemKind::Source, 1)));
    QCOMPARE(m_window->inspector()->kind(), doc::ItemKind::Source);

    // Timeline -> outliner and canvas: a click on the first keyframe lane.
    ui::Timeline* timeline = m_window->timeline();
    int lane = -1;
    for (int i = 0; i < timeline->lanes().size(); ++i)
        if (timeline->lanes()[i].id == 5)
            lane = i;
    QVERIFY(lane >= 0);
    QTest::mouseClick(
        timeline, Qt::LeftButton, {},
        QPoint(timeline->headerWidth() / 2, timeline->laneTop(lane) + timeline->laneHeight() / 2));
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Keyframe, 5}));
    QCOMPARE(m_tree->currentIndex(), rowOf(doc::ItemKind::Keyframe, 5));
    // A keyframe is not on the canvas: the canvas keeps its pick (the shape K would form).
    QCOMPARE(canvas->selection()->kind, doc::ItemKind::Source);
    QCOMPARE(m_window->inspector()->itemId(), 5u);
    // Clicking the canvas's pick again makes it the selection again.
    QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->toWidget(QPointF(-0.5, 0.05)));
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Source, 1}));
    // Sources have lanes of their own on the timeline (their emission): the source's is selected.
    QCOMPARE(m_window->timeline()->selectedLane(), std::optional<std::uint32_t>(1));
}

void TestOutliner::renameInPlaceIsOneUndoStep()
{
    clickRow(rowOf(doc::ItemKind::Source, 1));
    const int steps = undo()->count();
    QTest::keyClick(m_tree, Qt::Key_F2);
    auto* editor = m_tree->findChild<QLineEdit*>();
    QVERIFY(editor && editor->isVisible());
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("puff"));
    QTest::keyClick(editor, Qt::Key_Return);
    // The delegate commits from a queued call: the event loop delivers it.
    QTRY_COMPARE(scene().findSource(1)->def.name, std::string("puff"));
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(rowOf(doc::ItemKind::Source, 1).data().toString(), QStringLiteral("puff"));
    QCOMPARE(m_tree->currentIndex(), rowOf(doc::ItemKind::Source, 1)); // still selected
    undo()->undo();
    QCOMPARE(scene().findSource(1)->def.name, std::string("ball"));
    QCOMPARE(rowOf(doc::ItemKind::Source, 1).data().toString(), QStringLiteral("ball"));
}

void TestOutliner::checkBoxEnablesAndDisables()
{
    // The check box of a row, clicked with the mouse (Space stays the window's play key).
    const auto clickCheckBox = [this](const QModelIndex& row, const std::function<bool()>& toggled) {
        m_tree->scrollTo(row);
        const QRect r = m_tree->visualRect(row);
        for (int x = r.left() + 2; x < r.left() + 40; x += 2) {
            QTest::mouseClick(m_tree->viewport(), Qt::LeftButton, {}, QPoint(x, r.center().y()));
            if (toggled())
                return true;
        }
        return false;
    };
    const int steps = undo()->count();
    QVERIFY(clickCheckBox(rowOf(doc::ItemKind::Keyframe, 4),
                          [this] { return !scene().findKeyframe(4)->enabled; }));
    QCOMPARE(rowOf(doc::ItemKind::Keyframe, 4).data(Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
    QCOMPARE(undo()->count(), steps + 1);
    QVERIFY(clickCheckBox(rowOf(doc::ItemKind::Obstacle, 6),
                          [this] { return !scene().findObstacle(6)->def.enabled; }));
    QCOMPARE(undo()->count(), steps + 2);
    // Back on: a third step, and undo walks them back.
    QVERIFY(clickCheckBox(rowOf(doc::ItemKind::Obstacle, 6),
                          [this] { return scene().findObstacle(6)->def.enabled; }));
    QCOMPARE(undo()->count(), steps + 3);
    undo()->undo();
    undo()->undo();
    QCOMPARE(scene().findObstacle(6)->def.enabled, true);
    undo()->undo();
    QCOMPARE(scene().findKeyframe(4)->enabled, true);
}

void TestOutliner::deleteAndUndo()
{
    clickRow(rowOf(doc::ItemKind::Force, 2));
    const int steps = undo()->count();
    QTest::keyClick(m_tree, Qt::Key_Delete);
    QVERIFY(!scene().findForce(2));
    QVERIFY(!rowOf(doc::ItemKind::Force, 2).isValid());
    QCOMPARE(m_window->outliner()->model()->index(1, 0).data().toString(), QStringLiteral("Forces (0)"));
    QVERIFY(!m_window->selection()->current());
    QCOMPARE(undo()->count(), steps + 1);
    QTest::keyClick(m_tree, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(scene().findForce(2));
    QVERIFY(rowOf(doc::ItemKind::Force, 2).isValid());
    QVERIFY(m_tree->isExpanded(m_window->outliner()->model()->groupIndex(doc::ItemKind::Force)));
}

void TestOutliner::aShapeInUseIsNotDeleted()
{
    clickRow(rowOf(doc::ItemKind::Shape, 3));
    const int steps = undo()->count();
    QTest::keyClick(m_tree, Qt::Key_Delete);
    QVERIFY(scene().findShape(3));
    QCOMPARE(undo()->count(), steps);
    const QString message = m_window->statusBar()->currentMessage();
    QVERIFY2(message.contains(QStringLiteral("square")) && message.contains(QStringLiteral("source 7")),
             qPrintable(message));
}

void TestOutliner::duplicatePlacesACopyAfterIt()
{
    clickRow(rowOf(doc::ItemKind::Keyframe, 4));
    const int steps = undo()->count();
    QTest::keyClick(m_tree, Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps + 1);
    const auto& keyframes = scene().keyframes;
    QCOMPARE(keyframes.size(), std::size_t(3));
    const doc::Keyframe& copy = keyframes[1]; // right after the original
    QCOMPARE(copy.name, std::string("tint 2"));
    QVERIFY(copy.id != 4 && copy.id != 5);
    doc::Keyframe same = copy;
    same.id = 4;
    same.name = "tint";
    QCOMPARE(same, keyframes[0]);
    QCOMPARE(m_tree->currentIndex(), rowOf(doc::ItemKind::Keyframe, copy.id)); // the copy is selected
    QCOMPARE(m_window->timeline()->selectedLane(), std::optional<std::uint32_t>(copy.id));
    undo()->undo();
    QCOMPARE(scene().keyframes.size(), std::size_t(2));
}

void TestOutliner::moveUpAndDownReorderWithinTheGroup()
{
    clickRow(rowOf(doc::ItemKind::Keyframe, 4));
    const int steps = undo()->count();
    QTest::keyClick(m_tree, Qt::Key_Down, Qt::AltModifier);
    QCOMPARE(scene().keyframes[0].id, 5u);
    QCOMPARE(scene().keyframes[1].id, 4u);
    QCOMPARE(rowOf(doc::ItemKind::Keyframe, 4).row(), 1);
    QCOMPARE(m_tree->currentIndex(), rowOf(doc::ItemKind::Keyframe, 4)); // still selected after the move
    QCOMPARE(undo()->count(), steps + 1);
    // At the end of its group there is nowhere further down.
    QTest::keyClick(m_tree, Qt::Key_Down, Qt::AltModifier);
    QCOMPARE(undo()->count(), steps + 1);
    QTest::keyClick(m_tree, Qt::Key_Up, Qt::AltModifier);
    QCOMPARE(scene().keyframes[0].id, 4u);
    QCOMPARE(undo()->count(), steps + 2);
    undo()->undo();
    QCOMPARE(scene().keyframes[0].id, 5u);
    undo()->undo();
    QCOMPARE(scene().keyframes[0].id, 4u);
    // Other groups are untouched.
    QCOMPARE(scene().sources[0].def.id, 1u);
}

void TestOutliner::dragAndDropReorders()
{
    // The drag's data from the model, then the drag and drop events a drag delivers to the view:
    // keyframe 4 dropped on the lower edge of keyframe 5's row lands after it.
    ui::OutlinerModel* model = m_window->outliner()->model();
    std::unique_ptr<QMimeData> data(model->mimeData({rowOf(doc::ItemKind::Keyframe, 4)}));
    QVERIFY(data);
    const QRect target = m_tree->visualRect(rowOf(doc::ItemKind::Keyframe, 5));
    const QPoint at(target.center().x(), target.bottom() - 1);
    const int steps = undo()->count();
    QDragEnterEvent enter(at, Qt::MoveAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(m_tree->viewport(), &enter);
    QDragMoveEvent move(at, Qt::MoveAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(m_tree->viewport(), &move);
    QVERIFY(move.isAccepted());
    QDropEvent drop(QPointF(at), Qt::MoveAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(m_tree->viewport(), &drop);
    QCOMPARE(scene().keyframes[0].id, 5u);
    QCOMPARE(scene().keyframes[1].id, 4u);
    QCOMPARE(undo()->count(), steps + 1);

    // Another group refuses it: a keyframe dropped among the forces moves nothing.
    const QRect force = m_tree->visualRect(rowOf(doc::ItemKind::Force, 2));
    const QPoint onForce(force.center().x(), force.bottom() - 1);
    QDragMoveEvent refused(onForce, Qt::MoveAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(m_tree->viewport(), &refused);
    QVERIFY(!refused.isAccepted());
    QDropEvent dropped(QPointF(onForce), Qt::MoveAction, data.get(), Qt::LeftButton, {});
    QApplication::sendEvent(m_tree->viewport(), &dropped);
    QCOMPARE(undo()->count(), steps + 1);
    undo()->undo();
    QCOMPARE(scene().keyframes[0].id, 4u);
}

void TestOutliner::contextMenuOffersTheItemActions()
{
    const QModelIndex rock = rowOf(doc::ItemKind::Obstacle, 6);
    m_tree->scrollTo(rock);
    const QPoint at = m_tree->visualRect(rock).center();
    QStringList offered;
    QTimer timer;
    timer.setInterval(5);
    connect(&timer, &QTimer::timeout, [&] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        timer.stop();
        for (QAction* a : menu->actions())
            if (!a->isSeparator())
                offered << a->objectName();
        for (QAction* a : menu->actions())
            if (a->objectName() == QLatin1String("actionDuplicate"))
                menu->setActiveAction(a);
        QTest::keyClick(menu, Qt::Key_Return);
    });
    timer.start();
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, m_tree->viewport()->mapToGlobal(at));
    QApplication::sendEvent(m_tree->viewport(), &event);
    QCOMPARE(offered, (QStringList{"actionRename", "actionDuplicate", "actionDelete", "actionCut",
                                   "actionCopy", "actionPaste", "actionMoveUp", "actionMoveDown"}));
    // The right-clicked row was selected first, and Duplicate acted on it.
    QCOMPARE(scene().obstacles.size(), std::size_t(2));
    QCOMPARE(scene().obstacles[1].def.name, std::string("rock 2"));
}

QTEST_MAIN(TestOutliner)
#include "test_outliner.moc"
