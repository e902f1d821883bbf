// Editing animation keys on the timeline and in the graph editor with real input (issue 25): keys
// (diamonds) box-selected with Shift+drag, deleted, copied and pasted at the playhead (onto the
// same item and onto another force), each one undo step; in the graph editor Delete removes the
// selected keys, a key dragged near a marker lands on it, zoom and pan move the view. The saved
// file, not the widgets, must hold each.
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
#include <QMouseEvent>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

using namespace ks;

namespace {

// Two turbulences: "wind" with strength keyed 0 @ 0, 2 @ 20, 3 @ 60 and speed keyed 1 @ 20,
// 2 @ 40; "gust" plain.
const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "forces": [
        { "id": 3, "name": "wind", "kind": "turbulence", "startFrame": 0,
          "strength": { "keys": [ { "frame": 0, "value": 0 }, { "frame": 20, "value": 2, "interpolation": "bezier", "out": [10, 0] },
                                  { "frame": 60, "value": 3, "in": [-10, 0] } ] },
          "speed": { "keys": [ { "frame": 20, "value": 1 }, { "frame": 40, "value": 2 } ] } },
        { "id": 4, "name": "gust", "kind": "turbulence", "strength": 1, "startFrame": 0 }
    ]
})";

void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {})
{
    QTest::mousePress(w, Qt::LeftButton, modifiers, from);
    for (int i = 1; i <= 6; ++i) {
        const QPoint at = from + (to - from) * i / 6;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton, Qt::LeftButton,
                         modifiers);
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, modifiers, to);
}

QVector<double> framesOf(const QJsonValue& field)
{
    QVector<double> out;
    for (const QJsonValue& k : field.toObject()[QStringLiteral("keys")].toArray())
        out.push_back(k.toObject()[QStringLiteral("frame")].toDouble());
    return out;
}

} // namespace

class TestTimelineKeys : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init();
    void cleanup() { closeWindow(); }
    void boxSelectDeleteCopyPaste();
    void graphEditorDeleteSnapZoomPan();

private:
    int laneOf(std::uint32_t id) const;
    void goTo(int frame);
    QJsonObject force(int index) { return saved()[QStringLiteral("forces")].toArray()[index].toObject(); }

};

void TestTimelineKeys::init()
{
    openWindow(kScene, QStringLiteral("keys.keyswarm"));
}

int TestTimelineKeys::laneOf(std::uint32_t id) const
{
    for (int i = 0; i < m_timeline->lanes().size(); ++i)
        if (m_timeline->lanes()[i].id == id && m_timeline->lanes()[i].kind == ui::TimelineLane::Kind::Force)
            return i;
    return -1;
}

void TestTimelineKeys::goTo(int frame)
{
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
}

