// Case "render_look" (issue 24): the frame's look at 1920x1080 on 1M particles of a formed scene
// (the "A million particles" template at the end of its gather, frame 60): today's additive
// splat against the volumetric look with one key light (attenuation map, two sorts, over
// compositing). Prints seconds per frame (medians) and the process's peak memory.
// Targets on the 2-core machine: additive <= 0.15 s, volumetric <= 0.6 s, peak <= 1.5 GB.

#include "bench_registry.h"

#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/templates.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>

#include <cstdio>

namespace {

using namespace ks;

/// The process's peak resident memory in MB (VmHWM), -1 when unknown.
double peakMegabytes()
{
    QFile file(QStringLiteral("/proc/self/status"));
    if (!file.open(QIODevice::ReadOnly))
        return -1.0;
    for (const QByteArray& line : file.readAll().split('\n'))
        if (line.startsWith("VmHWM:"))
            return line.mid(6).trimmed().split(' ').value(0).toDouble() / 1024.0;
    return -1.0;
}

int runRenderLookBench(const bench::BenchOptions& opts)
{
    doc::TemplateOptions options;
    options.particles = opts.quick ? 100'000 : doc::kMillionParticles;
    doc::Scene scene = doc::millionParticles(options);
    scene.settings.width = 1920;
    scene.settings.height = 1080;
    const sim::SceneDef def = doc::toSceneDef(scene, QDir::current());
    constexpr int kFormedFrame = 60;
    sim::World world(def, {opts.threads});
    world.advanceTo(def.grid.frameToStep(kFormedFrame));
    const render::ParticleView view = render::ParticleView::fromBuffer(world.particles());
    const render::Camera camera = doc::cameraOf(scene.settings);
    const double simPeak = peakMegabytes();
    std::printf("particles %zu at frame %d, %dx%d, %d threads, %s kernels, load average %.2f\n", view.count,
                kFormedFrame, camera.width, camera.height, opts.threads, render::SplatRenderer::kernelName(),
                bench::loadAverage());

    render::RenderSettings additive = doc::renderSettingsOf(scene.settings);
    additive.threads = opts.threads;
    render::RenderSettings volumetric = additive;
    volumetric.shading = render::Shading::Volumetric;
    render::Light key;
    key.direction = {-1.0, -0.6, -0.4};
    key.intensity = 1.5;
    volumetric.lights = {key};
    volumetric.ambient = {0.05f, 0.05f, 0.07f};
    volumetric.absorption = 1.0f;

    const auto timeLook = [&](const render::RenderSettings& look, const char* name) {
        render::SplatRenderer renderer(look);
        QString error;
        if (renderer.render(view, camera, &error).isNull()) { // warm: buffers sized once
            std::printf("%s: %s\n", name, qPrintable(error));
            return -1.0;
        }
        const bench::Timing t = bench::medianTiming(opts.repetitions, [&] { renderer.render(view, camera); });
        std::printf("%-12s %8.3f s per frame  (%.3f s CPU, all threads)\n", name, t.wall, t.cpu);
        return t.wall;
    };
    const double additiveS = timeLook(additive, "additive");
    const double volumetricS = timeLook(volumetric, "volumetric");
    // The motion blur and depth-of-field figures (the other half of issue 24) go beside these.
    const double peak = peakMegabytes();
    std::printf("peak memory %.0f MB (%.0f MB after the simulation, before rendering)\n", peak, simPeak);
    std::printf("targets: additive <= 0.15 s %s, volumetric <= 0.6 s %s, peak <= 1536 MB %s\n",
                additiveS <= 0.15 ? "met" : "NOT met", volumetricS <= 0.6 ? "met" : "NOT met",
                peak <= 1536.0 ? "met" : "NOT met");
    std::printf("{\"bench\":\"render_look\",\"n\":%zu,\"width\":%d,\"height\":%d,\"threads\":%d,"
                "\"additive_s\":%.4f,\"volumetric_s\":%.4f,\"peak_mb\":%.0f,\"load_average\":%.2f}\n",
                view.count, camera.width, camera.height, opts.threads, additiveS, volumetricS, peak,
                bench::loadAverage());
    return additiveS < 0.0 || volumetricS < 0.0 ? 1 : 0;
}

} // namespace

KEYSWARM_BENCH(render_look, "additive vs volumetric look at 1920x1080 on 1M formed particles", runRenderLookBench);
