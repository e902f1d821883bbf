// The scene settings' lanes on the timeline (issue 25) and the graph editor's per-field filter,
// with real input in the editor. The look's animated fields (exposure, size multiplier) get a
// "Look" lane under a "Scene" header, its keys as diamonds, expandable into a row per field; its
// diamonds are dragged (snapping to frames and markers), box-selected, deleted, copied and pasted
// like an item's, each one undo step. The camera lane expands into a row per camera field too.
// Clicking a field row (or a key in it) shows only that field's curves in the graph editor, the
// lane's row all of the lane's again. The saved file, not the widget, must hold each edit.
#include "document/document.h"
#include "graph_editor/graph_editor.h"
#include "graph_editor/graph_view.h"
#include "inspector.h"
#include "item_selection.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QDockWidget>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMouseEvent>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

// The exposure keyed 1 @ 0, 2 @ 30, 1 @ 60; the size multiplier 1 @ 30, 2 @ 90; the camera's
// position keyed at 0 and 100 and its field of view at 40 and 100; a turbulence with keyed
// strength and frequency; a marker at 50.
const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240,
                  "markers": [ { "frame": 50, "name": "flash" } ],
                  "look": {
                      "exposure": { "keys": [ { "frame": 0, "value": 1 }, { "frame": 30, "value": 2 },
                                              { "frame": 60, "value": 1 } ] },
                      "sizeMultiplier": { "keys": [ { "frame": 30, "value": 1 }, { "frame": 90, "value": 2 } ] } },
                  "camera": {
                      "position": { "keys": [ { "frame": 0, "value": [0, 0, 6] }, { "frame": 100, "value": [2, 0, 6] } ] },
                      "target": [0, 0, 0],
                      "fov": { "keys": [ { "frame": 40, "value": 40 }, { "frame": 100, "value": 30 } ] } } },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "forces": [
        { "id": 3, "name": "wind", "kind": "turbulence", "startFrame": 0,
          "strength": { "keys": [ { "frame": 0, "value": 0 }, { "frame": 60, "value": 3 } ] },
          "frequency": { "keys": [ { "frame": 20, "value": 1 }, { "frame": 40, "value": 4 } ] } }
    ]
})";

void drag(QWidget* w, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {})
{
    QTest::mousePress(w, Qt::LeftButton, modifiers, from);
    for (int i = 1; i <= 6; ++i) {
        const QPoint at = from + (to - from) * i / 6;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton,
                         Qt::LeftButton, modifiers);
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

class TestTimelineSceneLanes : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init() { openWindow(kScene, QStringLiteral("scene-lanes.keyswarm")); }
    void cleanup() { closeWindow(); }
    void lookLaneGestures();
    void cameraFieldRows();
    void graphEditorShowsTheSelectedRow();
    void anItemWithTheLookLanesId();

private:
    int laneOf(ui::TimelineLane::Kind kind, std::uint32_t id = 0) const;
    int fieldOf(int lane, const QString& key) const;
    void goTo(int frame);
    QJsonObject settings() { return saved()[QStringLiteral("settings")].toObject(); }
    QJsonValue look(const QString& key) { return settings()[QStringLiteral("look")].toObject()[key]; }
    QJsonValue camera(const QString& key) { return settings()[QStringLiteral("camera")].toObject()[key]; }
    /// The header of lane `lane`'s row `field` (-1: its own row), left of the keys.
    QPoint header(int lane, int field = -1) const
    {
        const int top = field < 0 ? m_timeline->laneTop(lane) : m_timeline->fieldRowTop(lane, field);
        return {m_timeline->headerWidth() - 20, top + m_timeline->laneHeight() / 2};
    }
    QStringList shownCurves() const;
};

int TestTimelineSceneLanes::laneOf(ui::TimelineLane::Kind kind, std::uint32_t id) const
{
    for (int i = 0; i < m_timeline->lanes().size(); ++i)
        if (m_timeline->lanes()[i].kind == kind && (id == 0 || m_timeline->lanes()[i].id == id))
            return i;
    return -1;
}

