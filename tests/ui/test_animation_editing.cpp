// Animating a field in the real editor with real input (issue 25): the inspector's key button keys
// a force's strength, an edit elsewhere adds a key (auto-key), on a key it changes it; a diamond
// on the timeline lane is dragged; in the Graph Editor a key is selected, an easing preset applied,
// a Bézier handle and a key dragged, a frame typed, keys box-selected and framed. The saved file,
// not the widgets, must hold each, and each gesture is one undo step.
#include "document/document.h"
#include "graph_editor/graph_editor.h"
#include "graph_editor/graph_view.h"
#include "inspector.h"
#include "item_selection.h"
#include "key_button.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QMouseEvent>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 2,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "forces": [ { "id": 3, "name": "wind", "kind": "turbulence", "strength": 1, "startFrame": 0 } ]
})";

void drag(QWidget* w, QPoint from, QPoint to, Qt::MouseButton button = Qt::LeftButton)
{
    QTest::mousePress(w, button, {}, from);
    for (int i = 1; i <= 6; ++i) {
        const QPoint at = from + (to - from) * i / 6;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton, button, {});
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, button, {}, to);
}

} // namespace

class TestAnimationEditing : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init();
    void cleanup() { closeWindow(); }
    void inspectorKeysAndAutoKeys();
    void timelineDiamondDrags();
    void graphEditorGestures();

private:
    void goTo(int frame);
    void typeStrength(double value);
    /// Keys the strength 0 at frame 0 and 3 at frame 60 from the inspector.
    void keyRamp();
    QJsonValue savedStrength();
};

void TestAnimationEditing::init()
{
    openWindow(kScene, QStringLiteral("anim.keyswarm"));
    if (QTest::currentTestFailed())
        return;
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Force, 3});
    QCOMPARE(m_window->inspector()->kind(), doc::ItemKind::Force);
}

void TestAnimationEditing::goTo(int frame)
{
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
    QTRY_COMPARE(m_window->inspector()->currentFrame(), frame);
}

void TestAnimationEditing::typeStrength(double value)
{
    auto* editor = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"));
    QVERIFY(editor);
    auto* box = editor->findChild<QDoubleSpinBox*>();
    QVERIFY(box);
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(value));
    QTest::keyClick(box, Qt::Key_Return);
}

QJsonValue TestAnimationEditing::savedStrength()
{
    return saved()[QStringLiteral("forces")].toArray()[0].toObject()[QStringLiteral("strength")];
}

void TestAnimationEditing::keyRamp()
{
    goTo(0);
    typeStrength(0);
    ui::KeyButton* key = m_window->inspector()->keyButton(QStringLiteral("strength"));
    QVERIFY(key);
    QCOMPARE(key->state(), ui::KeyState::Plain);
    QTest::mouseClick(key, Qt::LeftButton);
    key = m_window->inspector()->keyButton(QStringLiteral("strength"));
    QCOMPARE(key->state(), ui::KeyState::OnKey);
    goTo(60);
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("strength"))->state(), ui::KeyState::Animated);
    typeStrength(3); // auto-key
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("strength"))->state(), ui::KeyState::OnKey);
}

