// Case "look_effects" (issue 24): seconds per frame of the look effects that work on particles
// and pixels, for a 1M-particle smoke ball at 1920x1080 through a perspective camera: plain
// additive, + 8-sample motion blur, + depth of field, + glow. MotionBlur::expand (which only
// attaches the shutter's instants) and DepthOfField::apply are timed with the render, as
// ExportJob runs them. Target (issue 24):
// additive + 8-sample motion blur <= 2 s on the 2-core machine.

#include "base/rng.h"
#include "bench_registry.h"
#include "render/depth_of_field.h"
#include "render/motion_blur.h"
#include "render/splat_renderer.h"

#include <QImage>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace ks;

int runLookEffectsBench(const bench::BenchOptions& options)
{
    const std::size_t n = options.quick ? 100'000 : 1'000'000;
    const int width = options.quick ? 640 : 1920, height = options.quick ? 360 : 1080;
    std::vector<float> x(n), y(n), z(n), r(n), g(n, 0.8f), b(n, 0.9f), a(n), size(n), vx(n), vy(n), vz(n);
    using sim::RandomPurpose;
    for (std::size_t i = 0; i < n; ++i) {
        auto u = [i](std::uint64_t c) { return sim::uniform(24, i, RandomPurpose::SourcePosition, c); };
        const float radius = std::cbrt(u(0));
        const float cosTheta = 2.0f * u(1) - 1.0f;
        const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
        const float phi = 6.2831853f * u(2);
        x[i] = 1.6f * radius * sinTheta * std::cos(phi);
        y[i] = radius * sinTheta * std::sin(phi);
        z[i] = radius * cosTheta;
        r[i] = 0.75f + 0.1f * u(3);
        a[i] = 0.03f + 0.03f * u(4);
        size[i] = 0.004f + 0.003f * u(5);
        vx[i] = 1.5f * (u(6) - 0.5f) + 0.8f; // units per second
        vy[i] = 1.5f * (u(7) - 0.5f);
        vz[i] = 1.5f * (u(8) - 0.5f);
    }
    render::ParticleView view;
    view.x = x.data();
    view.y = y.data();
    view.z = z.data();
    view.r = r.data();
    view.g = g.data();
    view.b = b.data();
    view.a = a.data();
    view.size = size.data();
    view.vx = vx.data();
    view.vy = vy.data();
    view.vz = vz.data();
    view.count = n;
    render::Camera camera;
    camera.width = width;
    camera.height = height;
    render::Camera3D eye;
    eye.position = {0.0, 0.0, 4.0};
    camera.view3d = eye;

    render::RenderSettings plain;
    plain.threads = options.threads;
    render::RenderSettings blurred = plain;
    blurred.motionBlur = {180.0f, 8};
    render::RenderSettings focused = blurred;
    focused.depthOfField = {4.0f, 2.8f};
    render::RenderSettings glowing = focused;
    glowing.glow = {0.8f, 12.0f, 1.0f};

    render::MotionBlur blur;
    render::DepthOfField dof;
    const auto time = [&](const render::RenderSettings& look) {
        render::SplatRenderer renderer(look);
        return bench::medianTiming(options.repetitions, [&] {
            render::ParticleView drawn =
                blur.expand(view, look.motionBlur, 24.0, 10.0, camera, {});
            drawn = dof.apply(drawn, look.depthOfField, camera, look);
            const QImage image = renderer.render(drawn, camera);
            if (image.isNull())
                std::abort();
        });
    };
    const bench::Timing additive = time(plain);
    const bench::Timing motion = time(blurred);
    const bench::Timing depth = time(focused);
    const bench::Timing glow = time(glowing);
    std::printf("%zu particles at %dx%d, %d threads (load average %.1f)\n", n, width, height, options.threads,
                bench::loadAverage());
    std::printf("additive                   %7.3f s  (CPU %7.3f s)\n", additive.wall, additive.cpu);
    std::printf("+ 8-sample motion blur     %7.3f s  (CPU %7.3f s)\n", motion.wall, motion.cpu);
    std::printf("+ depth of field           %7.3f s  (CPU %7.3f s)\n", depth.wall, depth.cpu);
    std::printf("+ glow (radius 12 px)      %7.3f s  (CPU %7.3f s)\n", glow.wall, glow.cpu);
    std::printf("target motion blur <= 2 s: %s\n", motion.wall <= 2.0 ? "met" : "NOT met");
    std::printf("{\"bench\":\"look_effects\",\"n\":%zu,\"width\":%d,\"height\":%d,\"additive_s\":%.3f,"
                "\"motion_blur_s\":%.3f,\"dof_s\":%.3f,\"glow_s\":%.3f}\n",
                n, width, height, additive.wall, motion.wall, depth.wall, glow.wall);
    return 0;
}

} // namespace

KEYSWARM_BENCH(look_effects, "motion blur, depth of field and glow on 1M particles at 1920x1080",
               runLookEffectsBench);
