// The timeline reports scrubs, lane moves and retimes as signals; a drag is one finished edit.
#include "timeline.h"

#include <QPainter>
#include <QSignalSpy>
#include <QtTest>

using namespace ks::ui;

class TestTimeline : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void scrubbingTheRulerMovesThePlayhead();
    void draggingTheBodyMovesTheLaneAsOneEdit();
    void draggingTheArrivalEdgeRetimes();
    void keysStepAndJump();
    void doubleClickAsksForAKeyframe();
    void theReleaseIsAnInstantMarker();
    void coloursFollowThePalette();

private:
    Timeline* m_timeline = nullptr;
};

void TestTimeline::init()
{
    m_timeline = new Timeline;
    m_timeline->resize(120 + 240 * 4, 120);
    m_timeline->setFrameCount(240);
    m_timeline->setPixelsPerFrame(4.0);
    TimelineLane lane;
    lane.id = QStringLiteral("kf1");
    lane.label = QStringLiteral("Howdy");
    lane.activation = 20;
    lane.arrival = 80;
    lane.hold = 30;
    lane.release = 20;
    m_timeline->setLanes({lane});
    m_timeline->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_timeline));
}

void TestTimeline::cleanup()
{
    delete m_timeline;
    m_timeline = nullptr;
}

void TestTimeline::scrubbingTheRulerMovesThePlayhead()
{
    QSignalSpy frames(m_timeline, &Timeline::currentFrameChanged);
    const int y = m_timeline->rulerHeight() / 2;
    QTest::mousePress(m_timeline, Qt::LeftButton, {}, QPoint(int(m_timeline->frameToX(50)), y));
    QTest::mouseMove(m_timeline, QPoint(int(m_timeline->frameToX(120)), y));
    QTest::mouseRelease(m_timeline, Qt::LeftButton, {}, QPoint(int(m_timeline->frameToX(120)), y));
    QCOMPARE(m_timeline->currentFrame(), 120);
    QVERIFY(frames.count() >= 2);
    QCOMPARE(frames.first().at(0).toInt(), 50);
    QCOMPARE(frames.last().at(0).toInt(), 120);
}

void TestTimeline::draggingTheBodyMovesTheLaneAsOneEdit()
{
    QSignalSpy edits(m_timeline, &Timeline::laneEdited);
    const int y = m_timeline->laneTop(0) + m_timeline->laneHeight() / 2;
    const int x0 = int(m_timeline->frameToX(50));
    QTest::mousePress(m_timeline, Qt::LeftButton, {}, QPoint(x0, y));
    QTest::mouseMove(m_timeline, QPoint(x0 + 20, y));
    QTest::mouseMove(m_timeline, QPoint(x0 + 40, y));
    QTest::mouseRelease(m_timeline, Qt::LeftButton, {}, QPoint(x0 + 40, y));
    QVERIFY(edits.count() >= 2);
    int finished = 0;
    for (const auto& call : edits)
        finished += call.at(1).toBool() ? 1 : 0;
    QCOMPARE(finished, 1);
    const auto lane = edits.last().at(0).value<TimelineLane>();
    QCOMPARE(lane.activation, 30); // 40 px at 4 px/frame
    QCOMPARE(lane.arrival, 90);
    QCOMPARE(lane.hold, 30);
    QCOMPARE(lane.release, 20);
    QCOMPARE(m_timeline->selectedLane(), QStringLiteral("kf1"));
}

void TestTimeline::draggingTheArrivalEdgeRetimes()
{
    QSignalSpy edits(m_timeline, &Timeline::laneEdited);
    const int y = m_timeline->laneTop(0) + m_timeline->laneHeight() / 2;
    const int edge = int(std::lround(m_timeline->frameToX(80 - 0.5)));
    QTest::mousePress(m_timeline, Qt::LeftButton, {}, QPoint(edge, y));
    QTest::mouseMove(m_timeline, QPoint(edge - 40, y));
    QTest::mouseRelease(m_timeline, Qt::LeftButton, {}, QPoint(edge - 40, y));
    QVERIFY(!edits.isEmpty());
    const auto lane = edits.last().at(0).value<TimelineLane>();
    QCOMPARE(lane.activation, 20);
    QCOMPARE(lane.arrival, 70);
    QCOMPARE(lane.hold, 30); // the tail keeps its durations
    // Arrival can never pass activation.
    QTest::mousePress(m_timeline, Qt::LeftButton, {},
                      QPoint(int(std::lround(m_timeline->frameToX(70 - 0.5))), y));
    QTest::mouseMove(m_timeline, QPoint(int(m_timeline->frameToX(0)), y));
    QTest::mouseRelease(m_timeline, Qt::LeftButton, {}, QPoint(int(m_timeline->frameToX(0)), y));
    QCOMPARE(edits.last().at(0).value<TimelineLane>().arrival, 21);
}

