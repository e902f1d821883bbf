// Playback and scrubbing: the simulation runs on its own thread, scrubbing restores the nearest
// checkpoint, the frame shown equals a straight simulation, and an edit keeps earlier checkpoints
// and finds the targets it left alone in the worker's target cache.
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "geometry/extrusion.h"
#include "playback_controller.h"
#include "sim/target_cache.h"
#include "sim/world.h"
#include "ui_scenes.h"

#include <QElapsedTimer>
#include <QtTest>
#include <algorithm>

using namespace ks;

namespace {

bool waitForFrame(ui::PlaybackController& c, int frame, int timeoutMs = 60000)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (c.shownFrame() && c.shownFrame()->frame == frame)
            return true;
        QTest::qWait(1);
    }
    return false;
}

/// The frame a fresh world shows after simulating straight to `frame`.
std::vector<ui::SpriteInstance> straight(const sim::SceneDef& def, int frame)
{
    sim::World world(def);
    world.advanceTo(def.grid.frameToStep(frame));
    const sim::ParticleBuffer& p = world.particles();
    std::vector<ui::SpriteInstance> out;
    for (std::size_t i = 0; i < p.size(); ++i)
        out.push_back({p.x()[i], p.y()[i], p.z()[i], p.sizes[i], p.r()[i], p.g()[i], p.b()[i], p.a()[i]});
    return out;
}

bool sameSprites(const std::vector<ui::SpriteInstance>& a, const std::vector<ui::SpriteInstance>& b)
{
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](const auto& l, const auto& r) {
               return l.x == r.x && l.y == r.y && l.z == r.z && l.radius == r.radius && l.r == r.r && l.g == r.g &&
                      l.b == r.b && l.a == r.a;
           });
}

} // namespace

class TestPlayback : public QObject
{
    Q_OBJECT

private slots:
    void scrubbingShowsTheStraightSimulation();
    void anEditKeepsCheckpointsBeforeItsFirstEffect();
    void anEditKeepsThePlausibilityPathsChosenBeforeIt();
    void aColourEditFindsTheMeshTargetInTheCache();
    void playAdvancesAndLoops();
    void playbackKeepsRealTimeByDroppingFrames();
    void playEveryFrameShowsEachFrameSlowerThanRealTime();
    void aBadSceneIsRejectedAndTheOldOneStays();
    void scrubLatencyAfterOnePlayThrough();
    void scrubLatencyOnTheHowdyExample();
};

void TestPlayback::scrubbingShowsTheStraightSimulation()
{
    const sim::SceneDef def = testing::howdyLikeScene(2000);
    ui::PlaybackController c;
    c.setFrameCount(60);
    c.setCacheConfig(5, qint64(256) << 20);
    c.setScene(def);
    QVERIFY(waitForFrame(c, 0));
    c.seek(47);
    QVERIFY(waitForFrame(c, 47));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, 47)));
    // Backwards: restored from the checkpoint at 10, then two frames simulated.
    c.seek(12);
    QVERIFY(waitForFrame(c, 12));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, 12)));
    QTRY_VERIFY(c.cacheStats().frames.contains(45));
    QVERIFY(c.cacheStats().bytes > 0);
    QCOMPARE(c.cacheStats().interval, 5);
}

void TestPlayback::anEditKeepsCheckpointsBeforeItsFirstEffect()
{
    sim::SceneDef def = testing::howdyLikeScene(1000);
    ui::PlaybackController c;
    c.setFrameCount(80);
    c.setCacheConfig(5, qint64(256) << 20);
    c.setScene(def);
    c.seek(70);
    QVERIFY(waitForFrame(c, 70));
    QTRY_VERIFY(c.cacheStats().frames.contains(70));

    // Park the playhead before the edit so the worker has no reason to re-simulate past it.
    c.seek(20);
    QVERIFY(waitForFrame(c, 20));

    // Move the keyframe's activation from frame 30 to frame 40: frames before 30 are untouched.
    sim::SceneDef edited = def;
    edited.keyframes[0].activation = 40 * 4;
    c.setScene(edited, std::min(def.keyframes[0].activation, edited.keyframes[0].activation));
    QTRY_VERIFY(!c.cacheStats().frames.contains(30));
    QVERIFY(waitForFrame(c, 20));
    const QVector<int> kept = c.cacheStats().frames;
    QVERIFY(kept.contains(25));
    QVERIFY(!kept.contains(35));
    c.seek(55);
    QVERIFY(waitForFrame(c, 55));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(edited, 55)));
    QVERIFY(!sameSprites(c.shownFrame()->sprites, straight(def, 55)));
}

