// A timeline lane expanded into one row per animated field (issue 25), with real input in the
// editor: the disclosure triangle expands a force with keyed strength and frequency into a
// "Strength" and a "Frequency" row; a key dragged in the frequency row moves only the frequency's
// key (snapping to frames and to a marker), a box in the strength row selects only its keys and
// Delete removes only them, a key copied in a field row pastes into that field only; each is one
// undo step, and collapsing is not an edit. Many expanded lanes scroll. The saved file, not the
// widget, must hold each. U on the selected lane and the lane's context menu expand and collapse too.
#include "document/document.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMouseEvent>
#include <QScrollBar>
#include <QSpinBox>
#include <QTimer>
#include <QUndoStack>
#include <QWheelEvent>
#include <QtTest>

using namespace ks;

namespace {

// "wind": strength keyed 0 @ 0, 2 @ 20, 3 @ 60 and frequency keyed 1 @ 20, 4 @ 40; "gust" plain;
// a marker at 50.
const char* kScene = R"({
    "format": "keyswarm", "version": 3,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240,
                  "markers": [ { "frame": 50, "name": "gust" } ] },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
    "forces": [
        { "id": 3, "name": "wind", "kind": "turbulence", "startFrame": 0,
          "strength": { "keys": [ { "frame": 0, "value": 0 }, { "frame": 20, "value": 2 }, { "frame": 60, "value": 3 } ] },
          "frequency": { "keys": [ { "frame": 20, "value": 1 }, { "frame": 40, "value": 4 } ] } },
        { "id": 4, "name": "gust", "kind": "turbulence", "strength": 1, "startFrame": 0 }
    ]
})";

// Twelve turbulences, each with keyed strength and frequency.
QByteArray manyForces()
{
    QJsonArray forces;
    for (int i = 0; i < 12; ++i) {
        const auto keys = [&](double a, double b) {
            return QJsonObject{
                {QStringLiteral("keys"),
                 QJsonArray{
                     QJsonObject{{QStringLiteral("frame"), 10 + i * 5}, {QStringLiteral("value"), a}},
                     QJsonObject{{QStringLiteral("frame"), 80 + i * 5}, {QStringLiteral("value"), b}}}}};
        };
        forces.push_back(QJsonObject{{QStringLiteral("id"), 10 + i},
                                     {QStringLiteral("name"), QStringLiteral("wind %1").arg(i + 1)},
                                     {QStringLiteral("kind"), QStringLiteral("turbulence")},
                                     {QStringLiteral("startFrame"), 0},
                                     {QStringLiteral("strength"), keys(0, 2)},
                                     {QStringLiteral("frequency"), keys(1, 3)}});
    }
    const QJsonObject scene{
        {QStringLiteral("format"), QStringLiteral("keyswarm")},
        {QStringLiteral("version"), 3},
        {QStringLiteral("settings"), QJsonObject{{QStringLiteral("fps"), 30},
                                                 {QStringLiteral("substeps"), 2},
                                                 {QStringLiteral("durationFrames"), 240}}},
        {QStringLiteral("forces"), forces}};
    return QJsonDocument(scene).toJson();
}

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

class TestTimelineFieldRows : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void cleanup() { closeWindow(); }
    void expandDragDeleteCopyPasteCollapse();
    void manyRowsScroll();

private:
    int laneOf(std::uint32_t id) const;
    void goTo(int frame);
    QJsonObject force(int index) { return saved()[QStringLiteral("forces")].toArray()[index].toObject(); }
    QVector<double> strength() { return framesOf(force(0)[QStringLiteral("strength")]); }
    QVector<double> frequency() { return framesOf(force(0)[QStringLiteral("frequency")]); }
};

int TestTimelineFieldRows::laneOf(std::uint32_t id) const
{
    for (int i = 0; i < m_timeline->lanes().size(); ++i)
        if (m_timeline->lanes()[i].id == id && m_timeline->lanes()[i].kind == ui::TimelineLane::Kind::Force)
            return i;
    return -1;
}

void TestTimelineFieldRows::goTo(int frame)
{
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
}

