// Case "render_look" (issue 24): the frame's look at 1920x1080 on 1M particles of a formed scene
// (the "A million particles" template at the end of its gather, frame 60): today's additive
// splat against the volumetric look with one key light (attenuation map, two sorts, over
// compositing), then that look with 8-sample motion blur, and with depth of field too. Prints
// seconds per frame (medians, wall and the CPU of all threads; the JSON line also has each look's
// wall time over the additive splat's in the same run), the load average and the process's peak
// memory. On a shared machine compare the CPU seconds: wall time grows with the load. The sprites (Gaussian, a turned
// picture) are timed on the additive look against the disc.
// Targets on the 2-core machine: additive <= 0.15 s, volumetric <= 0.6 s, + 8-sample motion blur
// <= 2 s, peak <= 1.5 GB.

#include "bench_registry.h"

#include "document/scene.h"
#include "document/scene_builder.h"
#include "document/templates.h"
#include "render/depth_of_field.h"
#include "render/motion_blur.h"
#include "render/particle_view.h"
#include "render/splat_renderer.h"
#include "sim/world.h"

#include <QDir>
#include <QFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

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

    // Motion blur and depth of field run on the particles before the renderer, as ExportJob runs
    // them (render/motion_blur.h, render/depth_of_field.h), and are timed with it.
    render::MotionBlur blur;
    render::DepthOfField lens;
    const auto drawn = [&](const render::RenderSettings& look, const render::Camera& cam) {
        const render::ParticleView blurred =
            blur.expand(view, look.motionBlur, scene.settings.fps, kFormedFrame, cam, {});
        return lens.apply(blurred, look.depthOfField, cam, look);
    };
    const auto timeLook = [&](const render::RenderSettings& look, const char* name,
                              const render::Camera& cam) {
        render::SplatRenderer renderer(look);
        QString error;
        if (renderer.render(drawn(look, cam), cam, &error).isNull()) { // warm: buffers sized once
            std::printf("%s: %s\n", name, qPrintable(error));
            return bench::Timing{-1.0, -1.0};
        }
        const bench::Timing t =
            bench::medianTiming(opts.repetitions, [&] { renderer.render(drawn(look, cam), cam); });
        std::printf("%-12s %8.3f s per frame  (%.3f s CPU, all threads)\n", name, t.wall, t.cpu);
        return t;
    };
    const bench::Timing additiveT = timeLook(additive, "additive", camera);
    const double additiveS = additiveT.wall;
    // The sprites (render/sprite.h) on the additive look: a Gaussian with the disc's energy, and a
    // 64x64 picture (a soft puff) turned per particle, against the disc.
    render::RenderSettings gaussianLook = additive;
    gaussianLook.sprite.kind = render::SpriteKind::Gaussian;
    const double gaussianS = timeLook(gaussianLook, "gaussian", camera).wall;
    render::RenderSettings imageLook = additive;
    imageLook.sprite.kind = render::SpriteKind::Image;
    {
        constexpr int n = 64;
        std::vector<float> puff(static_cast<std::size_t>(n) * n);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const double u = (x + 0.5) / n * 2 - 1, v = (y + 0.5) / n * 2 - 1;
                puff[static_cast<std::size_t>(y) * n + x] = static_cast<float>(std::max(0.0, 1.0 - (u * u + v * v)));
            }
        imageLook.sprite.image = render::SpriteImage::fromCoverage(n, std::move(puff));
    }
    imageLook.sprite.rotationJitter = 180.0f;
    imageLook.sprite.seed = scene.settings.seed;
    const double imageS = timeLook(imageLook, "image", camera).wall;
    std::printf("sprites: gaussian %.2fx the disc, image %.2fx the disc\n", gaussianS / additiveS, imageS / additiveS);
    const bench::Timing volumetricT = timeLook(volumetric, "volumetric", camera);
    const double volumetricS = volumetricT.wall;
    render::RenderSettings blurred = volumetric;
    blurred.motionBlur = {180.0f, 8};
    const bench::Timing motionBlurT = timeLook(blurred, "+ blur x8", camera);
    const double motionBlurS = motionBlurT.wall;
    // Depth of field needs a lens: a perspective camera that frames the same view (fov 40).
    render::Camera lensCamera = camera;
    if (!lensCamera.view3d) {
        render::Camera3D eye;
        eye.target = {scene.settings.viewCenterX, scene.settings.viewCenterY, 0.0};
        eye.position =
            eye.target + Eigen::Vector3d(0.0, 0.0, 0.5 * scene.settings.viewHeight / std::tan(0.349066));
        lensCamera.view3d = eye;
    }
    render::RenderSettings focused = blurred;
    focused.depthOfField = {
        static_cast<float>((lensCamera.view3d->target - lensCamera.view3d->position).norm()), 2.8f};
    const bench::Timing dofT = timeLook(focused, "+ dof", lensCamera);
    const double dofS = dofT.wall;
    const double peak = peakMegabytes();
    std::printf("peak memory %.0f MB (%.0f MB after the simulation, before rendering)\n", peak, simPeak);
    std::printf("targets: additive <= 0.15 s %s, volumetric <= 0.6 s %s, + 8-sample motion blur <= 2 s %s, "
                "peak <= 1536 MB %s\n",
                additiveS <= 0.15 ? "met" : "NOT met", volumetricS <= 0.6 ? "met" : "NOT met",
                motionBlurS <= 2.0 ? "met" : "NOT met", peak <= 1536.0 ? "met" : "NOT met");
    std::printf("{\"bench\":\"render_look\",\"n\":%zu,\"width\":%d,\"height\":%d,\"threads\":%d,"
                "\"additive_s\":%.4f,\"gaussian_s\":%.4f,\"image_s\":%.4f,\"volumetric_s\":%.4f,\"motion_blur_s\":%.4f,\"dof_s\":%.4f,"
                "\"additive_cpu_s\":%.4f,\"volumetric_cpu_s\":%.4f,\"motion_blur_cpu_s\":%.4f,\"dof_cpu_s\":%.4f,"
                "\"volumetric_x_additive\":%.2f,\"motion_blur_x_additive\":%.2f,\"dof_x_additive\":%.2f,"
                "\"peak_mb\":%.0f,\"load_average\":%.2f}\n",
                view.count, camera.width, camera.height, opts.threads, additiveS, gaussianS, imageS, volumetricS, motionBlurS,
                dofS, additiveT.cpu, volumetricT.cpu, motionBlurT.cpu, dofT.cpu, volumetricS / additiveS,
                motionBlurS / additiveS, dofS / additiveS, peak, bench::loadAverage());
    return additiveS < 0.0 || volumetricS < 0.0 || motionBlurS < 0.0 ? 1 : 0;
}

} // namespace

KEYSWARM_BENCH(render_look, "additive vs volumetric look at 1920x1080 on 1M formed particles", runRenderLookBench);