void TestPlayback::aColourEditFindsTheMeshTargetInTheCache()
{
    // The cold jump after an edit that leaves the target alone: the worker's new World simulates
    // through the activation again and finds the extruded target's samples and assignment in the
    // worker's target cache; the frame is still the straight simulation's.
    sim::SceneDef def = testing::howdyLikeScene(1500);
    sim::TargetDef& t = def.keyframes[0].target;
    t.kind = sim::TargetKind::Mesh;
    t.points.clear();
    t.mesh = geometry::extrude(testing::rectangleShape(1.0, 0.5, 5.0, 3.5), 0.5);
    t.assignment = geometry::AssignmentMethod::LeastTravel;
    ui::PlaybackController c;
    c.setFrameCount(60);
    c.setCacheConfig(5, qint64(256) << 20);
    c.setScene(def);
    c.seek(45);
    QVERIFY(waitForFrame(c, 45));
    c.seek(20);
    QVERIFY(waitForFrame(c, 20));
    const sim::TargetCache::Stats before = c.targetCache()->stats();
    QCOMPARE(before.meshSampleMisses, std::size_t{1});
    QCOMPARE(before.assign3dMisses, std::size_t{1});

    sim::SceneDef edited = def;
    edited.sources[0].color = {0.2, 0.4, 0.9, 0.5};
    c.setScene(edited, 0);
    c.seek(45);
    QVERIFY(waitForFrame(c, 45));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(edited, 45)));
    const sim::TargetCache::Stats after = c.targetCache()->stats();
    QCOMPARE(after.meshSampleMisses, std::size_t{1});
    QCOMPARE(after.assign3dMisses, std::size_t{1});
    QCOMPARE(after.meshSampleHits, std::size_t{1});
    QCOMPARE(after.assign3dHits, std::size_t{1});
}

void TestPlayback::anEditKeepsThePlausibilityPathsChosenBeforeIt()
{
    // Checkpoints taken mid-travel carry plausibility's chosen paths and its figures, and an edit
    // also drops the checkpoints whose look-ahead saw the edited steps: the frame and the
    // diagnostics shown after the edit equal a straight run of the edited scene.
    sim::SceneDef def = testing::howdyLikeScene(600);
    def.keyframes[0].plausibility.enabled = true;
    def.keyframes[0].plausibility.window = 40; // longer than the 20 steps between checkpoints
    def.keyframes[0].plausibility.cadence = 7;
    ui::PlaybackController c;
    c.setFrameCount(80);
    c.setCacheConfig(5, qint64(256) << 20);
    c.setScene(def);
    c.seek(70);
    QVERIFY(waitForFrame(c, 70));
    QTRY_VERIFY(c.cacheStats().frames.contains(70));
    c.seek(20);
    QVERIFY(waitForFrame(c, 20));

    // A wind from frame 50 on (step 200), inside the keyframe's travel (frames 30..150).
    sim::SceneDef edited = def;
    sim::ForceDef wind;
    wind.id = 99;
    wind.kind = sim::ForceKind::Wind;
    wind.strength = 0.8;
    wind.direction = {1.0, 0.0, 0.0};
    wind.windowStart = 50 * 4;
    edited.forces.push_back(wind);
    c.setScene(edited, 50 * 4);
    QTRY_VERIFY(!c.cacheStats().frames.contains(50));
    QVERIFY(waitForFrame(c, 20));
    // Evaluations after step 200 - 40 looked at windy steps: the checkpoint at frame 45 (step 180)
    // holds such choices and goes (so does step 160 itself, the cache's rule); frame 35 stays.
    QVERIFY(!c.cacheStats().frames.contains(45));
    QVERIFY(c.cacheStats().frames.contains(35));
    c.seek(60);
    QVERIFY(waitForFrame(c, 60));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(edited, 60)));

    sim::World world(edited);
    world.advanceTo(edited.grid.frameToStep(60));
    const sim::KeyframeDiagnostics* want = world.keyframeDiagnostics(1);
    QVERIFY(want && want->evaluations > 0);
    const auto& shown = c.shownFrame()->diagnostics;
    const auto got = std::find_if(shown.begin(), shown.end(), [](const auto& d) { return d.keyframeId == 1; });
    QVERIFY(got != shown.end());
    QCOMPARE(got->evaluations, want->evaluations);
    QCOMPARE(got->replacements, want->replacements);
    QCOMPARE(got->velocitySamples, want->velocitySamples);
    QCOMPARE(got->velocityChangeP99, want->velocityChangeP99);
}