void TestTimelineKeys::boxSelectDeleteCopyPaste()
{
    const int wind = laneOf(3), gust = laneOf(4);
    QVERIFY(wind >= 0 && gust >= 0);
    QCOMPARE(m_timeline->lanes()[wind].animationKeys, (QVector<int>{0, 20, 40, 60}));
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();

    // Shift+drag a box around the diamonds at 20 and 40 (not 0, not 60).
    const QPointF k20 = m_timeline->animationKeyPoint(wind, 1), k40 = m_timeline->animationKeyPoint(wind, 2);
    drag(m_timeline, (k20 + QPointF(-12, -8)).toPoint(), (k40 + QPointF(12, 5)).toPoint(), Qt::ShiftModifier);
    QCOMPARE(m_timeline->selectedAnimationKeys(), (QVector<ui::TimelineKeyRef>{{3, 20}, {3, 40}}));
    QCOMPARE(undo->count(), start); // selecting is not an edit

    // Ctrl+C copies them; Ctrl+V at frame 100 pastes both fields' keys there, 20 frames apart, with
    // their interpolation and handles: one undo step.
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_C, Qt::ControlModifier);
    QCOMPARE(undo->count(), start);
    goTo(100);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo->count(), start + 1);
    QJsonObject w = force(0);
    QCOMPARE(framesOf(w[QStringLiteral("strength")]), (QVector<double>{0, 20, 60, 100}));
    QCOMPARE(framesOf(w[QStringLiteral("speed")]), (QVector<double>{20, 40, 100, 120}));
    const QJsonObject pasted = w[QStringLiteral("strength")].toObject()[QStringLiteral("keys")].toArray()[3].toObject();
    QCOMPARE(pasted[QStringLiteral("value")].toDouble(), 2.0);
    QCOMPARE(pasted[QStringLiteral("interpolation")].toString(), QStringLiteral("bezier"));
    QCOMPARE(pasted[QStringLiteral("out")].toArray()[0].toDouble(), 10.0);
    QCOMPARE(m_timeline->lanes()[wind].animationKeys, (QVector<int>{0, 20, 40, 60, 100, 120}));

    // Delete removes the selected keys (20 and 40) of every field: one step; the speed keeps only
    // its pasted keys.
    QCOMPARE(m_timeline->selectedAnimationKeys().size(), 2);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 2);
    w = force(0);
    QCOMPARE(framesOf(w[QStringLiteral("strength")]), (QVector<double>{0, 60, 100}));
    QCOMPARE(framesOf(w[QStringLiteral("speed")]), (QVector<double>{100, 120}));
    QVERIFY(m_timeline->selectedAnimationKeys().isEmpty());
    QVERIFY(!force(1)[QStringLiteral("strength")].isObject()); // the other force untouched

    // Click one diamond (100), Ctrl+click another (120): both selected. Copy, select the gust's lane,
    // paste at 10: the gust gets them (the fields it has), one step.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(wind, 2).toPoint());
    QTest::mouseClick(m_timeline, Qt::LeftButton, Qt::ControlModifier, m_timeline->animationKeyPoint(wind, 3).toPoint());
    QCOMPARE(m_timeline->selectedAnimationKeys(), (QVector<ui::TimelineKeyRef>{{3, 100}, {3, 120}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_C, Qt::ControlModifier);
    const QPointF gustBody(m_timeline->frameToX(150), m_timeline->laneTop(gust) + 6);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, gustBody.toPoint());
    QCOMPARE(m_timeline->selectedLane(), std::optional<std::uint32_t>(4));
    goTo(10);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo->count(), start + 3);
    const QJsonObject g = force(1);
    QCOMPARE(framesOf(g[QStringLiteral("strength")]), (QVector<double>{10}));
    QCOMPARE(framesOf(g[QStringLiteral("speed")]), (QVector<double>{10, 30}));
    QCOMPARE(framesOf(force(0)[QStringLiteral("speed")]), (QVector<double>{100, 120})); // unchanged

    // Each step undoes on its own, back to the file.
    undo->undo();
    QVERIFY(!force(1)[QStringLiteral("strength")].isObject());
    undo->undo();
    QCOMPARE(framesOf(force(0)[QStringLiteral("speed")]), (QVector<double>{20, 40, 100, 120}));
    undo->undo();
    QCOMPARE(framesOf(force(0)[QStringLiteral("strength")]), (QVector<double>{0, 20, 60}));
    QCOMPARE(framesOf(force(0)[QStringLiteral("speed")]), (QVector<double>{20, 40}));
    QCOMPARE(undo->index(), start);

    // Deleting every key of a field makes it plain (its value: the first key's).
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(wind, 1).toPoint());
    QTest::mouseClick(m_timeline, Qt::LeftButton, Qt::ShiftModifier, m_timeline->animationKeyPoint(wind, 2).toPoint());
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    const QJsonValue speed = force(0).value(QStringLiteral("speed"));
    QVERIFY2(speed.isDouble() || speed.isUndefined(), qPrintable(QJsonDocument(force(0)).toJson()));
    QCOMPARE(framesOf(force(0)[QStringLiteral("strength")]), (QVector<double>{0, 60}));
}