void TestAnimationEditing::inspectorKeysAndAutoKeys()
{
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    keyRamp();
    QCOMPARE(undo->count(), start + 3); // the plain 0, the key, the auto-key
    QJsonArray keys = savedStrength().toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 2);
    QCOMPARE(keys[0].toObject()[QStringLiteral("frame")].toDouble(), 0.0);
    QCOMPARE(keys[0].toObject()[QStringLiteral("value")].toDouble(), 0.0);
    QCOMPARE(keys[1].toObject()[QStringLiteral("frame")].toDouble(), 60.0);
    QCOMPARE(keys[1].toObject()[QStringLiteral("value")].toDouble(), 3.0);

    // At frame 30 the field shows the curve's value; an edit there adds a third key.
    goTo(30);
    auto* box = m_window->inspector()->findChild<QWidget*>(QStringLiteral("field:strength"))->findChild<QDoubleSpinBox*>();
    QCOMPARE(box->value(), 1.5);
    typeStrength(2);
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray().size(), 3);
    // On the key at 60 an edit changes that key, no new one.
    goTo(60);
    typeStrength(2.5);
    keys = savedStrength().toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 3);
    QCOMPARE(keys[2].toObject()[QStringLiteral("value")].toDouble(), 2.5);
    // The key button on a key removes it.
    goTo(30);
    QTest::mouseClick(m_window->inspector()->keyButton(QStringLiteral("strength")), Qt::LeftButton);
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray().size(), 2);

    // Undo walks back one gesture at a time, to the plain value of the file.
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray().size(), 3);
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray()[2].toObject()[QStringLiteral("value")].toDouble(), 3.0);
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray().size(), 2);
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray().size(), 1);
    undo->undo();
    QVERIFY(savedStrength().isDouble());
    QCOMPARE(savedStrength().toDouble(), 0.0);
    undo->undo();
    QCOMPARE(savedStrength().toDouble(1.0), 1.0); // the file's 1 (the default: left out)
}

void TestAnimationEditing::timelineDiamondDrags()
{
    keyRamp();
    int lane = -1;
    for (int i = 0; i < m_timeline->lanes().size(); ++i)
        if (m_timeline->lanes()[i].kind == ui::TimelineLane::Kind::Force)
            lane = i;
    QVERIFY(lane >= 0);
    QCOMPARE(m_timeline->lanes()[lane].animationKeys, (QVector<int>{0, 60}));
    // A marker at 90: the key dragged to 88 lands on it.
    goTo(90);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_M);
    QUndoStack* undo = m_window->document()->undoStack();
    const int before = undo->count();
    const QPoint from = m_timeline->animationKeyPoint(lane, 1).toPoint();
    drag(m_timeline, from, from + QPoint(int(std::lround(28 * m_timeline->pixelsPerFrame())), 0));
    QCOMPARE(undo->count(), before + 1);
    const QJsonArray keys = savedStrength().toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys[1].toObject()[QStringLiteral("frame")].toDouble(), 90.0);
    QCOMPARE(keys[1].toObject()[QStringLiteral("value")].toDouble(), 3.0);
    QCOMPARE(m_timeline->lanes()[lane].animationKeys, (QVector<int>{0, 90}));
    undo->undo();
    QCOMPARE(savedStrength().toObject()[QStringLiteral("keys")].toArray()[1].toObject()[QStringLiteral("frame")].toDouble(), 60.0);
}