void TestPlayback::playAdvancesAndLoops()
{
    ui::PlaybackController c;
    c.setFrameCount(6);
    c.setScene(testing::howdyLikeScene(200));
    QVERIFY(waitForFrame(c, 0));
    QSignalSpy frames(&c, &ui::PlaybackController::currentFrameChanged);
    c.setLoop(true);
    c.play();
    QVERIFY(c.isPlaying());
    // Six frames and back to 0: the playhead wrapped.
    QTRY_VERIFY_WITH_TIMEOUT(std::any_of(frames.begin(), frames.end(),
                                         [](const QList<QVariant>& a) { return a.at(0).toInt() == 0; }),
                             20000);
    c.pause();
    QVERIFY(!c.isPlaying());
    c.setLoop(false);
    c.seek(4);
    c.play();
    QTRY_VERIFY_WITH_TIMEOUT(!c.isPlaying(), 20000);
    QCOMPARE(c.currentFrame(), 5);
}

void TestPlayback::playbackKeepsRealTimeByDroppingFrames()
{
    ui::PlaybackController c;
    c.setFrameCount(120);
    c.setScene(testing::howdyLikeScene(200));
    QVERIFY(waitForFrame(c, 0));
    // A clock the test moves: a slow frame is a jump of the clock, not a slow machine.
    qint64 now = 0;
    c.setClock([&now] { return now; });
    c.play();
    QVERIFY(c.keepingUp());
    now = 1000; // a whole second went by while frame 0 was shown
    const int due = c.fps();
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == due, 20000);
    QVERIFY(waitForFrame(c, due));
    QCOMPARE(c.droppedFrames(), due - 1); // the frames in between were dropped, not played late
    QTRY_VERIFY_WITH_TIMEOUT(!c.keepingUp(), 20000);
    const auto framesOfTime = [&c](int frames) { return (frames * 1000 + c.fps() - 1) / c.fps(); };

    // A scrub while playing: the beat starts when that frame is on screen, however long it took.
    c.seek(60);
    now += 2000; // the frame took two seconds to come
    QVERIFY(waitForFrame(c, 60));
    now += framesOfTime(3);
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 63, 20000);

    // The play range: outside it, playing jumps in; past its end, it wraps and keeps the beat.
    c.setPlayRange(10, 20);
    QCOMPARE(c.currentFrame(), 10);
    QVERIFY(waitForFrame(c, 10));
    now += framesOfTime(5);
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 15, 20000);
    QVERIFY(waitForFrame(c, 15));
    now += framesOfTime(10); // 25 is due: four past the out point is 14
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 14, 20000);
    c.pause();
    QVERIFY(!c.isPlaying());
    QVERIFY(c.keepingUp()); // paused: nothing to keep up with
}

void TestPlayback::playEveryFrameShowsEachFrameSlowerThanRealTime()
{
    ui::PlaybackController c;
    c.setFrameCount(120);
    c.setScene(testing::howdyLikeScene(200));
    QVERIFY(waitForFrame(c, 0));
    qint64 now = 0;
    c.setClock([&now] { return now; });
    c.setSync(ui::PlaybackController::Sync::EveryFrame);
    QCOMPARE(c.sync(), ui::PlaybackController::Sync::EveryFrame);
    c.play();
    const auto framesOfTime = [&c](int frames) { return (frames * 1000 + c.fps() - 1) / c.fps(); };
    now = 1000; // a whole second went by while frame 0 was shown: the next frame all the same
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 1, 20000);
    QVERIFY(waitForFrame(c, 1));
    QCOMPARE(c.droppedFrames(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(!c.keepingUp(), 20000);
    // The beat started again from frame 1: one frame of time, one frame on, not a rush.
    now += framesOfTime(1);
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 2, 20000);
    QVERIFY(waitForFrame(c, 2));
    QTest::qWait(100);
    QCOMPARE(c.currentFrame(), 2); // never faster than the fps: frame 3 is not due yet
    now += framesOfTime(1);
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 3, 20000);
    QCOMPARE(c.droppedFrames(), 0);
    // Back to real time: the clock decides again.
    c.setSync(ui::PlaybackController::Sync::RealTime);
    QVERIFY(waitForFrame(c, 3));
    now += framesOfTime(10);
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() == 13, 20000);
    QVERIFY(c.droppedFrames() > 0);
    c.pause();
}