void TestTimelineFieldRows::expandDragDeleteCopyPasteCollapse()
{
    openWindow(kScene, QStringLiteral("rows.keyswarm"));
    const int wind = laneOf(3), gust = laneOf(4);
    QVERIFY(wind >= 0 && gust == wind + 1);
    const ui::TimelineLane& lane = m_timeline->lanes()[wind];
    QCOMPARE(lane.fields.size(), 2);
    QCOMPARE(lane.fields[0].label, QStringLiteral("Strength"));
    QCOMPARE(lane.fields[0].keys, (QVector<int>{0, 20, 60}));
    QCOMPARE(lane.fields[1].label, QStringLiteral("Frequency"));
    QCOMPARE(lane.fields[1].keys, (QVector<int>{20, 40}));
    QVERIFY(m_timeline->disclosureRect(gust).isEmpty()); // nothing animated: no triangle
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();

    // Collapsed: no field rows, the gust right under the wind. A click on the triangle expands it.
    QCOMPARE(m_timeline->fieldRowTop(wind, 0), -1);
    QCOMPARE(m_timeline->laneTop(gust), m_timeline->laneTop(wind) + m_timeline->laneHeight());
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->disclosureRect(wind).center());
    QVERIFY(m_timeline->isLaneExpanded(3));
    const int h = m_timeline->laneHeight();
    QCOMPARE(m_timeline->fieldRowTop(wind, 0), m_timeline->laneTop(wind) + h);
    QCOMPARE(m_timeline->fieldRowTop(wind, 1), m_timeline->laneTop(wind) + 2 * h);
    QCOMPARE(m_timeline->laneTop(gust), m_timeline->laneTop(wind) + 3 * h);
    QCOMPARE(undo->count(), start); // view state, not an edit

    // Drag the frequency's key at 20 by 10 frames (40 px) in its row: only the frequency's key
    // moves, the strength's key at 20 stays. One step.
    const QPoint f20 = m_timeline->animationKeyPoint(wind, 0, 1).toPoint();
    drag(m_timeline, f20, f20 + QPoint(40, 0));
    QCOMPARE(undo->count(), start + 1);
    QCOMPARE(frequency(), (QVector<double>{30, 40}));
    QCOMPARE(strength(), (QVector<double>{0, 20, 60}));
    QVERIFY(m_timeline->isLaneExpanded(3)); // the rows stay open across the edit

    // Its key at 40 dragged toward 49 lands on the marker at 50 (within 8 px). One step.
    const QPoint f40 = m_timeline->animationKeyPoint(wind, 1, 1).toPoint();
    drag(m_timeline, f40, f40 + QPoint(36, 0));
    QCOMPARE(undo->count(), start + 2);
    QCOMPARE(frequency(), (QVector<double>{30, 50}));
    QCOMPARE(strength(), (QVector<double>{0, 20, 60}));

    // Shift+drag a box in the strength row around its keys at 20 and 60: only those two are
    // selected; Delete removes them, not the frequency's. One step.
    const QPointF s20 = m_timeline->animationKeyPoint(wind, 1, 0),
                  s60 = m_timeline->animationKeyPoint(wind, 2, 0);
    drag(m_timeline, (s20 + QPointF(-10, -7)).toPoint(), (s60 + QPointF(10, 7)).toPoint(), Qt::ShiftModifier);
    QCOMPARE(m_timeline->selectedAnimationKeys(),
             (QVector<ui::TimelineKeyRef>{{3, 20, QStringLiteral("strength")},
                                          {3, 60, QStringLiteral("strength")}}));
    QCOMPARE(undo->count(), start + 2);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 3);
    QCOMPARE(strength(), (QVector<double>{0}));
    QCOMPARE(frequency(), (QVector<double>{30, 50}));

    // Click the frequency's key at 30, Ctrl+C, Ctrl+V at 100: the frequency gets a key at 100,
    // the strength none. One step.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->animationKeyPoint(wind, 0, 1).toPoint());
    QCOMPARE(m_timeline->selectedAnimationKeys(),
             (QVector<ui::TimelineKeyRef>{{3, 30, QStringLiteral("frequency")}}));
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_C, Qt::ControlModifier);
    goTo(100);
    m_timeline->setFocus();
    QTest::keyClick(m_timeline, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo->count(), start + 4);
    QCOMPARE(frequency(), (QVector<double>{30, 50, 100}));
    QCOMPARE(force(0)[QStringLiteral("frequency")]
                 .toObject()[QStringLiteral("keys")]
                 .toArray()[2]
                 .toObject()[QStringLiteral("value")]
                 .toDouble(),
             1.0); // the value the key at 30 held
    QCOMPARE(strength(), (QVector<double>{0}));
    QVERIFY(!force(1)[QStringLiteral("frequency")].isObject()); // the other force untouched

    // Collapse: the rows go, the merged diamonds stay; not an edit, the file unchanged.
    const QJsonObject before = saved();
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->disclosureRect(wind).center());
    QVERIFY(!m_timeline->isLaneExpanded(3));
    QCOMPARE(m_timeline->fieldRowTop(wind, 0), -1);
    QCOMPARE(m_timeline->laneTop(gust), m_timeline->laneTop(wind) + h);
    QCOMPARE(m_timeline->lanes()[wind].animationKeys, (QVector<int>{0, 30, 50, 100}));
    QCOMPARE(undo->count(), start + 4);
    QCOMPARE(saved(), before);

    // U on the selected lane (After Effects' key) shows its fields and hides them again; so does
    // the lane's context menu. None is an edit.
    QTest::mouseClick(m_timeline, Qt::LeftButton, {},
                      QPoint(m_timeline->frameToX(150), m_timeline->laneTop(wind) + 6));
    QCOMPARE(m_timeline->selectedLane(), std::optional<std::uint32_t>(3));
    QTest::keyClick(m_timeline, Qt::Key_U);
    QVERIFY(m_timeline->isLaneExpanded(3));
    QTest::keyClick(m_timeline, Qt::Key_U);
    QVERIFY(!m_timeline->isLaneExpanded(3));
    for (const QString& entry :
         {QStringLiteral("Show Animated Fields"), QStringLiteral("Hide Animated Fields")}) {
        const bool expanded = !m_timeline->isLaneExpanded(3);
        QTimer::singleShot(0, this, [entry] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            QVERIFY(menu);
            const QList<QAction*> actions = menu->actions();
            const auto it =
                std::find_if(actions.begin(), actions.end(), [&](QAction* a) { return a->text() == entry; });
            QVERIFY2(it != actions.end(), qPrintable(entry));
            QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(*it).center());
        });
        const QPoint at(int(m_timeline->frameToX(150)), m_timeline->laneTop(wind) + 6);
        QContextMenuEvent menuEvent(QContextMenuEvent::Mouse, at, m_timeline->mapToGlobal(at));
        QApplication::sendEvent(m_timeline, &menuEvent);
        QCOMPARE(m_timeline->isLaneExpanded(3), expanded);
    }
    QCOMPARE(undo->count(), start + 4);
    QCOMPARE(saved(), before);

    // Each step undoes on its own, back to the file.
    undo->undo();
    QCOMPARE(frequency(), (QVector<double>{30, 50}));
    undo->undo();
    QCOMPARE(strength(), (QVector<double>{0, 20, 60}));
    undo->undo();
    QCOMPARE(frequency(), (QVector<double>{30, 40}));
    undo->undo();
    QCOMPARE(frequency(), (QVector<double>{20, 40}));
    QCOMPARE(strength(), (QVector<double>{0, 20, 60}));
    QCOMPARE(undo->index(), start);
}

