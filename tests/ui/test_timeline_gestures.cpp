// Every timeline gesture in the real editor with real mouse events: each handle of each lane kind
// (keyframe edges, arrival diamond, hold end / release marker and body; force start, end and body;
// a source's emission and a rate source's end; camera keys, the camera fields' animation keys) is dragged, and the document is saved
// and read back as JSON: the saved file, not the widget, must hold the new times. Each drag is one
// undo step, and undoing them all gives the opened document back.
#include "document/document.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMouseEvent>
#include <QScrollBar>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 2,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240,
                  "camera": { "position": [0, 0, 5], "target": [0, 0, 0],
                              "keys": [ { "frame": 0, "position": [0, 0, 5], "target": [0, 0, 0] },
                                        { "frame": 100, "position": [1, 0, 5], "target": [0, 0, 0] },
                                        { "frame": 200, "position": [2, 0, 5], "target": [0, 0, 0] } ] } },
    "sources": [
        { "id": 1, "name": "stream", "shape": "ball", "radius": 0.2, "count": 300,
          "emission": "rate", "rate": 150, "startFrame": 10, "size": 0.01 },
        { "id": 2, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 }
    ],
    "forces": [
        { "id": 3, "name": "wind", "kind": "wind", "startFrame": 20, "endFrame": 200 },
        { "id": 4, "name": "drag", "kind": "drag", "startFrame": 0 }
    ],
    "shapes": [
        { "id": 5, "name": "square", "origin": "drawn",
          "polygons": [ { "outer": [[-0.3, -0.3], [0.3, -0.3], [0.3, 0.3], [-0.3, 0.3]] } ] }
    ],
    "keyframes": [
        { "id": 6, "name": "form", "kind": "position", "activation": 20, "arrival": 60,
          "target": { "kind": "shape", "shape": 5 }, "hold": { "durationFrames": 30 } }
    ]
})";

void drag(QWidget* w, QPoint from, QPoint to)
{
    QTest::mousePress(w, Qt::LeftButton, {}, from);
    for (int i = 1; i <= 4; ++i) {
        const QPoint at = from + (to - from) * i / 4;
        QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(w->mapToGlobal(at)), Qt::NoButton,
                         Qt::LeftButton, {});
        QApplication::sendEvent(w, &move);
    }
    QTest::mouseRelease(w, Qt::LeftButton, {}, to);
}

} // namespace

class TestTimelineGestures : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init();
    void cleanup() { closeWindow(); }
    void keyframeHandlesRetime();
    void forceHandlesRetime();
    void sourceHandlesRetime();
    void cameraKeysMove();
    void everyDragIsOneUndoStep();

private:
    /// Scrolls lane `lane` into view; the y of its middle.
    int laneY(int lane);
    /// The index of the lane of item `id` (the camera lane: kind Camera).
    int laneOf(std::uint32_t id, ui::TimelineLane::Kind kind = ui::TimelineLane::Kind::Keyframe) const;
    /// Drags in lane `lane` from frame position `from` to `to` (widget x of frameToX) and checks the
    /// status bar shows no refusal.
    void dragLane(int lane, double fromX, double toX);
};

void TestTimelineGestures::init()
{
    openWindow(kScene, QStringLiteral("gestures.keyswarm"));
    if (QTest::currentTestFailed())
        return;
    QTest::mouseMove(m_timeline, QPoint(5, 5));
}

int TestTimelineGestures::laneY(int lane)
{
    QScrollBar* scroll = m_timeline->verticalScrollBar();
    const int unscrolled = m_timeline->laneTop(lane) + scroll->value();
    scroll->setValue(std::clamp(unscrolled - m_timeline->rulerHeight() - m_timeline->laneHeight(), 0,
                                scroll->maximum()));
    const int y = m_timeline->laneTop(lane) + m_timeline->laneHeight() / 2;
    [&] { QVERIFY2(y > m_timeline->rulerHeight() && y < m_timeline->height(), "lane out of view"); }();
    return y;
}

int TestTimelineGestures::laneOf(std::uint32_t id, ui::TimelineLane::Kind kind) const
{
    const auto& lanes = m_timeline->lanes();
    for (int i = 0; i < lanes.size(); ++i)
        if (lanes[i].kind == kind && (kind == ui::TimelineLane::Kind::Camera || lanes[i].id == id))
            return i;
    return -1;
}

void TestTimelineGestures::dragLane(int lane, double fromX, double toX)
{
    QVERIFY(lane >= 0);
    const int y = laneY(lane);
    m_window->statusBar()->clearMessage();
    const int before = m_window->document()->undoStack()->count();
    drag(m_timeline, QPoint(int(std::lround(fromX)), y), QPoint(int(std::lround(toX)), y));
    QVERIFY2(m_window->statusBar()->currentMessage().isEmpty(), qPrintable(m_window->statusBar()->currentMessage()));
    QCOMPARE(m_window->document()->undoStack()->count(), before + 1);
}