void TestPlayback::aBadSceneIsRejectedAndTheOldOneStays()
{
    ui::PlaybackController c;
    c.setFrameCount(10);
    const sim::SceneDef good = testing::howdyLikeScene(100);
    c.setScene(good);
    QVERIFY(waitForFrame(c, 0));
    QSignalSpy rejected(&c, &ui::PlaybackController::sceneRejected);
    sim::SceneDef bad = good;
    bad.keyframes[0].arrival = bad.keyframes[0].activation; // arrival must be after activation
    c.setScene(bad, 0);
    QTRY_COMPARE(rejected.count(), 1);
    QVERIFY(rejected.first().at(0).toString().contains(QStringLiteral("keyframes[0]")));
    c.seek(7);
    QVERIFY(waitForFrame(c, 7));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(good, 7)));
}

void TestPlayback::scrubLatencyAfterOnePlayThrough()
{
    // The figure: default-sized scene (12,000 particles), one play-through, then random
    // scrubs. Logged, not asserted: timing depends on the machine (see ui/README.md).
    const sim::SceneDef def = testing::howdyLikeScene(12000);
    const int frames = 240;
    ui::PlaybackController c;
    c.setThreads(2);
    c.setFrameCount(frames);
    c.setCacheConfig(5, qint64(512) << 20);
    c.setScene(def);
    QElapsedTimer playTime;
    playTime.start();
    for (int f = 0; f < frames; ++f) {
        c.seek(f);
        QVERIFY(waitForFrame(c, f));
    }
    const double playMs = static_cast<double>(playTime.elapsed());
    std::vector<double> latencies;
    for (int i = 0; i < 60; ++i) {
        const int f = static_cast<int>(sim::uniform(3, i, sim::RandomPurpose::Emission, 0) * frames);
        QElapsedTimer t;
        t.start();
        c.seek(f);
        QVERIFY(waitForFrame(c, f));
        latencies.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    std::sort(latencies.begin(), latencies.end());
    qInfo("scrub latency, 12000 particles, K=5, %d checkpoints (%.1f MiB): median %.1f ms, p90 %.1f ms, max "
          "%.1f ms; play-through %.0f ms for %d frames",
          static_cast<int>(c.cacheStats().frames.size()), c.cacheStats().bytes / 1048576.0,
          latencies[latencies.size() / 2], latencies[latencies.size() * 9 / 10], latencies.back(), playMs,
          frames);
    QCOMPARE(static_cast<int>(c.cacheStats().frames.size()), frames / 5);
}

void TestPlayback::scrubLatencyOnTheHowdyExample()
{
    // The figure on the real default scene: resources/examples/howdy.keyswarm as the editor
    // opens it, one play-through, then 60 random scrubs. Logged, not asserted (machine-dependent).
    const QString path =
        qEnvironmentVariable("KEYSWARM_SOURCE_DIR") + QStringLiteral("/resources/examples/howdy.keyswarm");
    const doc::Scene scene = doc::SceneReader::readFile(path);
    const sim::SceneDef def = doc::toSceneDef(scene, QFileInfo(path).absoluteDir());
    const int frames = static_cast<int>(scene.settings.durationFrames);
    ui::PlaybackController c;
    c.setThreads(2);
    c.setFrameCount(frames);
    c.setCacheConfig(5, qint64(512) << 20);
    QElapsedTimer cold;
    cold.start();
    c.setScene(def);
    QVERIFY(waitForFrame(c, 0, 120000));
    const double firstFrameMs = static_cast<double>(cold.elapsed());
    QElapsedTimer playTime;
    playTime.start();
    for (int f = 0; f < frames; ++f) {
        c.seek(f);
        QVERIFY(waitForFrame(c, f, 120000));
    }
    const double playMs = static_cast<double>(playTime.elapsed());
    std::vector<double> latencies;
    for (int i = 0; i < 60; ++i) {
        const int f = static_cast<int>(sim::uniform(5, i, sim::RandomPurpose::Emission, 0) * frames);
        QElapsedTimer t;
        t.start();
        c.seek(f);
        QVERIFY(waitForFrame(c, f));
        latencies.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    std::sort(latencies.begin(), latencies.end());
    const std::size_t particles = c.shownFrame() ? c.shownFrame()->sprites.size() : 0;
    qInfo("howdy.keyswarm scrub latency, %zu particles, K=5, %d checkpoints (%.1f MiB): median %.1f ms, "
          "p90 %.1f ms, max %.1f ms; first frame %.0f ms, play-through %.0f ms for %d frames",
          particles, static_cast<int>(c.cacheStats().frames.size()), c.cacheStats().bytes / 1048576.0,
          latencies[latencies.size() / 2], latencies[latencies.size() * 9 / 10], latencies.back(),
          firstFrameMs, playMs, frames);
    QVERIFY(particles > 0);
}

QTEST_MAIN(TestPlayback)
#include "test_playback.moc"
