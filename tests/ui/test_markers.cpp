// Markers and the play range in the real editor with real input: M adds a marker at the playhead,
// a double-click on its flag renames it in place, a drag moves it, Delete removes it; [ and ] set
// the play range. The saved file, not the widget, must hold each; every gesture is one undo step;
// dragged keyframe edges snap to markers; a file with bad markers or half a range is refused with
// the JSON path.
#include "document/document.h"
#include "document/document_error.h"
#include "document/scene_reader.h"
#include "main_window.h"
#include "timeline.h"
#include "timeline_test.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QMouseEvent>
#include <QScrollBar>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace ks;

namespace {

const char* kScene = R"({
    "format": "keyswarm", "version": 2,
    "settings": { "fps": 30, "substeps": 2, "durationFrames": 240 },
    "sources": [ { "id": 1, "name": "puff", "shape": "ball", "radius": 0.2, "count": 200, "size": 0.01 } ],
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

QString readError(const QByteArray& json)
{
    try {
        doc::SceneReader::read(json);
    } catch (const doc::DocumentError& e) {
        return QString::fromStdString(e.what());
    }
    return {};
}

} // namespace

class TestMarkers : public testing::TimelineTest
{
    Q_OBJECT

private slots:
    void initTestCase() { prepare(); }
    void init();
    void cleanup() { closeWindow(); }
    void markerGesturesAreSavedAndUndoable();
    void edgesSnapToMarkers();
    void playRangeIsSaved();
    void badMarkersAreRefusedWithTheirPath();

private:
    void goTo(int frame);
    QPoint flagPoint(int marker) const;
};

void TestMarkers::init()
{
    openWindow(kScene, QStringLiteral("markers.keyswarm"));
    if (QTest::currentTestFailed())
        return;
    QTest::mouseMove(m_timeline, QPoint(5, 5));
}

void TestMarkers::goTo(int frame)
{
    // Typed into the timeline's frame box, as an artist would.
    QSpinBox* box = m_timeline->frameBox();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QString::number(frame));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), frame);
    m_timeline->setFocus();
}

QPoint TestMarkers::flagPoint(int marker) const
{
    return m_timeline->markerFlag(marker).center().toPoint();
}

void TestMarkers::markerGesturesAreSavedAndUndoable()
{
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    const auto markers = [&] { return saved()[QStringLiteral("settings")].toObject()[QStringLiteral("markers")].toArray(); };

    // M at frame 50: a marker "M1" there.
    goTo(50);
    QTest::keyClick(m_timeline, Qt::Key_M);
    QCOMPARE(undo->count(), start + 1);
    QCOMPARE(markers().size(), 1);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("frame")].toInt(), 50);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("M1"));

    // Double-click the flag, type a name, Enter.
    QTest::mouseDClick(m_timeline, Qt::LeftButton, {}, flagPoint(0));
    QLineEdit* editor = m_timeline->markerNameEditor();
    QVERIFY(editor->isVisible());
    editor->selectAll();
    QTest::keyClicks(editor, QStringLiteral("gust"));
    QTest::keyClick(editor, Qt::Key_Return);
    QVERIFY(!editor->isVisible());
    QCOMPARE(undo->count(), start + 2);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("gust"));

    // Drag the flag 30 frames later.
    const QPoint from = flagPoint(0);
    drag(m_timeline, from, from + QPoint(int(std::lround(30 * m_timeline->pixelsPerFrame())), 0));
    QCOMPARE(undo->count(), start + 3);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("frame")].toInt(), 80);

    // A second marker, then click the first and press Delete.
    goTo(120);
    QTest::keyClick(m_timeline, Qt::Key_M);
    QCOMPARE(markers().size(), 2);
    QCOMPARE(markers()[1].toObject()[QStringLiteral("name")].toString(), QStringLiteral("M1"));
    QTest::mouseClick(m_timeline, Qt::LeftButton, {}, flagPoint(0));
    QCOMPARE(m_timeline->selectedMarker(), std::optional<int>(80));
    QTest::keyClick(m_timeline, Qt::Key_Delete);
    QCOMPARE(undo->count(), start + 5);
    QCOMPARE(markers().size(), 1);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("frame")].toInt(), 120);

    // Each was one step: undoing them one by one walks back through them.
    undo->undo();
    QCOMPARE(markers().size(), 2);
    undo->undo();
    QCOMPARE(markers().size(), 1);
    QCOMPARE(markers()[0].toObject()[QStringLiteral("frame")].toInt(), 80);
    undo->undo();
    QCOMPARE(markers()[0].toObject()[QStringLiteral("frame")].toInt(), 50);
    undo->undo();
    QCOMPARE(markers()[0].toObject()[QStringLiteral("name")].toString(), QStringLiteral("M1"));
    undo->undo();
    QVERIFY(!saved()[QStringLiteral("settings")].toObject().contains(QStringLiteral("markers")));
    QCOMPARE(m_timeline->markers().size(), 0);
}