void TestTimelineKeys::graphEditorDeleteSnapZoomPan()
{
    m_window->selection()->select(ui::ItemRef{doc::ItemKind::Force, 3});
    // The newly animatable fields have their key buttons in the inspector: the speed is keyed, the
    // frequency plain.
    QVERIFY(m_window->inspector()->keyButton(QStringLiteral("speed")));
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("speed"))->state(), ui::KeyState::Animated);
    QVERIFY(m_window->inspector()->keyButton(QStringLiteral("frequency")));
    QCOMPARE(m_window->inspector()->keyButton(QStringLiteral("frequency"))->state(), ui::KeyState::Plain);
    // A marker at 50 (M at the playhead).
    goTo(50);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_M);
    auto* dock = m_window->findChild<QDockWidget*>(QStringLiteral("GraphEditorDock"));
    QVERIFY(dock);
    dock->raise();
    ui::GraphEditor* graph = m_window->graphEditor();
    ui::GraphView* view = graph->view();
    QTRY_VERIFY(view->isVisible());
    view->resize(std::max(view->width(), 600), std::max(view->height(), 300));
    QCOMPARE(view->channels().size(), 2); // strength and speed
    view->setFocus();
    QTest::keyClick(view, Qt::Key_F);
    QUndoStack* undo = m_window->document()->undoStack();
    int channel = -1;
    for (int c = 0; c < view->channels().size(); ++c)
        if (view->channels()[c].animation.keys.size() == 3)
            channel = c;
    QVERIFY(channel >= 0);

    // Ctrl+wheel zooms time about the pointer (out here), Shift+wheel the values only: the view
    // changes, the document does not.
    const int steps = undo->count();
    const QPoint centre(view->width() / 2, view->height() / 2);
    const auto wheel = [&](int delta, Qt::KeyboardModifiers modifiers) {
        QWheelEvent e(QPointF(centre), QPointF(view->mapToGlobal(centre)), QPoint(), QPoint(0, delta), Qt::NoButton,
                      modifiers, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &e);
    };
    QRectF range = view->visibleRange();
    wheel(-480, Qt::ControlModifier);
    QVERIFY2(view->visibleRange().width() > 1.5 * range.width(),
             qPrintable(QStringLiteral("%1 -> %2").arg(range.width()).arg(view->visibleRange().width())));
    QCOMPARE(view->visibleRange().height(), range.height());
    // Zoomed out until a frame is under 3.5 px, so a key two frames off a marker is within its reach.
    for (int i = 0; i < 20 && view->toWidget(1, 0).x() - view->toWidget(0, 0).x() >= 3.5; ++i)
        wheel(-120, Qt::ControlModifier);
    range = view->visibleRange();
    wheel(240, Qt::ShiftModifier);
    QVERIFY(view->visibleRange().height() < 0.9 * range.height());
    QCOMPARE(view->visibleRange().width(), range.width());
    QCOMPARE(undo->count(), steps);

    // Drag the strength key at 60 toward frame 52 by the mouse: within 8 px of the marker at 50,
    // it lands on it. One undo step.
    const ui::GraphKeyRef k60{channel, 0, 2};
    const double pxPerFrame = view->toWidget(1, 0).x() - view->toWidget(0, 0).x();
    QVERIFY2(pxPerFrame > 0 && 2 * pxPerFrame < 8, qPrintable(QString::number(pxPerFrame)));
    const QPoint from = view->keyPoint(k60).toPoint();
    int before = undo->count();
    drag(view, from, from + QPoint(int(std::lround(-8 * pxPerFrame)), 0));
    QCOMPARE(undo->count(), before + 1);
    QCOMPARE(framesOf(force(0)[QStringLiteral("strength")]), (QVector<double>{0, 20, 50}));

    // Select the key at 20 and press Delete: one step, the key gone from the file.
    const ui::GraphKeyRef k20{channel, 0, 1};
    QTest::mouseClick(view, Qt::LeftButton, {}, view->keyPoint(k20).toPoint());
    QCOMPARE(view->selection().size(), 1);
    before = undo->count();
    view->setFocus();
    QTest::keyClick(view, Qt::Key_Delete);
    QCOMPARE(undo->count(), before + 1);
    QCOMPARE(framesOf(force(0)[QStringLiteral("strength")]), (QVector<double>{0, 50}));
    undo->undo();
    QCOMPARE(framesOf(force(0)[QStringLiteral("strength")]), (QVector<double>{0, 20, 50}));

    // A middle drag pans: the view moves by what the pointer moved, the document does not.
    const int edits = undo->index();
    range = view->visibleRange();
    QTest::mousePress(view, Qt::MiddleButton, {}, centre);
    QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(60, 0)), QPointF(view->mapToGlobal(centre + QPoint(60, 0))),
                     Qt::NoButton, Qt::MiddleButton, {});
    QApplication::sendEvent(view, &move);
    QTest::mouseRelease(view, Qt::MiddleButton, {}, centre + QPoint(60, 0));
    QVERIFY(view->visibleRange().left() < range.left());
    QCOMPARE(view->visibleRange().width(), range.width());
    QCOMPARE(undo->index(), edits);
}

QTEST_MAIN(TestTimelineKeys)
#include "test_timeline_keys.moc"
