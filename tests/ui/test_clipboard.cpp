// The Edit menu's item actions with real key events: Copy / Paste round trip (the clipboard holds
// the document's own JSON of the item), Cut, Duplicate, Delete, each one undo step; a paste keeps
// its shape reference when the shape exists and is refused in words when it does not.
#include "authoring_fixture.h"
#include "canvas.h"
#include "document/document.h"
#include "document/item_json.h"
#include "item_actions.h"
#include "item_selection.h"
#include "main_window.h"
#include "outliner.h"
#include "outliner_model.h"

#include <QClipboard>
#include <QMenuBar>
#include <QMimeData>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

class TestClipboard : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void theEditMenuHasTheItemActions();
    void copyPasteRoundTrip();
    void cutThenPasteIsTwoUndoSteps();
    void pasteKeepsAnExistingShapeReference();
    void pasteRefusesAMissingShape();
    void pasteWithoutAnItemSaysSo();
    void duplicateAndDeleteFromTheCanvas();
    void deleteOverAVertexRemovesOnlyTheVertex();
    void copyAndPasteInTheOutliner();

private:
    void selectOnCanvas(QPointF at);
    const doc::Scene& scene() const { return m_window->document()->scene(); }
    QUndoStack* undo() const { return m_window->document()->undoStack(); }
    QWidget* canvasViewport() const { return m_window->canvas()->viewport(); }

    QTemporaryDir m_tmp;
    ui::MainWindow* m_window = nullptr;
};

void TestClipboard::initTestCase()
{
    QVERIFY(m_tmp.isValid());
    QStandardPaths::setTestModeEnabled(true);
}

void TestClipboard::init()
{
    QApplication::clipboard()->clear();
    m_window = new ui::MainWindow(m_tmp.filePath(QStringLiteral("recovery")));
    m_window->resize(1400, 900);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window));
    m_window->document()->resetScene(testing::authoringScene());
    m_window->canvas()->setTool(ui::Canvas::Tool::Select);
}

void TestClipboard::cleanup()
{
    undo()->setClean();
    delete m_window;
    m_window = nullptr;
}

void TestClipboard::selectOnCanvas(QPointF at)
{
    ui::Canvas* canvas = m_window->canvas();
    QTest::mouseClick(canvasViewport(), Qt::LeftButton, {}, canvas->toWidget(at));
    QVERIFY(canvas->hasFocus());
}

void TestClipboard::theEditMenuHasTheItemActions()
{
    QMenu* edit = nullptr;
    for (QAction* a : m_window->menuBar()->actions())
        if (a->text() == QLatin1String("&Edit"))
            edit = a->menu();
    QVERIFY(edit);
    QStringList names;
    for (QAction* a : edit->actions())
        names << a->objectName();
    for (const char* name : {"actionCut", "actionCopy", "actionPaste", "actionDuplicate", "actionDelete"})
        QVERIFY2(names.contains(QLatin1String(name)), name);
    QCOMPARE(m_window->action(QStringLiteral("actionCopy"))->shortcut(), QKeySequence(QKeySequence::Copy));
    QCOMPARE(m_window->action(QStringLiteral("actionDuplicate"))->shortcut(),
             QKeySequence(Qt::CTRL | Qt::Key_D));
    QCOMPARE(m_window->action(QStringLiteral("actionDelete"))->shortcut(), QKeySequence(Qt::Key_Delete));
}

void TestClipboard::copyPasteRoundTrip()
{
    selectOnCanvas(QPointF(-0.5, 0.05)); // the ball source
    const doc::Source original = *scene().findSource(1);
    const int steps = undo()->count();
    QTest::keyClick(m_window->canvas(), Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps); // copying changes nothing
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    QVERIFY(mime && mime->hasFormat(QString::fromLatin1(ui::ItemActions::kMimeType)));
    QCOMPARE(mime->data(QString::fromLatin1(ui::ItemActions::kMimeType)), doc::writeItemJson(original));

    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(scene().sources.size(), std::size_t(3));
    const doc::Source pasted = scene().sources[1]; // right after the selected source
    QVERIFY(pasted.def.id != 1 && !scene().findShape(pasted.def.id) && !scene().findForce(pasted.def.id));
    // The same source but for its id and its name: a second "ball" would be ambiguous.
    QCOMPARE(pasted.def.name, std::string("ball 2"));
    doc::Source same = pasted;
    same.def.id = 1;
    same.def.name = original.def.name;
    QCOMPARE(same, original);
    QCOMPARE(m_window->selection()->current(),
             std::optional(ui::ItemRef{doc::ItemKind::Source, pasted.def.id}));
    undo()->undo();
    QCOMPARE(scene().sources.size(), std::size_t(2));
}

void TestClipboard::cutThenPasteIsTwoUndoSteps()
{
    selectOnCanvas(QPointF(-0.1, 0.52)); // the rock
    const doc::Obstacle original = *scene().findObstacle(6);
    const int steps = undo()->count();
    QTest::keyClick(m_window->canvas(), Qt::Key_X, Qt::ControlModifier);
    QVERIFY(!scene().findObstacle(6));
    QCOMPARE(undo()->count(), steps + 1);
    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps + 2);
    QCOMPARE(scene().obstacles.size(), std::size_t(1));
    doc::Obstacle same = scene().obstacles[0];
    QVERIFY(same.def.id != 6);
    same.def.id = 6;
    QCOMPARE(same, original);
    undo()->undo();
    undo()->undo();
    QCOMPARE(scene().obstacles.size(), std::size_t(1));
    QCOMPARE(scene().obstacles[0], original);
}