void TestTimelineGestures::keyframeHandlesRetime()
{
    const int lane = laneOf(6);
    const auto edge = [&](int frame) { return m_timeline->frameToX(frame - 0.5); };
    // Activation edge 20 -> 10, arrival diamond 60 -> 70, hold end 100 -> 110 (40 frames of hold),
    // then the body +10: the whole keyframe moves.
    dragLane(lane, edge(20), edge(10));
    dragLane(lane, edge(60), edge(70));
    dragLane(lane, edge(100), edge(110));
    dragLane(lane, m_timeline->frameToX(40), m_timeline->frameToX(50));
    // The release is the instant at the end of the hold (the marker): dragging it is the hold end.
    dragLane(lane, edge(120), edge(125));
    const QJsonObject k = saved()[QStringLiteral("keyframes")].toArray()[0].toObject();
    QCOMPARE(k[QStringLiteral("activation")].toDouble(), 20.0);
    QCOMPARE(k[QStringLiteral("arrival")].toDouble(), 80.0);
    QCOMPARE(k[QStringLiteral("hold")].toObject()[QStringLiteral("durationFrames")].toDouble(), 45.0);
}

void TestTimelineGestures::forceHandlesRetime()
{
    const auto edge = [&](int frame) { return m_timeline->frameToX(frame - 0.5); };
    const int wind = laneOf(3, ui::TimelineLane::Kind::Force);
    dragLane(wind, edge(20), edge(30));                                    // start
    dragLane(wind, edge(200), edge(150));                                  // end
    dragLane(wind, m_timeline->frameToX(90), m_timeline->frameToX(100));   // body: both ends
    const int drag = laneOf(4, ui::TimelineLane::Kind::Force);
    dragLane(drag, edge(0), edge(12));    // start
    dragLane(drag, edge(239), edge(180)); // no end yet: the end edge at the last frame gives it one
    const QJsonArray forces = saved()[QStringLiteral("forces")].toArray();
    QCOMPARE(forces[0].toObject()[QStringLiteral("startFrame")].toDouble(), 40.0);
    QCOMPARE(forces[0].toObject()[QStringLiteral("endFrame")].toDouble(), 160.0);
    QCOMPARE(forces[1].toObject()[QStringLiteral("startFrame")].toDouble(), 12.0);
    QCOMPARE(forces[1].toObject()[QStringLiteral("endFrame")].toDouble(), 180.0);
}

void TestTimelineGestures::sourceHandlesRetime()
{
    const auto edge = [&](int frame) { return m_timeline->frameToX(frame - 0.5); };
    // The rate source emits 300 particles at 150/s: frames 10 -> 70. Its start edge moves the
    // emission whole (+20); its end edge sets the rate (an emission of 20 frames: 450/s).
    const int stream = laneOf(1, ui::TimelineLane::Kind::Source);
    dragLane(stream, edge(10), edge(30));
    dragLane(stream, m_timeline->frameToX(60), m_timeline->frameToX(50)); // body -10
    dragLane(stream, edge(80), edge(40));
    // An all-at-start source is one frame: any grab moves it.
    const int puff = laneOf(2, ui::TimelineLane::Kind::Source);
    dragLane(puff, m_timeline->frameToX(0), m_timeline->frameToX(15));
    const QJsonArray sources = saved()[QStringLiteral("sources")].toArray();
    QCOMPARE(sources[0].toObject()[QStringLiteral("startFrame")].toDouble(), 20.0);
    QCOMPARE(sources[0].toObject()[QStringLiteral("rate")].toDouble(), 450.0);
    QCOMPARE(sources[1].toObject()[QStringLiteral("startFrame")].toDouble(), 15.0);
}

void TestTimelineGestures::cameraKeysMove()
{
    const int camera = laneOf(0, ui::TimelineLane::Kind::Camera);
    dragLane(camera, m_timeline->frameToX(100), m_timeline->frameToX(130));
    // A key stops short of its neighbour: keys keep their order and never share a frame.
    dragLane(camera, m_timeline->frameToX(130), m_timeline->frameToX(230));
    dragLane(camera, m_timeline->frameToX(0), m_timeline->frameToX(8));
    // The old key list was read as the camera position's animation (issue 25): its keys moved.
    const QJsonObject saveCamera = saved()[QStringLiteral("settings")].toObject()[QStringLiteral("camera")].toObject();
    QVERIFY(!saveCamera.contains(QStringLiteral("keys")));
    const QJsonArray keys = saveCamera[QStringLiteral("position")].toObject()[QStringLiteral("keys")].toArray();
    QCOMPARE(keys.size(), 3);
    QCOMPARE(keys[0].toObject()[QStringLiteral("frame")].toInt(), 8);
    QCOMPARE(keys[1].toObject()[QStringLiteral("frame")].toInt(), 199);
    QCOMPARE(keys[1].toObject()[QStringLiteral("value")].toArray()[0].toDouble(), 1.0); // the same key moved
    QCOMPARE(keys[2].toObject()[QStringLiteral("frame")].toInt(), 200);
}

void TestTimelineGestures::everyDragIsOneUndoStep()
{
    const QJsonObject original = saved();
    const auto edge = [&](int frame) { return m_timeline->frameToX(frame - 0.5); };
    dragLane(laneOf(6), edge(60), edge(75));
    dragLane(laneOf(3, ui::TimelineLane::Kind::Force), edge(200), edge(190));
    dragLane(laneOf(1, ui::TimelineLane::Kind::Source), edge(10), edge(14));
    dragLane(laneOf(0, ui::TimelineLane::Kind::Camera), m_timeline->frameToX(100), m_timeline->frameToX(90));
    QUndoStack* undo = m_window->document()->undoStack();
    QCOMPARE(undo->count(), 4);
    while (undo->canUndo())
        undo->undo();
    QCOMPARE(saved(), original);
}

QTEST_MAIN(TestTimelineGestures)
#include "test_timeline_gestures.moc"