void TestMarkers::edgesSnapToMarkers()
{
    goTo(75);
    QTest::keyClick(m_timeline, Qt::Key_M);
    // The keyframe's arrival edge (60) dragged to 73: within 8 px of the marker at 75, it lands there.
    const int lane = 0;
    QCOMPARE(m_timeline->lanes()[lane].id, 6u);
    const int y = m_timeline->laneTop(lane) + m_timeline->laneHeight() / 2;
    const auto edge = [&](double frame) { return int(std::lround(m_timeline->frameToX(frame - 0.5))); };
    drag(m_timeline, QPoint(edge(60), y), QPoint(edge(73), y));
    QVERIFY2(m_window->statusBar()->currentMessage().isEmpty() ||
                 !m_window->statusBar()->currentMessage().contains(QStringLiteral("must")),
             qPrintable(m_window->statusBar()->currentMessage()));
    const QJsonObject k = saved()[QStringLiteral("keyframes")].toArray()[0].toObject();
    QCOMPARE(k[QStringLiteral("arrival")].toDouble(), 75.0);
    // Far from a marker an edge stays on the frame it is dropped on.
    drag(m_timeline, QPoint(edge(20), y), QPoint(edge(40), y));
    QCOMPARE(saved()[QStringLiteral("keyframes")].toArray()[0].toObject()[QStringLiteral("activation")].toDouble(), 40.0);
}

void TestMarkers::playRangeIsSaved()
{
    QUndoStack* undo = m_window->document()->undoStack();
    const int start = undo->count();
    goTo(20);
    QTest::keyClick(m_timeline, Qt::Key_BracketLeft);
    goTo(100);
    QTest::keyClick(m_timeline, Qt::Key_BracketRight);
    QCOMPARE(undo->count(), start + 2);
    const QJsonObject range = saved()[QStringLiteral("settings")].toObject()[QStringLiteral("playRange")].toObject();
    QCOMPARE(range[QStringLiteral("in")].toInt(), 20);
    QCOMPARE(range[QStringLiteral("out")].toInt(), 100);

    // Opened again, the timeline plays 20-100.
    const QString path = m_tmp.filePath(QStringLiteral("saved.keyswarm"));
    m_window->document()->undoStack()->setClean();
    QVERIFY(m_window->openFile(path));
    QCOMPARE(m_timeline->inFrame(), 20);
    QCOMPARE(m_timeline->outFrame(), 100);

    // Clear (Alt+[) is a step; undo gives the range back.
    QTest::keyClick(m_timeline, Qt::Key_BracketLeft, Qt::AltModifier);
    QVERIFY(!saved()[QStringLiteral("settings")].toObject().contains(QStringLiteral("playRange")));
    QCOMPARE(m_timeline->inFrame(), -1);
    undo->undo();
    QCOMPARE(m_timeline->inFrame(), 20);
    QCOMPARE(saved()[QStringLiteral("settings")].toObject()[QStringLiteral("playRange")].toObject()[QStringLiteral("out")].toInt(), 100);
}

void TestMarkers::badMarkersAreRefusedWithTheirPath()
{
    const auto scene = [](const char* settings) {
        return QByteArray(R"({"format": "keyswarm", "version": 2, "settings": { "fps": 30, "substeps": 2,
                             "durationFrames": 240, )") + settings + "}}";
    };
    QVERIFY(readError(scene(R"("markers": [ {"frame": 10, "name": "a"}, {"frame": 40, "name": "b"} ])")).isEmpty());
    QVERIFY2(readError(scene(R"("markers": [ {"frame": 40, "name": "a"}, {"frame": 10, "name": "b"} ])"))
                 .startsWith(QStringLiteral("settings.markers[1].frame")),
             qPrintable(readError(scene(R"("markers": [ {"frame": 40}, {"frame": 10} ])"))));
    QVERIFY(readError(scene(R"("markers": [ {"name": "a"} ])")).startsWith(QStringLiteral("settings.markers[0].frame")));
    QVERIFY(readError(scene(R"("markers": [ {"frame": -3} ])")).startsWith(QStringLiteral("settings.markers[0].frame")));
    QVERIFY(readError(scene(R"("markers": 3)")).startsWith(QStringLiteral("settings.markers")));
    QVERIFY2(readError(scene(R"("playRange": {"in": 10})")).startsWith(QStringLiteral("settings.playRange.out")),
             qPrintable(readError(scene(R"("playRange": {"in": 10})"))));
    QVERIFY(readError(scene(R"("playRange": {"in": 50, "out": 10})")).startsWith(QStringLiteral("settings.playRange.out")));
    QVERIFY(readError(scene(R"("playRange": {"in": 5, "out": 10})")).isEmpty());
}

QTEST_MAIN(TestMarkers)
#include "test_markers.moc"