void TestTimeline::keysStepAndJump()
{
    QSignalSpy play(m_timeline, &Timeline::playPauseRequested);
    m_timeline->setFocus();
    m_timeline->setCurrentFrame(10);
    QTest::keyClick(m_timeline, Qt::Key_Right);
    QCOMPARE(m_timeline->currentFrame(), 11);
    QTest::keyClick(m_timeline, Qt::Key_Left);
    QTest::keyClick(m_timeline, Qt::Key_Left);
    QCOMPARE(m_timeline->currentFrame(), 9);
    QTest::keyClick(m_timeline, Qt::Key_End);
    QCOMPARE(m_timeline->currentFrame(), 239);
    QTest::keyClick(m_timeline, Qt::Key_Right);
    QCOMPARE(m_timeline->currentFrame(), 239);
    QTest::keyClick(m_timeline, Qt::Key_Home);
    QCOMPARE(m_timeline->currentFrame(), 0);
    QTest::keyClick(m_timeline, Qt::Key_Space);
    QCOMPARE(play.count(), 1);
}

void TestTimeline::doubleClickAsksForAKeyframe()
{
    QSignalSpy add(m_timeline, &Timeline::addKeyframeRequested);
    const int y = m_timeline->laneTop(0) + m_timeline->laneHeight() / 2;
    QTest::mouseDClick(m_timeline, Qt::LeftButton, {}, QPoint(int(m_timeline->frameToX(200)), y));
    QCOMPARE(add.count(), 1);
    QCOMPARE(add.first().at(0).toInt(), 200);
}

void TestTimeline::theReleaseIsAnInstantMarker()
{
    // The engine releases in one step at the end of the hold: a marker there, no span after it.
    TimelineLane lane = m_timeline->lanes().first();
    lane.release = 0;
    m_timeline->setLanes({lane});
    const QImage image = m_timeline->grab().toImage();
    const QColor release = Timeline::segmentColor(2, m_timeline->palette());
    const int y = m_timeline->laneTop(0) + m_timeline->laneHeight() - 6;
    const int x = int(m_timeline->frameToX(lane.holdEnd() - 0.5));
    bool marker = false;
    for (int dx = -1; dx <= 1; ++dx)
        marker = marker || image.pixelColor(x + dx, y) == release;
    QVERIFY2(marker, "no release marker at the end of the hold");
    // Ten frames later there is no release segment: the lane's background shows.
    const QColor after = image.pixelColor(int(m_timeline->frameToX(lane.holdEnd() + 10)), y);
    QVERIFY(after != release);
    QCOMPARE(after, m_timeline->palette().color(QPalette::Base));
    // An attribute keyframe holds nothing, so it releases nothing.
    lane.releases = false;
    m_timeline->setLanes({lane});
    const QImage plain = m_timeline->grab().toImage();
    for (int dx = -1; dx <= 1; ++dx)
        QVERIFY(plain.pixelColor(x + dx, y) != release);
}

void TestTimeline::coloursFollowThePalette()
{
    // Light and dark palettes: the empty area under the lanes is the palette's base colour.
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(45, 45, 48));
    dark.setColor(QPalette::Base, QColor(30, 30, 32));
    dark.setColor(QPalette::AlternateBase, QColor(40, 40, 44));
    dark.setColor(QPalette::Text, QColor(230, 230, 230));
    dark.setColor(QPalette::Button, QColor(50, 50, 54));
    dark.setColor(QPalette::ButtonText, QColor(230, 230, 230));
    for (const QPalette& palette : {QPalette(QColor(240, 240, 240)), dark}) {
        m_timeline->setPalette(palette);
        const QImage image = m_timeline->grab().toImage();
        const QPoint empty(m_timeline->width() - 5, m_timeline->laneTop(1) + m_timeline->laneHeight() + 4);
        QCOMPARE(image.pixelColor(empty), palette.color(QPalette::Base));
        const QPoint ruler(10, 1); // left of the playhead, above the frame label
        QCOMPARE(image.pixelColor(ruler), palette.color(QPalette::Button));
    }
}

QTEST_MAIN(TestTimeline)
#include "test_timeline.moc"
