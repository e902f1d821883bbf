// The editor at a million particles (issue 14): the "A million particles" template plays through
// the real PlaybackController, SimulationWorker and Viewport on the offscreen platform. Checked:
// frames arrive in order, the viewport always holds the latest one, a frame once published is
// never written again (sprite frames are pooled), and scrubbing loses no frame (the last one asked
// for is shown, equal to a straight simulation, also when it was prepared ahead while playing).
// The figures (frames/s delivered, UI event latency, checkpoint memory) are logged, never asserted.
#include "document/scene_builder.h"
#include "document/templates.h"
#include "playback_controller.h"
#include "sim/world.h"
#include "ui_scenes.h"
#include "viewport.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QtTest>
#include <algorithm>
#include <cstring>

using namespace ks;

namespace {

bool waitForFrame(ui::PlaybackController& c, int frame, int timeoutMs = 300000)
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (c.shownFrame() && c.shownFrame()->frame == frame)
            return true;
        QTest::qWait(2);
    }
    return false;
}

/// The particles a fresh world shows after simulating straight to `frame`, as sprites.
std::vector<ui::SpriteInstance> straight(const sim::SceneDef& def, int frame)
{
    sim::World world(def, {2});
    world.advanceTo(def.grid.frameToStep(frame));
    const sim::ParticleBuffer& p = world.particles();
    std::vector<ui::SpriteInstance> out;
    out.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        out.push_back({p.x()[i], p.y()[i], p.z()[i], p.sizes[i], p.r()[i], p.g()[i], p.b()[i], p.a()[i]});
    return out;
}

bool sameSprites(const std::vector<ui::SpriteInstance>& a, const std::vector<ui::SpriteInstance>& b)
{
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](const auto& l, const auto& r) {
               return l.x == r.x && l.y == r.y && l.z == r.z && l.radius == r.radius && l.r == r.r && l.g == r.g &&
                      l.b == r.b && l.a == r.a;
           });
}

/// An order-sensitive digest of a frame's sprites, to see that a held frame stays as it was.
std::uint64_t digest(const ui::SpriteFrame& f)
{
    std::uint64_t h = 1469598103934665603ull;
    for (const ui::SpriteInstance& s : f.sprites) {
        for (float v : {s.x, s.y, s.z, s.radius, s.r, s.g, s.b, s.a}) {
            std::uint32_t bits = 0;
            std::memcpy(&bits, &v, sizeof bits);
            h = (h ^ bits) * 1099511628211ull;
        }
    }
    return h;
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

} // namespace

class TestEditorScale : public QObject
{
    Q_OBJECT

private slots:
    void aMillionParticlesPlayInOrderAndScrubLosesNoFrame();
    void aFramePreparedAheadEqualsTheStraightSimulation();
};

