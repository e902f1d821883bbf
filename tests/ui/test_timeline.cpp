// The timeline reports scrubs, lane moves and retimes as signals; a drag is one finished edit.
#include "timeline.h"

#include <QPainter>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest/qtestspontaneevent.h>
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
    void lanesThatDoNotFitScrollVertically();
    void theFrameBoxTypesAFrame();
    void thePlayRangeIsShadedOutside();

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
    lane.id = 1;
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
    QCOMPARE(m_timeline->selectedLane(), std::optional<std::uint32_t>(1));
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
        const QPoint empty(m_timeline->width() - 5, m_timeline->laneTop(1) + 4); // just under the last lane
        QCOMPARE(image.pixelColor(empty), palette.color(QPalette::Base));
        const QPoint ruler(10, 1); // left of the playhead, above the frame label
        QCOMPARE(image.pixelColor(ruler), palette.color(QPalette::Button));
    }
}

void TestTimeline::lanesThatDoNotFitScrollVertically()
{
    QVector<TimelineLane> lanes;
    for (int i = 0; i < 12; ++i) {
        TimelineLane l;
        l.id = static_cast<std::uint32_t>(10 + i);
        l.label = QStringLiteral("lane %1").arg(i);
        l.activation = 10 + i;
        l.arrival = 60 + i;
        lanes.push_back(l);
    }
    for (int i = 0; i < 4; ++i) {
        TimelineLane l;
        l.id = static_cast<std::uint32_t>(100 + i);
        l.label = QStringLiteral("force %1").arg(i);
        l.kind = TimelineLane::Kind::Force;
        l.arrival = 239;
        lanes.push_back(l);
    }
    m_timeline->setLanes(lanes);
    QScrollBar* bar = m_timeline->verticalScrollBar();
    QVERIFY(bar->isVisible());
    // The last lane is below the bottom; the wheel over the lanes scrolls them into view.
    const int last = static_cast<int>(lanes.size()) - 1;
    QVERIFY(m_timeline->laneTop(last) > m_timeline->height());
    const QPoint over(m_timeline->width() / 2, m_timeline->rulerHeight() + 20);
    for (int i = 0; i < 10; ++i) {
        QWheelEvent wheel(QPointF(over), QPointF(m_timeline->mapToGlobal(over)), QPoint(), QPoint(0, -120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QSpontaneKeyEvent::setSpontaneous(&wheel);
        qApp->notify(m_timeline, &wheel);
    }
    QCOMPARE(bar->value(), bar->maximum());
    QVERIFY(m_timeline->laneTop(last) + m_timeline->laneHeight() <= m_timeline->height());
    QCOMPARE(m_timeline->firstVisibleFrame(), 0.0); // scrolled, not panned
    // A click on the scrolled lane picks that lane.
    std::vector<std::uint32_t> selected;
    connect(m_timeline, &Timeline::laneSelected, this, [&](const TimelineLane& lane) { selected.push_back(lane.id); });
    QTest::mouseClick(m_timeline, Qt::LeftButton, {},
                      QPoint(int(m_timeline->frameToX(100)), m_timeline->laneTop(last) + 12));
    QCOMPARE(selected, std::vector<std::uint32_t>{103});
    // Selected from elsewhere: the first lane comes back into view.
    m_timeline->setSelectedLane(10);
    QVERIFY(m_timeline->laneTop(0) >= m_timeline->rulerHeight());
    QCOMPARE(bar->value(), 0); // with its group header
}

void TestTimeline::theFrameBoxTypesAFrame()
{
    QSignalSpy frames(m_timeline, &Timeline::currentFrameChanged);
    QSpinBox* box = m_timeline->frameBox();
    QVERIFY(box->isVisible());
    QTest::mouseClick(box, Qt::LeftButton, {}, QPoint(6, box->height() / 2));
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("191"));
    QCOMPARE(frames.count(), 0); // not while typing: 1 and 19 are not visited
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(m_timeline->currentFrame(), 191);
    QCOMPARE(frames.count(), 1);
    m_timeline->setCurrentFrame(12);
    QCOMPARE(box->value(), 12);
}

void TestTimeline::thePlayRangeIsShadedOutside()
{
    QSignalSpy ranges(m_timeline, &Timeline::playRangeChanged);
    m_timeline->setCurrentFrame(100);
    m_timeline->setInAtCurrent();
    m_timeline->setCurrentFrame(150);
    m_timeline->setOutAtCurrent();
    QCOMPARE(m_timeline->inFrame(), 100);
    QCOMPARE(m_timeline->outFrame(), 150);
    QCOMPARE(ranges.last().at(0).toInt(), 100);
    QCOMPARE(ranges.last().at(1).toInt(), 150);
    const QImage image = m_timeline->grab().toImage();
    const int y = m_timeline->height() - 3; // empty space below the lanes
    const QColor outside = image.pixelColor(int(m_timeline->frameToX(50)), y);
    const QColor inside = image.pixelColor(int(m_timeline->frameToX(120)), y);
    QVERIFY2(outside.lightness() < inside.lightness(),
             qPrintable(QStringLiteral("%1 vs %2").arg(outside.name(), inside.name())));
    m_timeline->clearPlayRange();
    QCOMPARE(m_timeline->inFrame(), -1);
}

QTEST_MAIN(TestTimeline)
#include "test_timeline.moc"
