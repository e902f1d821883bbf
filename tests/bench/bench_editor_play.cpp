// Case "editor_play" (issue 14, editor at scale): the "A million particles" template played in the
// real editor parts (PlaybackController + SimulationWorker on its thread, the Viewport on the UI
// thread). Prints the frames/s of new particle state delivered at 4 substeps (in real time, the
// viewport painting and hidden, and with Play Every Frame), the viewport's CPU
// time per new frame (upload into GL: median, p95; and the whole paint), the UI thread's event
// latency while playing (events posted from another thread every 5 ms: median, p95, max), and the
// checkpoint memory against its budget. Figures only, never pass/fail.
//
// The viewport needs a GL 3.3 context: run under Xvfb with Mesa, e.g.
//   xvfb-run -a -s "-screen 0 1280x800x24" env QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
//       build/bin/keyswarm_bench editor_play
// Without a display it uses the offscreen platform and reports the viewport as unavailable.

#include "bench_registry.h"

#include "document/scene_builder.h"
#include "document/templates.h"
#include "instance_stream.h"
#include "playback_controller.h"
#include "render/particle_view.h"
#include "sim/world.h"
#include "sprite_frame_pool.h"
#include "viewport.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLVertexArrayObject>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <thread>
#include <vector>

namespace {

using namespace ks;

double nowMs()
{
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// Median, 95th percentile and maximum of a sample (0 for an empty one).
struct Spread
{
    double median = 0.0;
    double p95 = 0.0;
    double max = 0.0;
};

Spread spreadOf(std::vector<double> v)
{
    if (v.empty())
        return {};
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))]; };
    return {at(0.5), at(0.95), v.back()};
}

/// Runs the event loop until `done()` or `timeoutMs`, sleeping while nothing happens (a busy loop
/// would take a core from the simulation).
bool waitUntil(const std::function<bool()>& done, int timeoutMs)
{
    QTimer wake;
    wake.start(2);
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents);
    }
    return true;
}

/// The UI thread's event latency: another thread posts a timestamped event every 5 ms; the delay
/// from posting to delivery is how long a click or a key press would wait.
class LatencyProbe : public QObject
{
public:
    static inline const QEvent::Type kType = static_cast<QEvent::Type>(QEvent::registerEventType());

    struct Posted : QEvent
    {
        explicit Posted(double at) : QEvent(kType), postedMs(at) {}
        double postedMs = 0.0;
    };

    void start()
    {
        m_delays.clear();
        m_running = true;
        m_poster = std::thread([this] {
            while (m_running) {
                QCoreApplication::postEvent(this, new Posted(nowMs()));
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        });
    }
    void stop()
    {
        m_running = false;
        if (m_poster.joinable())
            m_poster.join();
        QCoreApplication::sendPostedEvents(this, kType);
    }
    const std::vector<double>& delays() const { return m_delays; }

protected:
    bool event(QEvent* e) override
    {
        if (e->type() != kType)
            return QObject::event(e);
        m_delays.push_back(nowMs() - static_cast<Posted*>(e)->postedMs);
        return true;
    }

private:
    std::atomic<bool> m_running{false};
    std::thread m_poster;
    std::vector<double> m_delays;
};

/// The CPU cost of getting one frame into GL, in the viewport's context, over `repetitions`
/// frames after three to warm up (every region touched once): the instance stream's write (what
/// the viewport does per new frame) and, for comparison, the earlier path: glBufferData of the
/// whole frame into one buffer.
struct UploadFigures
{
    Spread stream;
    Spread bufferData;
};

UploadFigures uploadFigures(ui::Viewport& viewport, const ui::SpriteFrame& frame, int repetitions)
{
    viewport.makeCurrent();
    QOpenGLExtraFunctions* gl = viewport.context()->extraFunctions();
    const auto timed = [](std::vector<double>& into, const std::function<void()>& body) {
        QElapsedTimer t;
        t.start();
        body();
        into.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    };
    const int warm = 3;
    UploadFigures out;
    {
        QOpenGLVertexArrayObject vao;
        vao.create();
        vao.bind();
        ui::InstanceStream stream(viewport.context());
        std::vector<double> ms;
        for (int r = 0; r < warm + repetitions; ++r) {
            timed(ms, [&] {
                if (ui::SpriteInstance* to = stream.begin(frame.sprites.size()))
                    std::copy(frame.sprites.begin(), frame.sprites.end(), to);
                stream.commit(1);
            });
            stream.drawn();
        }
        ms.erase(ms.begin(), ms.begin() + warm);
        out.stream = spreadOf(ms);
        vao.release();
    }
    GLuint buffer = 0;
    gl->glGenBuffers(1, &buffer);
    gl->glBindBuffer(GL_ARRAY_BUFFER, buffer);
    std::vector<double> ms;
    const auto bytes = static_cast<GLsizeiptr>(frame.sprites.size() * sizeof(ui::SpriteInstance));
    for (int r = 0; r < warm + repetitions; ++r)
        timed(ms, [&] { gl->glBufferData(GL_ARRAY_BUFFER, bytes, frame.sprites.data(), GL_STREAM_DRAW); });
    ms.erase(ms.begin(), ms.begin() + warm);
    out.bufferData = spreadOf(ms);
    gl->glDeleteBuffers(1, &buffer);
    viewport.doneCurrent();
    return out;
}

int runEditorPlayBench(const bench::BenchOptions& opts)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "keyswarm_bench";
    static char* argv[] = {name, nullptr};
    QApplication app(argc, argv);
    const double loadBefore = bench::loadAverage();