void TestEditorScale::aMillionParticlesPlayInOrderAndScrubLosesNoFrame()
{
    doc::TemplateOptions options;
    options.particles = doc::kMillionParticles;
    const doc::Scene scene = doc::millionParticles(options);
    const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
    ui::PlaybackController c;
    c.setThreads(2);
    c.setFrameCount(static_cast<int>(scene.settings.durationFrames));
    constexpr qint64 kBudget = qint64(256) << 20;
    c.setCacheConfig(5, kBudget);
    // Not shown: the offscreen platform has no GL, and the main window then shows no viewport
    // either; what it holds is what a shown one would draw.
    ui::Viewport viewport;

    // Every delivery: in order, and the viewport holds exactly the frame just delivered.
    std::vector<int> delivered;
    bool viewportBehind = false;
    connect(&c, &ui::PlaybackController::frameShown, &viewport, [&](const ui::SpriteFramePtr& f) {
        viewport.setFrame(f);
        viewportBehind = viewportBehind || viewport.frame() != c.shownFrame();
        if (f && (delivered.empty() || delivered.back() != f->frame))
            delivered.push_back(static_cast<int>(f->frame));
    });
    QElapsedTimer clock;
    clock.start();
    c.setScene(def);
    QVERIFY(waitForFrame(c, 0));
    QCOMPARE(c.shownFrame()->sprites.size(), std::size_t(doc::kMillionParticles));
    const qint64 firstFrameMs = clock.elapsed();
    const ui::SpriteFramePtr held = c.shownFrame();
    const std::uint64_t heldDigest = digest(*held);

    // Play through the keyframe's activation (frame 12) with a probe on the UI thread's latency.
    std::vector<double> latency;
    QElapsedTimer probeClock;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(5);
    qint64 lastProbe = -1;
    connect(&probe, &QTimer::timeout, this, [&] {
        const qint64 now = probeClock.nsecsElapsed();
        if (lastProbe >= 0)
            latency.push_back(std::max(0.0, (now - lastProbe) / 1e6 - 5.0)); // late by this much
        lastProbe = now;
    });
    delivered.clear();
    clock.restart();
    probeClock.start();
    probe.start();
    c.play();
    const int playUntil = 30;
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() >= playUntil, 300000);
    c.pause();
    probe.stop();
    const double playedS = clock.elapsed() / 1e3;
    QVERIFY(!viewportBehind);
    QVERIFY(delivered.size() >= 2);
    QVERIFY(std::is_sorted(delivered.begin(), delivered.end()));
    QVERIFY(std::adjacent_find(delivered.begin(), delivered.end()) == delivered.end());
    QCOMPARE(digest(*held), heldDigest); // published frames are never reused while held
    const int pausedAt = c.currentFrame();
    QVERIFY(waitForFrame(c, pausedAt));
    QCOMPARE(viewport.frame(), c.shownFrame());

    // Scrub: several seeks before the worker looks; the last one is what shows, and it is the
    // straight simulation (frame 10 lies before the keyframe, so a fresh world reaches it quickly).
    std::vector<int> shownWhileScrubbing;
    connect(&c, &ui::PlaybackController::frameShown, this,
            [&](const ui::SpriteFramePtr& f) { shownWhileScrubbing.push_back(static_cast<int>(f->frame)); });
    const std::vector<int> asked = {25, 3, 17, 10};
    for (int f : asked)
        c.seek(f);
    QVERIFY(waitForFrame(c, 10));
    QCOMPARE(viewport.frame(), c.shownFrame());
    for (int f : shownWhileScrubbing)
        QVERIFY2(std::find(asked.begin(), asked.end(), f) != asked.end(),
                 qPrintable(QStringLiteral("frame %1 was never asked for").arg(f)));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, 10)));

    const ui::CacheStats cache = c.cacheStats();
    QVERIFY(cache.bytes <= cache.budget);
    qInfo("1M particles: first frame %.2f s; played %zu new frames in %.1f s (%.1f frames/s, %d dropped, scene "
          "%d fps, through the keyframe's activation); UI timer lateness %.2f ms median, %.1f p95, %.1f max; "
          "checkpoints %d, %.0f MiB of %.0f MiB, every %d frames",
          firstFrameMs / 1e3, delivered.size(), playedS, delivered.size() / playedS, c.droppedFrames(), c.fps(),
          percentile(latency, 0.5), percentile(latency, 0.95), percentile(latency, 1.0),
          static_cast<int>(cache.frames.size()), cache.bytes / 1048576.0, cache.budget / 1048576.0, cache.interval);
}

void TestEditorScale::aFramePreparedAheadEqualsTheStraightSimulation()
{
    // While playing the worker computes the next frame before it is due; pausing leaves it there,
    // and stepping forward shows it at once. Both must be what a straight run gives.
    const sim::SceneDef def = testing::howdyLikeScene(3000);
    ui::PlaybackController c;
    c.setFrameCount(200);
    c.setCacheConfig(5, qint64(64) << 20);
    c.setScene(def);
    QVERIFY(waitForFrame(c, 0));
    c.play();
    QTRY_VERIFY_WITH_TIMEOUT(c.currentFrame() >= 40, 60000);
    c.pause();
    const int paused = c.currentFrame();
    QVERIFY(waitForFrame(c, paused));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, paused)));
    c.stepForward();
    QVERIFY(waitForFrame(c, paused + 1));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, paused + 1)));
    c.stepBackward();
    QVERIFY(waitForFrame(c, paused));
    QVERIFY(sameSprites(c.shownFrame()->sprites, straight(def, paused)));
}

QTEST_MAIN(TestEditorScale)
#include "test_editor_scale.moc"
