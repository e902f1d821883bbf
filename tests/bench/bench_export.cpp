// Case "export" (issue 4): 100k smoke particles at 1280x720, the CPU splat renderer against a
// plain one-thread reference splat, PNG encoding alone, and the whole pipelined export
// (render + PNG encode + atomic write) through render::ExportJob. Target: >= 20 frames/s.

#include "bench_registry.h"
#include "particle_arrays.h"

#include "base/rng.h"
#include "render/export_job.h"
#include "render/png_writer.h"
#include "render/splat_renderer.h"

#include <QFile>
#include <QTemporaryDir>

#include <ctime>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace ks;

/// A ball of smoke seen from the front: n particles uniform in a sphere of radius 1 (squashed to
/// the frame's aspect), radii 2-3.5 px at 1280x720, faint (additive smoke builds up).
struct SmokeCloud : testing::ParticleArrays
{
    std::vector<float> baseX;

    explicit SmokeCloud(std::size_t n)
    {
        for (auto* v : {&x, &y, &z, &r, &g, &b, &a, &size, &baseX})
            v->resize(n);
        using sim::RandomPurpose;
        for (std::size_t i = 0; i < n; ++i) {
            auto u = [i](std::uint64_t c) { return sim::uniform(11, i, RandomPurpose::SourcePosition, c); };
            const float radius = std::cbrt(u(0));
            const float cosTheta = 2.0f * u(1) - 1.0f;
            const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
            const float phi = 6.2831853f * u(2);
            baseX[i] = 1.6f * radius * sinTheta * std::cos(phi);
            y[i] = radius * sinTheta * std::sin(phi);
            z[i] = radius * cosTheta;
            r[i] = 0.75f + 0.1f * u(3);
            g[i] = 0.8f;
            b[i] = 0.9f;
            a[i] = 0.06f + 0.06f * u(4);
            size[i] = 0.0067f + 0.005f * u(5);
        }
        x = baseX;
    }

    /// Drifts the cloud sideways, so every frame is a different picture.
    void moveTo(std::int64_t frame)
    {
        const float shift = 0.01f * static_cast<float>(frame % 50);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = baseX[i] + shift;
    }
};

/// The plain reference: one thread, particle by particle over a full-frame float RGBA buffer,
/// the same sprite profile and compositing as the renderer, std::pow for sRGB.
QImage referenceSplat(const render::ParticleView& p, const render::Camera& cam, const render::RenderSettings& s)
{
    const int w = cam.width;
    const int h = cam.height;
    std::vector<float> accum(static_cast<std::size_t>(w) * h * 4, 0.0f);
    const double ppu = cam.pixelsPerUnit();
    for (std::size_t i = 0; i < p.count; ++i) {
        const double cx = cam.toPixelX(p.x[i]);
        const double cy = cam.toPixelY(p.y[i]);
        const double radius = std::max(std::fabs(p.size[i]) * ppu * s.sizeMultiplier, double(s.minRadiusPx));
        const double extent = radius + 0.5;
        const double invFade = 1.0 / (s.softness * radius + 1.0);
        const int x0 = std::max(0, int(std::floor(cx - extent)));
        const int x1 = std::min(w - 1, int(std::ceil(cx + extent)));
        const int y0 = std::max(0, int(std::floor(cy - extent)));
        const int y1 = std::min(h - 1, int(std::ceil(cy + extent)));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
                const double t = std::clamp((extent - d) * invFade, 0.0, 1.0);
                const float wgt = float(t * t * (3.0 - 2.0 * t) * p.a[i]);
                float* px = &accum[(static_cast<std::size_t>(y) * w + x) * 4];
                px[0] += p.r[i] * s.exposure * wgt;
                px[1] += p.g[i] * s.exposure * wgt;
                px[2] += p.b[i] * s.exposure * wgt;
                px[3] += wgt - wgt * px[3];
            }
    }
    QImage image(w, h, QImage::Format_RGBX8888);
    auto encode = [](float v) {
        v = std::clamp(v, 0.0f, 1.0f);
        const double e = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(double(v), 1.0 / 2.4) - 0.055;
        return uchar(std::lround(e * 255.0));
    };
    for (int y = 0; y < h; ++y) {
        uchar* out = image.scanLine(y);
        for (int x = 0; x < w; ++x) {
            const float* px = &accum[(static_cast<std::size_t>(y) * w + x) * 4];
            const float keep = 1.0f - std::min(px[3], 1.0f);
            for (int c = 0; c < 3; ++c)
                out[4 * x + c] = encode(px[c] + s.background[c] * s.background[3] * keep);
            out[4 * x + 3] = 255;
        }
    }
    return image;
}

double processCpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