int TestTimelineSceneLanes::fieldOf(int lane, const QString& key) const
{
    const auto& fields = m_timeline->lanes()[lane].fields;
    for (int f = 0; f < fields.size(); ++f)
        if (fields[f].field == key)
            return f;
    return -1;
}

void TestTimelineSceneLanes::goTo(int frame)
{
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
}

QStringList TestTimelineSceneLanes::shownCurves() const
{
    QStringList out;
    for (const ui::GraphChannel& c : m_window->graphEditor()->view()->channels())
        out << c.label;
    return out;
}

void TestTimelineSceneLanes::lookLaneGestures()
{
    const QString exposure = QStringLiteral("look.exposure"), size = QStringLiteral("look.sizeMultiplier");
    const int lookLane = laneOf(ui::TimelineLane::Kind::Look);
    QVERIFY(lookLane >= 0);
    QCOMPARE(laneOf(ui::TimelineLane::Kind::Camera), lookLane + 1); // one "Scene" group: no header between
    QCOMPARE(m_timeline->laneTop(lookLane + 1), m_timeline->laneTop(lookLane) + m_timeline->laneHeight());
    const ui::TimelineLane& lane = m_timeline->lanes()[lookLane];
    QCOMPARE(lane.label, QStringLiteral("Look"));
    QCOMPARE(lane.animationKeys, (QVector<int>{0, 30, 60, 90}));
    QCOMPARE(lane.fields.size(), 2);
    QCOMPARE(lane.fields[0].label, QStringLiteral("Exposure"));
    QCOMPARE(lane.fields[1].label, QStringLiteral("Size multiplier"));
    QVERIFY(!m_timeline->disclosureRect(lookLane).isEmpty());
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    const QJsonObject original = saved();

    // The lane's diamond at 30 dragged to 45 (60 px): the exposure's and the size multiplier's
    // keys there move, the camera's do not. One step.
    const QPoint d30 = m_timeline->animationKeyPoint(lookLane, 1).toPoint();
    drag(m_timeline, d30, d30 + QPoint(60, 0));
    QCOMPARE(undo->count(), start + 1);
    QCOMPARE(framesOf(look(exposure.mid(5))), (QVector<double>{0, 45, 60}));
    QCOMPARE(framesOf(look(size.mid(5))), (QVector<double>{45, 90}));
    QCOMPARE(framesOf(camera(QStringLiteral("fov"))), (QVector<double>{40, 100}));

    // Expanded by its triangle (not an edit): the exposure's key at 60 dragged toward 49 lands on
    // the marker at 50. One step, the size multiplier untouched.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->disclosureRect(lookLane).center());
    QVERIFY(m_timeline->isLaneExpanded(ui::TimelineLane::kLookId));
    QCOMPARE(undo->count(), start + 1);
    const int e = fieldOf(lookLane, exposure), s = fieldOf(lookLane, size);
    QVERIFY(e >= 0 && s >= 0);
    const QPoint e60 = m_timeline->animationKeyPoint(lookLane, 2, e).toPoint();
    drag(m_timeline, e60, e60 - QPoint(44, 0));
    QCOMPARE(undo->count(), start + 2);
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 45, 50}));
    QCOMPARE(framesOf(look(QStringLiteral("sizeMultiplier"))), (QVector<double>{45, 90}));

    // A box in the size multiplier's row around its key at 90, Delete: only that key goes.
    const QPointF s90 = m_timeline->animationKeyPoint(lookLane, 1, s);
    drag(m_timeline, (s90 + QPointF(-10, -7)).toPoint(), (s90 + QPointF(10, 7)).toPoint(), Qt::ShiftModifier);
    QCOMPARE(m_timeline->selectedAnimationKeys(),
             (QVector<ui::TimelineKeyRef>{{ui::TimelineLane::kLookId, 90, size}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 3);
    QCOMPARE(framesOf(look(QStringLiteral("sizeMultiplier"))), (QVector<double>{45}));
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 45, 50}));

    // The exposure's key at 0 clicked in its row, Ctrl+C, Ctrl+V at 120: the exposure gets a key
    // at 120 holding 1, the size multiplier none. One step.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {},
                      m_timeline->animationKeyPoint(lookLane, 0, e).toPoint());
    QCOMPARE(m_timeline->selectedAnimationKeys(),
             (QVector<ui::TimelineKeyRef>{{ui::TimelineLane::kLookId, 0, exposure}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_C, Qt::ControlModifier);
    goTo(120);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo->count(), start + 4);
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 45, 50, 120}));
    QCOMPARE(look(QStringLiteral("exposure"))
                 .toObject()[QStringLiteral("keys")]
                 .toArray()[3]
                 .toObject()[QStringLiteral("value")]
                 .toDouble(),
             1.0);
    QCOMPARE(framesOf(look(QStringLiteral("sizeMultiplier"))), (QVector<double>{45}));

    // A box around the lane's own diamond at 45, Delete: every look field's key there goes (the
    // size multiplier, left without keys, is a plain value again), the camera's stay. One step.
    const int d45 = static_cast<int>(m_timeline->lanes()[lookLane].animationKeys.indexOf(45));
    QVERIFY(d45 >= 0);
    const QPointF p45 = m_timeline->animationKeyPoint(lookLane, d45);
    drag(m_timeline, (p45 + QPointF(-10, -7)).toPoint(), (p45 + QPointF(10, 7)).toPoint(), Qt::ShiftModifier);
    QCOMPARE(m_timeline->selectedAnimationKeys(),
             (QVector<ui::TimelineKeyRef>{{ui::TimelineLane::kLookId, 45}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 5);
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 50, 120}));
    QVERIFY(!look(QStringLiteral("sizeMultiplier")).isObject()); // plain (1, the default: not written)
    QCOMPARE(framesOf(camera(QStringLiteral("position"))), (QVector<double>{0, 100}));

    // U on the selected look lane collapses it (view state: not an edit).
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, header(lookLane));
    QCOMPARE(m_timeline->selectedLane(), std::optional<std::uint32_t>(ui::TimelineLane::kLookId));
    QTest::keyClick(m_timeline, Qt::Key_U);
    QVERIFY(!m_timeline->isLaneExpanded(ui::TimelineLane::kLookId));
    QCOMPARE(undo->count(), start + 5);

    // Each step undoes on its own, back to the file.
    undo->undo();
    QCOMPARE(framesOf(look(QStringLiteral("sizeMultiplier"))), (QVector<double>{45}));
    undo->undo();
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 45, 50}));
    undo->undo();
    QCOMPARE(framesOf(look(QStringLiteral("sizeMultiplier"))), (QVector<double>{45, 90}));
    undo->undo();
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{0, 45, 60}));
    undo->undo();
    QCOMPARE(undo->index(), start);
    QCOMPARE(saved(), original);
}