void TestClipboard::pasteKeepsAnExistingShapeReference()
{
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Source, 7}); // emits from shape 3
    QVERIFY(m_window->itemActions()->copy());
    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(scene().sources.size(), std::size_t(3));
    QCOMPARE(scene().sources[2].fromShape, std::optional<std::uint32_t>(3));
    QCOMPARE(scene().sources[2].def.name, std::string("fill 2")); // "fill" is taken: a name of its own
    QVERIFY2(m_window->sceneError().isEmpty(), qPrintable(m_window->sceneError()));
}

void TestClipboard::pasteRefusesAMissingShape()
{
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Source, 7});
    QVERIFY(m_window->itemActions()->copy());
    // Another document without that shape: the paste is refused, nothing is pushed.
    doc::Scene other = testing::authoringScene();
    other.sources.pop_back();
    other.shapes.clear();
    m_window->document()->resetScene(other);
    const int steps = undo()->count();
    selectOnCanvas(QPointF(-0.5, 0.05));
    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps);
    QCOMPARE(scene().sources.size(), std::size_t(1));
    const QString message = m_window->statusBar()->currentMessage();
    QVERIFY2(message.startsWith(QStringLiteral("Cannot add it here")) &&
                 message.contains(QStringLiteral("fill")) && message.contains(QStringLiteral("no shape")),
             qPrintable(message));
}

void TestClipboard::pasteWithoutAnItemSaysSo()
{
    QApplication::clipboard()->setText(QStringLiteral("just text"));
    QVERIFY(!m_window->action(QStringLiteral("actionPaste"))->isEnabled());
    QVERIFY(!m_window->itemActions()->paste());
    QCOMPARE(m_window->statusBar()->currentMessage(),
             QStringLiteral("The clipboard holds no item to paste."));
}

void TestClipboard::duplicateAndDeleteFromTheCanvas()
{
    selectOnCanvas(QPointF(-0.5, 0.05));
    const int steps = undo()->count();
    QTest::keyClick(m_window->canvas(), Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(undo()->count(), steps + 1);
    QCOMPARE(scene().sources[1].def.name, std::string("ball 2"));
    QCOMPARE(m_window->canvas()->selection()->id, scene().sources[1].def.id); // the copy is selected
    QTest::keyClick(m_window->canvas(), Qt::Key_Delete);
    QCOMPARE(undo()->count(), steps + 2);
    QCOMPARE(scene().sources.size(), std::size_t(2));
    QCOMPARE(scene().sources[1].def.id, 7u);
    undo()->undo();
    QCOMPARE(scene().sources[1].def.name, std::string("ball 2"));
    // A copy of the copy, and pastes, count on: every item keeps a name of its own.
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Source, scene().sources[1].def.id});
    QTest::keyClick(m_window->canvas(), Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(scene().sources[2].def.name, std::string("ball 3"));
    QTest::keyClick(m_window->canvas(), Qt::Key_C, Qt::ControlModifier);
    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QTest::keyClick(m_window->canvas(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(scene().sources.size(), std::size_t(6));
    QStringList names;
    for (const doc::Source& s : scene().sources)
        names << QString::fromStdString(s.def.name);
    QCOMPARE(names, (QStringList{"ball", "ball 2", "ball 3", "ball 4", "ball 5", "fill"}));
}

void TestClipboard::deleteOverAVertexRemovesOnlyTheVertex()
{
    selectOnCanvas(QPointF(0.4, 0.0)); // the square
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Shape, 3}));
    QCursor::setPos(canvasViewport()->mapToGlobal(m_window->canvas()->toWidget(QPointF(0.6, 0.2))));
    const int steps = undo()->count();
    QTest::keyClick(m_window->canvas(), Qt::Key_Delete);
    QCOMPARE(undo()->count(), steps + 1);
    QVERIFY(scene().findShape(3));
    QCOMPARE(scene().findShape(3)->paths.paths[0].nodes.size(), std::size_t(3));
}

void TestClipboard::copyAndPasteInTheOutliner()
{
    // The tree's own Ctrl+C (copying a row's text) gives way to the item's.
    QTreeView* tree = m_window->outliner()->view();
    const QModelIndex drag = m_window->outliner()->model()->indexOf(ui::ItemRef{doc::ItemKind::Force, 2});
    tree->scrollTo(drag);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualRect(drag).center());
    QCOMPARE(m_window->selection()->current(), std::optional(ui::ItemRef{doc::ItemKind::Force, 2}));
    QTest::keyClick(tree, Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(QApplication::clipboard()->mimeData()->data(QString::fromLatin1(ui::ItemActions::kMimeType)),
             doc::writeItemJson(*scene().findForce(2)));
    QTest::keyClick(tree, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(scene().forces.size(), std::size_t(2));
    QCOMPARE(scene().forces[1].def.name, std::string("drag 2"));
}

QTEST_MAIN(TestClipboard)
#include "test_clipboard.moc"