    doc::TemplateOptions options;
    options.particles = opts.quick ? 100'000 : doc::kMillionParticles;
    const doc::Scene scene = doc::millionParticles(options);
    const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
    const int frames = static_cast<int>(scene.settings.durationFrames);
    constexpr qint64 kBudget = qint64(512) << 20; // the editor's default
    std::printf("scene: %llu particles, %d frames at %d fps, %d substeps, threads %d, load average %.2f\n",
                static_cast<unsigned long long>(options.particles), frames, def.grid.fps, def.grid.substeps,
                opts.threads, loadBefore);

    // The worker's frame build (SoA -> sprite records) on one thread: fresh storage vs a pooled frame.
    {
        sim::World world(def, {opts.threads});
        world.advanceTo(def.grid.frameToStep(1));
        const render::ParticleView view = render::ParticleView::fromBuffer(world.particles());
        ui::SpriteFramePool pool;
        const bench::Timing fresh = bench::medianTiming(opts.repetitions, [&] {
            const auto f = ui::SpriteFrame::fromView(view, 1, false);
        });
        const bench::Timing pooled =
            bench::medianTiming(opts.repetitions, [&] { pool.acquire()->fill(view, 1, false); });
        std::printf("frame build on the worker: %.2f ms into fresh storage, %.2f ms into a pooled frame\n",
                    fresh.wall * 1e3, pooled.wall * 1e3);
    }

    ui::PlaybackController playback;
    playback.setThreads(opts.threads);
    playback.setCacheConfig(5, kBudget);
    playback.setFrameCount(frames);
    ui::Viewport viewport;
    viewport.resize(960, 540);
    QObject::connect(&playback, &ui::PlaybackController::frameShown, &viewport, &ui::Viewport::setFrame);
    // Without GL the main window shows no viewport (and Qt cannot flush a GL widget): hidden here too.
    const bool canShow = ui::Viewport::openGl33Available();
    if (canShow)
        viewport.show();
    const double w = scene.settings.viewHeight * scene.settings.width / scene.settings.height;
    viewport.fitTo(QRectF(scene.settings.viewCenterX - w / 2, scene.settings.viewCenterY - scene.settings.viewHeight / 2,
                          w, scene.settings.viewHeight));
    waitUntil([&] { return !canShow || viewport.isValid() || !viewport.unavailableReason().isEmpty(); }, 5000);

    const auto shows = [&](int frame) {
        return [&playback, frame] { return playback.shownFrame() && playback.shownFrame()->frame == frame; };
    };
    QElapsedTimer cold;
    cold.start();
    playback.setScene(def);
    if (!waitUntil(shows(0), 600000)) {
        std::fprintf(stderr, "editor_play: the first frame never arrived\n");
        return 1;
    }
    const double firstFrameS = cold.elapsed() / 1e3;
    // Through the keyframe's activation (sampling and assigning a million targets, once).
    const int warm = std::min(frames - 1, 20);
    cold.restart();
    playback.seek(warm);
    waitUntil(shows(warm), 600000);
    const double warmS = cold.elapsed() / 1e3;
    std::printf("first frame %.2f s; frame %d (through the keyframe's activation) %.2f s more\n", firstFrameS, warm,
                warmS);
    const bool gl = canShow && viewport.unavailableReason().isEmpty() && viewport.context();
    std::printf("viewport: %s\n", gl ? qPrintable(viewport.instanceStreamMode() + QStringLiteral(", GL ") +
                                                  QString::number(viewport.context()->format().majorVersion()) +
                                                  QLatin1Char('.') +
                                                  QString::number(viewport.context()->format().minorVersion()))
                                     : "unavailable (no GL 3.3 context)");