void TestTimelineSceneLanes::cameraFieldRows()
{
    const int cam = laneOf(ui::TimelineLane::Kind::Camera);
    QVERIFY(cam >= 0);
    QCOMPARE(m_timeline->lanes()[cam].animationKeys, (QVector<int>{0, 40, 100}));
    const int pos = fieldOf(cam, QStringLiteral("camera.position")),
              fov = fieldOf(cam, QStringLiteral("camera.fov"));
    QVERIFY(pos >= 0 && fov >= 0);
    QCOMPARE(m_timeline->lanes()[cam].fields.size(), 2); // only the animated camera fields
    QCOMPARE(m_timeline->lanes()[cam].fields[fov].keys, (QVector<int>{40, 100}));
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    const QJsonObject original = saved();

    // Expanded from the lane's context menu (Show Animated Fields; no Delete, no span to go to):
    // not an edit. The field of view's key at 40 dragged to 70 in its row: the position's keys
    // stay. One step.
    QStringList entries;
    QTimer::singleShot(0, this, [&entries] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        QVERIFY(menu);
        const QList<QAction*> actions = menu->actions();
        for (QAction* a : actions)
            entries << a->text();
        const auto it = std::find_if(actions.begin(), actions.end(), [&](QAction* a) {
            return a->text() == QStringLiteral("Show Animated Fields");
        });
        QVERIFY(it != actions.end());
        QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(*it).center());
    });
    const QPoint at(int(m_timeline->frameToX(150)), m_timeline->laneTop(cam) + 6);
    QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, at, m_timeline->mapToGlobal(at));
    QApplication::sendEvent(m_timeline, &menuEvent);
    QVERIFY(m_timeline->isLaneExpanded(ui::TimelineLane::kCameraId));
    QVERIFY(std::none_of(entries.begin(), entries.end(), [](const QString& e) {
        return e.startsWith(QStringLiteral("Delete")) || e.startsWith(QStringLiteral("Go to"));
    }));
    QCOMPARE(undo->count(), start);
    const QPoint f40 = m_timeline->animationKeyPoint(cam, 0, fov).toPoint();
    drag(m_timeline, f40, f40 + QPoint(120, 0));
    QCOMPARE(undo->count(), start + 1);
    QCOMPARE(framesOf(camera(QStringLiteral("fov"))), (QVector<double>{70, 100}));
    QCOMPARE(framesOf(camera(QStringLiteral("position"))), (QVector<double>{0, 100}));

    // The lane's own diamond at 100 dragged to 110: both fields' keys there move. One step.
    const int d100 = static_cast<int>(m_timeline->lanes()[cam].animationKeys.indexOf(100));
    const QPoint p100 = m_timeline->animationKeyPoint(cam, d100).toPoint();
    drag(m_timeline, p100, p100 + QPoint(40, 0));
    QCOMPARE(undo->count(), start + 2);
    QCOMPARE(framesOf(camera(QStringLiteral("fov"))), (QVector<double>{70, 110}));
    QCOMPARE(framesOf(camera(QStringLiteral("position"))), (QVector<double>{0, 110}));

    // The position's key at 0 clicked in its row and deleted: the field of view keeps its keys.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(cam, 0, pos).toPoint());
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 3);
    QCOMPARE(framesOf(camera(QStringLiteral("position"))), (QVector<double>{110}));
    QCOMPARE(framesOf(camera(QStringLiteral("fov"))), (QVector<double>{70, 110}));

    while (undo->count() > start && undo->canUndo())
        undo->undo();
    QCOMPARE(saved(), original);
}