void TestTimelineFieldRows::manyRowsScroll()
{
    openWindow(manyForces(), QStringLiteral("many.keyswarm"));
    QCOMPARE(m_timeline->lanes().size(), 12);
    // Expand every lane by its triangle, wheeling the lanes up when the next one is out of view.
    for (int i = 0; i < 12; ++i) {
        for (int turns = 0; turns < 40 && m_timeline->disclosureRect(i).bottom() >= m_timeline->height();
             ++turns) {
            const QPoint at(m_timeline->width() / 2, m_timeline->height() - 10);
            QWheelEvent wheel(QPointF(at), QPointF(m_timeline->mapToGlobal(at)), QPoint(), QPoint(0, -120),
                              Qt::NoButton, {}, Qt::NoScrollPhase, false);
            QApplication::sendEvent(m_timeline, &wheel);
        }
        QVERIFY2(m_timeline->disclosureRect(i).top() >= m_timeline->rulerHeight(),
                 qPrintable(QString::number(i)));
        QTest::mouseClick(m_timeline, Qt::LeftButton, {}, m_timeline->disclosureRect(i).center());
        QVERIFY(m_timeline->isLaneExpanded(10 + i));
    }
    // 1 header + 12 lanes x 3 rows do not fit: the lanes scroll, down to the last field row.
    QScrollBar* scroll = m_timeline->verticalScrollBar();
    QVERIFY(scroll->isVisible());
    QCOMPARE(scroll->maximum(),
             37 * m_timeline->laneHeight() - (m_timeline->height() - m_timeline->rulerHeight()));
    scroll->setValue(scroll->maximum());
    QCOMPARE(m_timeline->fieldRowTop(11, 1) + m_timeline->laneHeight(), m_timeline->height());

    // The last force's frequency key at 135 dragged 5 frames on in its row: the file has it at 140.
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    const QPoint key = m_timeline->animationKeyPoint(11, 1, 1).toPoint();
    drag(m_timeline, key, key + QPoint(20, 0));
    QCOMPARE(undo->count(), start + 1);
    const QJsonObject last = force(11);
    QCOMPARE(framesOf(last[QStringLiteral("frequency")]), (QVector<double>{65, 140}));
    QCOMPARE(framesOf(last[QStringLiteral("strength")]), (QVector<double>{65, 135}));
}

QTEST_MAIN(TestTimelineFieldRows)
#include "test_timeline_field_rows.moc"