void TestAnimationEditing::graphEditorGestures()
{
    keyRamp();
    QDockWidget* dock = m_window->graphDock();
    dock->show();
    dock->raise();
    ui::GraphEditor* graph = m_window->graphEditor();
    ui::GraphView* view = graph->view();
    QTRY_VERIFY(view->isVisible());
    QCOMPARE(view->channels().size(), 1);
    QCOMPARE(view->channels()[0].animation.keys.size(), std::size_t(2));
    view->resize(std::max(view->width(), 600), std::max(view->height(), 300));
    view->setFocus();
    QTest::keyClick(view, Qt::Key_F); // frame all
    const QRectF range = view->visibleRange();
    QVERIFY(range.left() < 0 && range.right() > 60 && range.top() < 0 && range.bottom() > 3);
    QUndoStack* undo = m_window->document()->undoStack();

    // Box-select both keys.
    drag(view, QPoint(2 + 52, 6), QPoint(view->width() - 6, view->height() - 20));
    QCOMPARE(view->selection().size(), 2);

    // Select the first key, Ease In: its segment becomes Bézier with a flat handle 0.42 long.
    const ui::GraphKeyRef first{0, 0, 0}, second{0, 0, 1};
    QTest::mouseClick(view, Qt::LeftButton, {}, view->keyPoint(first).toPoint());
    QCOMPARE(view->selection().size(), 1);
    int before = undo->count();
    QTest::mouseClick(graph->presetButton(ui::Easing::EaseIn), Qt::LeftButton);
    QCOMPARE(undo->count(), before + 1);
    QJsonObject k0 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[0].toObject();
    QCOMPARE(k0[QStringLiteral("interpolation")].toString(), QStringLiteral("bezier"));
    QCOMPARE(k0[QStringLiteral("out")].toArray()[0].toDouble(), 0.42 * 60);
    QCOMPARE(k0[QStringLiteral("out")].toArray()[1].toDouble(), 0.0);

    // Drag its out handle up: one undo step, the handle's value offset grows.
    QVERIFY(view->showsOutHandle(first));
    before = undo->count();
    const QPoint handle = view->outHandlePoint(first).toPoint();
    drag(view, handle, handle + QPoint(-20, -40));
    QCOMPARE(undo->count(), before + 1);
    k0 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[0].toObject();
    QVERIFY2(k0[QStringLiteral("out")].toArray()[1].toDouble() > 0.1, qPrintable(QJsonDocument(k0).toJson()));
    QVERIFY(k0[QStringLiteral("out")].toArray()[0].toDouble() < 0.42 * 60);
    undo->undo();
    k0 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[0].toObject();
    QCOMPARE(k0[QStringLiteral("out")].toArray()[1].toDouble(), 0.0);

    // Drag the second key up and 10 frames later: whole frames, one step (index: the undone handle
    // drag above is still counted until this push drops it).
    before = undo->index();
    const QPoint key = view->keyPoint(second).toPoint();
    const double pxPerFrame = view->toWidget(1, 0).x() - view->toWidget(0, 0).x();
    drag(view, key, key + QPoint(int(std::lround(10 * pxPerFrame)), -30));
    QCOMPARE(undo->index(), before + 1);
    QJsonObject k1 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[1].toObject();
    QCOMPARE(k1[QStringLiteral("frame")].toDouble(), 70.0);
    QVERIFY(k1[QStringLiteral("value")].toDouble() > 3.0);

    // Type the selected key's frame and value.
    QCOMPARE(view->selection().size(), 1);
    QDoubleSpinBox* frame = graph->frameBox();
    frame->setFocus();
    frame->selectAll();
    QTest::keyClicks(frame, QStringLiteral("80"));
    QTest::keyClick(frame, Qt::Key_Return);
    QDoubleSpinBox* value = graph->valueBox();
    value->setFocus();
    value->selectAll();
    QTest::keyClicks(value, QStringLiteral("2"));
    QTest::keyClick(value, Qt::Key_Return);
    k1 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[1].toObject();
    QCOMPARE(k1[QStringLiteral("frame")].toDouble(), 80.0);
    QCOMPARE(k1[QStringLiteral("value")].toDouble(), 2.0);

    // Undo the typed value, the typed frame, the drag, the preset: the linear ramp again.
    undo->undo();
    undo->undo();
    undo->undo();
    k1 = savedStrength().toObject()[QStringLiteral("keys")].toArray()[1].toObject();
    QCOMPARE(k1[QStringLiteral("frame")].toDouble(), 60.0);
    QCOMPARE(k1[QStringLiteral("value")].toDouble(), 3.0);
    undo->undo();
    QVERIFY(!savedStrength().toObject()[QStringLiteral("keys")].toArray()[0].toObject().contains(QStringLiteral("interpolation")));

    // KEYSWARM_SCREENSHOT=file.png: the window with the eased curve, for a look by eye.
    if (const QString shot = qEnvironmentVariable("KEYSWARM_SCREENSHOT"); !shot.isEmpty()) {
        undo->redo();
        view->setSelection({first});
        QTest::qWait(200);
        m_window->grab().save(shot);
    }
}

QTEST_MAIN(TestAnimationEditing)
#include "test_animation_editing.moc"