    // Play in real time: count the new frames the viewport receives, time its uploads and paints.
    // Once painted, once with the viewport hidden: with software GL (llvmpipe) the paint is the
    // GPU's work done on this machine's two cores, on the UI thread; hidden shows the editor's own.
    std::vector<double> uploadMs, paintMs, drawn;
    ui::SpriteFramePtr lastPainted;
    QObject::connect(&viewport, &QOpenGLWidget::frameSwapped, &viewport, [&] {
        if (viewport.frame() && viewport.frame() != lastPainted) {
            lastPainted = viewport.frame();
            uploadMs.push_back(viewport.lastUploadMs());
            paintMs.push_back(viewport.lastPaintMs());
            drawn.push_back(static_cast<double>(viewport.drawnSprites()));
        }
    });
    int delivered = 0;
    int outOfOrder = 0;
    int previous = -1;
    QObject::connect(&playback, &ui::PlaybackController::frameShown, &viewport,
                     [&](const ui::SpriteFramePtr& f) {
                         if (!f || f->frame == previous)
                             return;
                         // In order: ahead of the last one, or back to the start of the loop.
                         if (f->frame < previous && f->frame != playback.playStart())
                             ++outOfOrder;
                         previous = static_cast<int>(f->frame);
                         ++delivered;
                     });
    const double playSeconds = opts.quick ? 4.0 : 12.0;
    struct Played
    {
        double fps = 0.0;
        int dropped = 0;
        Spread latency;
        std::size_t probes = 0;
    };
    const auto play = [&] {
        LatencyProbe probe;
        playback.seek(0);
        waitUntil(shows(0), 600000);
        delivered = 0;
        previous = 0;
        probe.start();
        playback.play();
        const double start = nowMs();
        waitUntil([&] { return nowMs() - start >= playSeconds * 1e3; }, static_cast<int>(playSeconds * 1e3) + 1000);
        const double playedS = (nowMs() - start) / 1e3;
        playback.pause();
        probe.stop();
        return Played{delivered / playedS, playback.droppedFrames(), spreadOf(probe.delays()), probe.delays().size()};
    };
    const Played painted = play();
    const Spread upload = spreadOf(uploadMs);
    const Spread paint = spreadOf(paintMs);
    const Spread drawnSprites = spreadOf(drawn);
    viewport.hide();
    const Played hidden = play();

    // As fast as the worker goes: each frame asked for when the previous one arrives (paused, so
    // nothing is prepared ahead: the round trip through the UI thread is in the figure).
    const int from = 0;
    playback.seek(from);
    waitUntil(shows(from), 600000);
    const int burst = std::min(frames - 1 - from, opts.quick ? 20 : 40);
    const double burstStart = nowMs();
    for (int f = from + 1; f <= from + burst; ++f) {
        playback.seek(f);
        waitUntil(shows(f), 600000);
    }
    const double sequentialFps = burst / ((nowMs() - burstStart) / 1e3);
    if (canShow)
        viewport.show();
    waitUntil([&] { return !canShow || viewport.isValid() || !viewport.unavailableReason().isEmpty(); }, 5000);

    // Play Every Frame (Sync::EveryFrame), viewport painting: each frame the simulation computes
    // is shown, slower than real time when it cannot keep up, instead of chasing the clock.
    playback.setSync(ui::PlaybackController::Sync::EveryFrame);
    const Played everyFrame = play();
    playback.setSync(ui::PlaybackController::Sync::RealTime);

    UploadFigures steady;
    if (gl && playback.shownFrame())
        steady = uploadFigures(viewport, *playback.shownFrame(), std::max(opts.repetitions, 10));
    const ui::CacheStats cache = playback.cacheStats();