void TestTimelineSceneLanes::graphEditorShowsTheSelectedRow()
{
    // The graph editor floats beside the timeline, so both take clicks.
    auto* dock = m_window->findChild<QDockWidget*>(QStringLiteral("GraphEditorDock"));
    QVERIFY(dock);
    dock->setFloating(true);
    dock->resize(700, 360);
    dock->show();
    ui::GraphView* view = m_window->graphEditor()->view();
    QTRY_VERIFY(view->isVisible());
    QVERIFY(m_timeline->isVisible());

    // The force's row: all its curves. A click on its frequency's key in the expanded lane: that
    // curve alone; the lane's row again: all of them.
    const int wind = laneOf(ui::TimelineLane::Kind::Force, 3);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, header(wind));
    QCOMPARE(shownCurves(), (QStringList{QStringLiteral("Strength"), QStringLiteral("Frequency")}));
    QTest::keyClick(m_timeline, Qt::Key_U);
    QVERIFY(m_timeline->isLaneExpanded(3));
    const int freq = fieldOf(wind, QStringLiteral("frequency"));
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(wind, 0, freq).toPoint());
    QCOMPARE(shownCurves(), QStringList{QStringLiteral("Frequency")});
    QCOMPARE(m_timeline->selectedField(), QStringLiteral("frequency"));

    // In the graph, every key shown box-selected and held (the Hold preset): the frequency's keys
    // are constant in the file, the strength's are not. One step.
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    view->setFocus();
    QTest::keyClick(view, Qt::Key_F);
    drag(view, QPoint(3, 3), QPoint(view->width() - 3, view->height() - 3));
    QCOMPARE(view->selection().size(), 2);
    QTest::mouseClick(m_window->graphEditor()->presetButton(ui::Easing::Hold), Qt::LeftButton);
    QCOMPARE(undo->count(), start + 1);
    const QJsonObject force = saved()[QStringLiteral("forces")].toArray()[0].toObject();
    const QJsonArray frequency =
        force[QStringLiteral("frequency")].toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(frequency[0].toObject()[QStringLiteral("interpolation")].toString(), QStringLiteral("constant"));
    for (const QJsonValue& k : force[QStringLiteral("strength")].toObject()[QStringLiteral("keys")].toArray())
        QVERIFY(k.toObject()[QStringLiteral("interpolation")].toString() != QStringLiteral("constant"));
    undo->undo();
    QCOMPARE(undo->count(), start + 1);
    QCOMPARE(undo->index(), start);

    // A field row's header selects it too; the lane's row brings every curve of the item back.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {},
                      header(wind, fieldOf(wind, QStringLiteral("strength"))));
    QCOMPARE(shownCurves(), QStringList{QStringLiteral("Strength")});
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, header(wind));
    QCOMPARE(shownCurves(), (QStringList{QStringLiteral("Strength"), QStringLiteral("Frequency")}));

    // The look lane's row: the look's curves, not the camera's; the camera lane's position row:
    // that vector's curve alone, with its x, y and z.
    const int lookLane = laneOf(ui::TimelineLane::Kind::Look);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, header(lookLane));
    QCOMPARE(shownCurves(), (QStringList{QStringLiteral("Exposure"), QStringLiteral("Size multiplier")}));
    // ... and the inspector the settings (the look's key buttons), no item selected.
    QVERIFY(!m_window->selection()->current());
    QVERIFY(m_window->inspector()->keyButton(QStringLiteral("look.exposure")));
    QCOMPARE(m_timeline->selectedLane(), std::optional<std::uint32_t>(ui::TimelineLane::kLookId));
    const int cam = laneOf(ui::TimelineLane::Kind::Camera);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, header(cam));
    QCOMPARE(shownCurves(),
             (QStringList{QStringLiteral("Camera position"), QStringLiteral("Camera field of view")}));
    QTest::keyClick(m_timeline, Qt::Key_U);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {},
                      header(cam, fieldOf(cam, QStringLiteral("camera.position"))));
    QCOMPARE(shownCurves(), QStringList{QStringLiteral("Camera position")});
    QCOMPARE(view->channels()[0].componentNames,
             (QStringList{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")}));
    QCOMPARE(undo->index(), start);
}

void TestTimelineSceneLanes::anItemWithTheLookLanesId()
{
    // A file may give an item the look lane's id (any uint32): the look lane takes another, and
    // each lane opens, and loses its keys, on its own.
    closeWindow();
    openWindow(R"({
        "format": "keyswarm", "version": 3,
        "settings": { "fps": 30, "substeps": 2, "durationFrames": 120,
                      "look": { "exposure": { "keys": [ { "frame": 10, "value": 1 }, { "frame": 20, "value": 2 } ] } } },
        "forces": [ { "id": 4294967295, "name": "wind", "kind": "turbulence", "startFrame": 0,
                      "strength": { "keys": [ { "frame": 10, "value": 0 }, { "frame": 30, "value": 3 } ] } } ]
    })",
               QStringLiteral("ids.keyswarm"));
    const int wind = laneOf(ui::TimelineLane::Kind::Force), lookLane = laneOf(ui::TimelineLane::Kind::Look);
    QVERIFY(wind >= 0 && lookLane >= 0);
    QCOMPARE(m_timeline->lanes()[wind].id, ui::TimelineLane::kLookId);
    const std::uint32_t lookId = m_timeline->lanes()[lookLane].id;
    QVERIFY(lookId != ui::TimelineLane::kLookId);
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->disclosureRect(lookLane).center());
    QVERIFY(m_timeline->isLaneExpanded(lookId));
    QVERIFY(!m_timeline->isLaneExpanded(ui::TimelineLane::kLookId));
    // The look's diamond at 10 clicked and deleted: the exposure's key goes, the wind's stays.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(lookLane, 0).toPoint());
    QCOMPARE(m_timeline->selectedAnimationKeys(), (QVector<ui::TimelineKeyRef>{{lookId, 10}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(framesOf(look(QStringLiteral("exposure"))), (QVector<double>{20}));
    QCOMPARE(framesOf(saved()[QStringLiteral("forces")].toArray()[0].toObject()[QStringLiteral("strength")]),
             (QVector<double>{10, 30}));
}

QTEST_MAIN(TestTimelineSceneLanes)
#include "test_timeline_scene_lanes.moc"
