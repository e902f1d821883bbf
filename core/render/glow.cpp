#include "render/glow.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace ks::render {

namespace {

/// job(y0, y1) over the rows [0, items) on `threads` threads, each thread's share in runs of at
/// most Glow::kRowsPerPoint rows with a stop point before each run; false when a stop was seen.
/// Every row is computed on its own, so the runs do not change a bit of the result.
template <typename Job> bool onThreads(int threads, int items, const RenderStop& stop, const Job& job)
{
    std::atomic<bool> stopped{false};
    const auto share = [&](int begin, int end) {
        for (int y = begin; y < end; y += Glow::kRowsPerPoint) {
            if (stopped.load(std::memory_order_relaxed) || stop.requested()) {
                stopped.store(true, std::memory_order_relaxed);
                return;
            }
            job(y, std::min(end, y + Glow::kRowsPerPoint));
        }
    };
    threads = std::max(1, std::min(threads, items));
    if (threads == 1) {
        share(0, items);
        return !stopped.load();
    }
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t)
        workers.emplace_back(
            [&share, t, threads, items] { share(items * t / threads, items * (t + 1) / threads); });
    share(0, items / threads);
    for (std::thread& w : workers)
        w.join();
    return !stopped.load();
}

} // namespace

bool Glow::apply(float* rgba, int width, int height, const GlowSettings& settings, int threads,
                 const RenderStop& stop)
{
    if (!settings.enabled() || width <= 0 || height <= 0)
        return true;
    const int reach = std::max(1, static_cast<int>(std::ceil(settings.radius)));
    const double sigma = std::max(static_cast<double>(settings.radius) / 3.0, 1e-3);
    std::vector<float> kernel(static_cast<std::size_t>(2 * reach + 1));
    double sum = 0.0;
    for (int k = -reach; k <= reach; ++k) {
        const double w = std::exp(-0.5 * (k * k) / (sigma * sigma));
        kernel[static_cast<std::size_t>(k + reach)] = static_cast<float>(w);
        sum += w;
    }
    for (float& w : kernel)
        w = static_cast<float>(w / sum);

    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    m_bright.resize(pixels * 3);
    m_blurred.resize(pixels * 3);
    const float threshold = settings.threshold;
    const float* kc = kernel.data() + reach;

    // The part above the threshold, blurred along rows into m_blurred.
    const bool blurred = onThreads(threads, height, stop, [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
            const float* src = rgba + static_cast<std::size_t>(y) * width * 4;
            float* bright = m_bright.data() + static_cast<std::size_t>(y) * width * 3;
            for (int x = 0; x < width; ++x)
                for (int c = 0; c < 3; ++c)
                    bright[x * 3 + c] = std::max(src[x * 4 + c] - threshold, 0.0f);
            float* out = m_blurred.data() + static_cast<std::size_t>(y) * width * 3;
            for (int x = 0; x < width; ++x) {
                float acc[3] = {0.0f, 0.0f, 0.0f};
                for (int k = -reach; k <= reach; ++k) {
                    const int xs = std::clamp(x + k, 0, width - 1);
                    for (int c = 0; c < 3; ++c)
                        acc[c] += kc[k] * bright[xs * 3 + c];
                }
                for (int c = 0; c < 3; ++c)
                    out[x * 3 + c] = acc[c];
            }
        }
    });
    if (!blurred)
        return false;
    // Then along columns, added back into the frame.
    const float intensity = settings.intensity;
    return onThreads(threads, height, stop, [&](int y0, int y1) {
        std::vector<float> acc(static_cast<std::size_t>(width) * 3);
        for (int y = y0; y < y1; ++y) {
            std::fill(acc.begin(), acc.end(), 0.0f);
            for (int k = -reach; k <= reach; ++k) {
                const int ys = std::clamp(y + k, 0, height - 1);
                const float w = kc[k];
                const float* row = m_blurred.data() + static_cast<std::size_t>(ys) * width * 3;
                for (std::size_t j = 0; j < acc.size(); ++j)
                    acc[j] += w * row[j];
            }
            float* dst = rgba + static_cast<std::size_t>(y) * width * 4;
            for (int x = 0; x < width; ++x, dst += 4) {
                const float r = acc[x * 3] * intensity;
                const float g = acc[x * 3 + 1] * intensity;
                const float b = acc[x * 3 + 2] * intensity;
                dst[0] += r;
                dst[1] += g;
                dst[2] += b;
                const float cover = std::min(1.0f, std::max({r, g, b}));
                const float a = std::min(dst[3], 1.0f);
                dst[3] = a + (1.0f - a) * cover;
            }
        }
    });
}

} // namespace ks::render
