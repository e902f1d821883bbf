// Case "viewport_paint" (issue 14, editor at scale): what one paint of the viewport costs, GL work
// included (glFinish), for a still frame of n sprites spread over the view: 10k, 100k and 1M
// sprites at the smallest sprite size, every particle drawn and with the viewport's automatic
// display limit. With software GL (llvmpipe) the GPU's work runs on this machine's cores, on the
// UI thread's behalf, so this is what decides whether the editor stays responsive there.
//
// Needs a GL 3.3 context: run under Xvfb with Mesa, e.g.
//   xvfb-run -a -s "-screen 0 1280x800x24" env QT_QPA_PLATFORM=xcb LIBGL_ALWAYS_SOFTWARE=1
//       build/bin/keyswarm_bench viewport_paint

#include "bench_registry.h"
#include "viewport.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWindow>
#include <algorithm>
#include <cstdio>
#include <vector>

namespace {

using namespace ks;

/// n sprites on a jittered grid over the unit square, the 1M template's particle size, white.
ui::SpriteFramePtr spreadFrame(std::size_t n)
{
    auto frame = std::make_shared<ui::SpriteFrame>();
    frame->frame = 0;
    frame->sprites.resize(n);
    const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
    std::uint32_t state = 12345u;
    const auto jitter = [&state] {
        state = state * 1664525u + 1013904223u;
        return static_cast<float>(state >> 8) * 0x1.0p-24f;
    };
    for (std::size_t i = 0; i < n; ++i) {
        ui::SpriteInstance& s = frame->sprites[i];
        s.x = (static_cast<float>(i % side) + jitter()) / static_cast<float>(side) - 0.5f;
        s.y = (static_cast<float>(i / side) + jitter()) / static_cast<float>(side) - 0.5f;
        s.radius = 0.0005f;
        s.a = 0.6f;
    }
    return frame;
}

struct PaintFigures
{
    double medianMs = 0.0;
    std::size_t drawn = 0;
};

/// Median wall milliseconds from update() to the frame on screen (frameSwapped: the window's
/// composition, which waits for the GL work) over `repetitions` paints after one warm-up.
PaintFigures paintFigures(ui::Viewport& viewport, int repetitions)
{
    int swapped = 0;
    const QMetaObject::Connection counting =
        QObject::connect(&viewport, &QOpenGLWidget::frameSwapped, &viewport, [&swapped] { ++swapped; });
    std::vector<double> ms;
    for (int r = 0; r <= repetitions; ++r) {
        const int before = swapped;
        QElapsedTimer t;
        t.start();
        viewport.update();
        while (swapped == before && t.elapsed() < 60000)
            QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 5);
        if (r > 0)
            ms.push_back(static_cast<double>(t.nsecsElapsed()) / 1e6);
    }
    QObject::disconnect(counting);
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], viewport.drawnSprites()};
}

int runViewportPaintBench(const bench::BenchOptions& opts)
{
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "keyswarm_bench";
    static char* argv[] = {name, nullptr};
    QApplication app(argc, argv);
    if (!ui::Viewport::openGl33Available()) {
        std::fprintf(stderr,
                     "viewport_paint: no GL 3.3 context on this display (run under Xvfb with Mesa)\n");
        return 1;
    }
    const double loadBefore = bench::loadAverage();
    ui::Viewport viewport;
    viewport.resize(960, 540);
    viewport.show();
    viewport.fitTo(QRectF(-0.9, -0.5, 1.8, 1.0));
    QElapsedTimer wait;
    wait.start();
    const auto exposed = [&] {
        return viewport.isValid() && viewport.windowHandle() && viewport.windowHandle()->isExposed();
    };
    while (!exposed() && wait.elapsed() < 10000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!exposed() || !viewport.unavailableReason().isEmpty()) {
        std::fprintf(stderr, "viewport_paint: %s\n",
                     exposed() ? qPrintable(viewport.unavailableReason()) : "the window was never shown");
        return 1;
    }
    const QByteArray renderer = reinterpret_cast<const char*>([&] {
        viewport.makeCurrent();
        const GLubyte* s = viewport.context()->functions()->glGetString(GL_RENDERER);
        viewport.doneCurrent();
        return s;
    }());
    std::printf("renderer: %s; 960 x 540; load average %.2f\n", renderer.constData(), loadBefore);

    const std::vector<std::size_t> counts = opts.quick ? std::vector<std::size_t>{10'000, 100'000}
                                                       : std::vector<std::size_t>{10'000, 100'000, 1'000'000};
    std::string json;
    for (const std::size_t n : counts) {
        viewport.setFrame(spreadFrame(n));
        viewport.setDisplayLimit(ui::Viewport::DisplayLimit::AllParticles);
        const PaintFigures all = paintFigures(viewport, opts.repetitions);
        viewport.setDisplayLimit(ui::Viewport::DisplayLimit::Automatic);
        // The automatic limit settles from the paints it has timed: a few to learn, then measure.
        paintFigures(viewport, 4);
        const PaintFigures automatic = paintFigures(viewport, opts.repetitions);
        std::printf(
            "n=%zu: every sprite %.1f ms per paint; automatic limit %.1f ms per paint, %zu sprites drawn\n",
            n, all.medianMs, automatic.medianMs, automatic.drawn);
        char line[256];
        std::snprintf(line, sizeof line,
                      "%s{\"n\":%zu,\"all_ms\":%.2f,\"automatic_ms\":%.2f,\"automatic_drawn\":%zu}",
                      json.empty() ? "" : ",", n, all.medianMs, automatic.medianMs, automatic.drawn);
        json += line;
    }
    std::printf(
        "{\"bench\":\"viewport_paint\",\"renderer\":\"%s\",\"width\":960,\"height\":540,\"cases\":[%s],"
        "\"load_average_before\":%.2f,\"load_average_after\":%.2f}\n",
        renderer.constData(), json.c_str(), loadBefore, bench::loadAverage());
    return 0;
}

} // namespace

KEYSWARM_BENCH(viewport_paint, "one viewport paint (GL work included) at 10k, 100k and 1M sprites",
               runViewportPaintBench);