    std::printf("played %.0f s at %d fps, viewport painting: %.1f new frames/s delivered (%d dropped, %d out of "
                "order); UI event latency %.2f ms median, %.1f p95, %.1f max (%zu probes)\n",
                playSeconds, def.grid.fps, painted.fps, painted.dropped, outOfOrder, painted.latency.median,
                painted.latency.p95, painted.latency.max, painted.probes);
    std::printf("played %.0f s at %d fps, viewport hidden: %.1f new frames/s delivered (%d dropped); UI event "
                "latency %.2f ms median, %.1f p95, %.1f max (%zu probes)\n",
                playSeconds, def.grid.fps, hidden.fps, hidden.dropped, hidden.latency.median, hidden.latency.p95,
                hidden.latency.max, hidden.probes);
    std::printf("one frame after another, paused, hidden: %.1f frames/s\n", sequentialFps);
    std::printf("played %.0f s with Play Every Frame, viewport painting: %.1f new frames/s delivered; UI event "
                "latency %.2f ms median, %.1f p95, %.1f max (%zu probes)\n",
                playSeconds, everyFrame.fps, everyFrame.latency.median, everyFrame.latency.p95,
                everyFrame.latency.max, everyFrame.probes);
    std::printf("viewport per new frame while playing: upload %.2f ms median, %.2f p95; paint %.1f ms median, "
                "%.1f p95, %zu frames painted; %.0f sprites drawn (median; the automatic display limit)\n",
                upload.median, upload.p95, paint.median, paint.p95, paintMs.size(), drawnSprites.median);
    std::printf("upload of one frame, steady state: instance stream %.2f ms median, %.2f p95; glBufferData of the "
                "frame %.2f ms median, %.2f p95\n",
                steady.stream.median, steady.stream.p95, steady.bufferData.median, steady.bufferData.p95);
    std::printf("checkpoints: %d, %.1f MiB of %.0f MiB budget, every %d frames\n", static_cast<int>(cache.frames.size()),
                cache.bytes / 1048576.0, cache.budget / 1048576.0, cache.interval);
    std::printf("{\"bench\":\"editor_play\",\"n\":%llu,\"threads\":%d,\"scene_fps\":%d,\"substeps\":%d,"
                "\"delivered_fps\":%.2f,\"dropped_frames\":%d,\"out_of_order\":%d,"
                "\"ui_latency_ms_median\":%.3f,\"ui_latency_ms_p95\":%.3f,\"ui_latency_ms_max\":%.2f,"
                "\"delivered_fps_hidden\":%.2f,\"ui_latency_ms_median_hidden\":%.3f,"
                "\"ui_latency_ms_p95_hidden\":%.3f,\"ui_latency_ms_max_hidden\":%.2f,\"sequential_fps\":%.2f,"
                "\"delivered_fps_every_frame\":%.2f,\"ui_latency_ms_p95_every_frame\":%.3f,"
                "\"viewport\":\"%s\",\"upload_ms_median\":%.3f,\"upload_ms_p95\":%.3f,"
                "\"stream_upload_ms_median\":%.3f,\"stream_upload_ms_p95\":%.3f,"
                "\"buffer_data_upload_ms_median\":%.3f,\"paint_ms_median\":%.2f,\"paint_ms_p95\":%.2f,"
                "\"drawn_sprites_median\":%.0f,"
                "\"checkpoints\":%d,\"checkpoint_bytes\":%lld,\"checkpoint_budget\":%lld,\"checkpoint_interval\":%d,"
                "\"first_frame_s\":%.2f,\"load_average_before\":%.2f,\"load_average_after\":%.2f}\n",
                static_cast<unsigned long long>(options.particles), opts.threads, def.grid.fps, def.grid.substeps,
                painted.fps, painted.dropped, outOfOrder, painted.latency.median, painted.latency.p95,
                painted.latency.max, hidden.fps, hidden.latency.median, hidden.latency.p95, hidden.latency.max,
                sequentialFps, everyFrame.fps, everyFrame.latency.p95, gl ? qPrintable(viewport.instanceStreamMode()) : "unavailable", upload.median,
                upload.p95, steady.stream.median, steady.stream.p95, steady.bufferData.median, paint.median, paint.p95, drawnSprites.median,
                static_cast<int>(cache.frames.size()),
                static_cast<long long>(cache.bytes), static_cast<long long>(cache.budget), cache.interval, firstFrameS,
                loadBefore, bench::loadAverage());
    return 0;
}

} // namespace

KEYSWARM_BENCH(editor_play, "the 1M template playing in the editor: fps, viewport upload, UI latency",
               runEditorPlayBench);
