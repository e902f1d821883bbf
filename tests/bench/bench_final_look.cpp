// Case "final_look" (issue 24): what the editor's final-look preview costs per frame on this
// machine, for the howdy example (12,000 particles, volumetric with one light and 8-sample motion
// blur) at frames 120 (gathering, fast) and 160 (formed): the full look at a large viewport's
// export frame (960x540) and the reduced look the playing viewport draws (FramePreview::
// reducedLook: 480x270, a quarter of the attenuation map's side), through render::LookRenderer
// as the preview and the export call it. Playback keeps up with 30 fps when the reduced frame
// takes under 33 ms; otherwise the playing preview skips frames (it never holds playback back).
// Then the stop (render::RenderStop) of the full look at 1920x1080, frame 160: how many stop points
// a render passes and the longest wall time from the start, between two points or to the end:
// how long a superseded render (the playhead or the look moved on) can go on after its stop.

#include "bench_registry.h"
#include "document/export_request.h"
#include "document/scene_builder.h"
#include "document/scene_reader.h"
#include "frame_preview.h"
#include "render/look_renderer.h"
#include "render/render_stop.h"
#include "sim/world.h"

#include <QDir>
#include <QFileInfo>
#include <QGuiApplication>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stop_token>
#include <vector>

namespace {

using namespace ks;

int runFinalLookBench(const bench::BenchOptions& options)
{
    // The example's text shape needs fonts, so a QGuiApplication.
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "keyswarm_bench";
    static char* argv[] = {name, nullptr};
    QGuiApplication app(argc, argv);
    const QString path = QStringLiteral(KEYSWARM_SOURCE_DIR "/resources/examples/howdy.keyswarm");
    const doc::Scene scene = doc::SceneReader::readFile(path);
    doc::ExportRequest request;
    request.size = options.quick ? QSize(480, 270) : QSize(960, 540);
    request.videoPath = QString();
    request.threads = options.threads;
    const render::ExportDef full = doc::exportDefOf(scene, request);
    const render::ExportDef reduced = ui::FramePreview::reducedLook(full);
    const sim::SceneDef def = doc::toSceneDef(scene, QFileInfo(path).absoluteDir());
    sim::World world(def);
    std::printf("howdy, %d threads (load average %.1f)\n", options.threads, bench::loadAverage());
    QString json;
    for (const std::int64_t frame : {std::int64_t(120), std::int64_t(160)}) {
        world.advanceTo(def.grid.frameToStep(frame));
        const render::ParticleView view = render::ParticleView::fromBuffer(world.particles());
        render::LookRenderer renderer;
        const auto time = [&](const render::ExportDef& look) {
            return bench::medianTiming(options.repetitions, [&] {
                if (renderer.render(look, view, frame, nullptr).isNull())
                    std::abort();
            });
        };
        const bench::Timing f = time(full);
        const bench::Timing r = time(reduced);
        std::printf(
            "frame %lld, %zu particles: full %dx%d (map %d) %.3f s (CPU %.3f s), reduced %dx%d (map %d) "
            "%.3f s (CPU %.3f s) = %.1f previews/s\n",
            static_cast<long long>(frame), view.count, full.camera.width, full.camera.height,
            full.render.attenuationMapSize, f.wall, f.cpu, reduced.camera.width, reduced.camera.height,
            reduced.render.attenuationMapSize, r.wall, r.cpu, 1.0 / r.wall);
        json += QStringLiteral(",\"frame%1_full_s\":%2,\"frame%1_reduced_s\":%3")
                    .arg(frame)
                    .arg(f.wall, 0, 'f', 4)
                    .arg(r.wall, 0, 'f', 4);
    }
    {
        render::ExportDef hd = full;
        hd.camera.width = 1920;
        hd.camera.height = 1080;
        const render::ParticleView view = render::ParticleView::fromBuffer(world.particles());
        render::LookRenderer renderer;
        std::stop_source source;
        std::mutex mutex;
        std::vector<std::chrono::steady_clock::time_point> points;
        const render::RenderStop stop(source.get_token(), [&] {
            const auto now = std::chrono::steady_clock::now();
            std::lock_guard lock(mutex);
            points.push_back(now);
        });
        double longest = 0.0, whole = 1e9;
        std::size_t count = 0;
        for (int rep = 0; rep < std::max(1, options.repetitions); ++rep) {
            points.clear();
            const auto start = std::chrono::steady_clock::now();
            if (renderer.render(hd, view, 160, nullptr, stop).isNull())
                std::abort();
            const auto end = std::chrono::steady_clock::now();
            points.insert(points.begin(), start);
            points.push_back(end);
            double gap = 0.0;
            for (std::size_t k = 1; k < points.size(); ++k)
                gap = std::max(gap, std::chrono::duration<double>(points[k] - points[k - 1]).count());
            longest = rep == 0 ? gap : std::min(longest, gap); // the quietest repetition's
            whole = std::min(whole, std::chrono::duration<double>(end - start).count());
            count = points.size() - 2;
        }
        std::printf("stop, frame 160 full at 1920x1080: %zu stop points in %.3f s, at most %.3f s between two\n",
                    count, whole, longest);
        json += QStringLiteral(",\"stop_points\":%1,\"stop_render_s\":%2,\"stop_longest_gap_s\":%3")
                    .arg(count)
                    .arg(whole, 0, 'f', 4)
                    .arg(longest, 0, 'f', 4);
    }
    std::printf("{\"bench\":\"final_look\",\"width\":%d,\"height\":%d%s}\n", full.camera.width,
                full.camera.height, qPrintable(json));
    return 0;
}

} // namespace

KEYSWARM_BENCH(final_look, "the editor's final-look preview of the howdy example, full and reduced",
               runFinalLookBench);