/// The 1-minute load average: on a shared 2-core machine wall-clock figures mean little without it.
QByteArray loadAverage()
{
    QFile file("/proc/loadavg");
    if (!file.open(QIODevice::ReadOnly))
        return "?";
    return file.readAll().split(' ').value(0);
}

int maxChannelDifference(const QImage& a, const QImage& b)
{
    int worst = 0;
    for (int y = 0; y < a.height(); ++y) {
        const uchar* p = a.constScanLine(y);
        const uchar* q = b.constScanLine(y);
        for (int x = 0; x < a.width() * 4; ++x)
            worst = std::max(worst, std::abs(int(p[x]) - int(q[x])));
    }
    return worst;
}

int runExportBench(const bench::BenchOptions& opts)
{
    const std::size_t n = opts.quick ? 20000 : 100000;
    const int width = 1280;
    const int height = 720;
    const int exportFrames = opts.quick ? 10 : 60;

    SmokeCloud cloud(n);
    const render::Camera camera = render::Camera::fitting(-1.7, -1.1, 1.7, 1.1, width, height, 0.02);
    render::RenderSettings settings;
    settings.threads = opts.threads;
    render::SplatRenderer renderer(settings);

    QImage frame;
    const double renderSeconds = bench::medianSeconds(opts.repetitions, [&] {
        frame = QImage();
        frame = renderer.render(cloud.view(), camera);
    });
    QImage reference;
    const double referenceSeconds =
        bench::medianSeconds(std::max(1, opts.repetitions / 2), [&] { reference = referenceSplat(cloud.view(), camera, settings); });
    const int difference = maxChannelDifference(frame, reference);

    QByteArray png;
    const double encodeSeconds = bench::medianSeconds(opts.repetitions, [&] { png = render::encodePng(frame); });

    QTemporaryDir dir;
    render::ExportDef def;
    def.outputDir = dir.path();
    def.firstFrame = 1;
    def.lastFrame = exportFrames;
    def.camera = camera;
    def.render = settings;
    def.writeManifest = true;
    render::ExportResult result;
    const int exportRuns = std::max(1, opts.repetitions / 2);
    const double cpuBefore = processCpuSeconds();
    const double exportSeconds = bench::medianSeconds(exportRuns, [&] {
        render::ExportJob job(def);
        result = job.run([&cloud](std::int64_t f, render::ParticleView& view, QString*) {
            cloud.moveTo(f);
            view = cloud.view();
            return true;
        });
    });
    const double cpuPerFrame = (processCpuSeconds() - cpuBefore) / (exportRuns * exportFrames);
    if (!result.ok) {
        std::printf("export failed: %s\n", qPrintable(result.error));
        return 1;
    }

    const double renderFps = 1.0 / renderSeconds;
    const double referenceFps = 1.0 / referenceSeconds;
    const double encodeFps = 1.0 / encodeSeconds;
    const double exportFps = exportFrames / exportSeconds;
    std::printf("particles %zu, %dx%d, %d render threads, %s kernels\n", n, width, height, opts.threads,
                render::SplatRenderer::kernelName());
    std::printf("render only      %8.2f ms  %7.1f frames/s\n", renderSeconds * 1e3, renderFps);
    std::printf("reference splat  %8.2f ms  %7.1f frames/s  (renderer is %.1fx faster; max channel diff %d)\n",
                referenceSeconds * 1e3, referenceFps, referenceSeconds / renderSeconds, difference);
    std::printf("PNG encode only  %8.2f ms  %7.1f frames/s  (%lld bytes, deflate level %d)\n", encodeSeconds * 1e3,
                encodeFps, static_cast<long long>(png.size()), render::kDefaultPngCompression);
    std::printf("whole export     %8.2f ms  %7.1f frames/s  (%d frames, render + PNG + write, pipelined)\n",
                exportSeconds / exportFrames * 1e3, exportFps, exportFrames);
    std::printf("export CPU time  %8.2f ms per frame, all threads (load average %s while measuring)\n",
                cpuPerFrame * 1e3, loadAverage().constData());
    std::printf("target >= 20 frames/s: %s\n", exportFps >= 20.0 ? "met" : "NOT met");
    std::printf("{\"bench\":\"export\",\"n\":%zu,\"width\":%d,\"height\":%d,\"threads\":%d,\"render_frames_per_s\":%.1f,"
                "\"reference_render_frames_per_s\":%.1f,\"render_speedup\":%.2f,\"encode_frames_per_s\":%.1f,"
                "\"export_cpu_ms_per_frame\":%.2f,\"frames_per_s\":%.1f}\n",
                n, width, height, opts.threads, renderFps, referenceFps, referenceSeconds / renderSeconds, encodeFps,
                cpuPerFrame * 1e3, exportFps);
    return 0;
}

} // namespace

KEYSWARM_BENCH(export, "CPU splat render, PNG encode and the whole export at 1280x720", runExportBench);
