// Case "plausibility" (issue 6): steps/s at 100k particles with plausibility testing (an 8-step
// window, 4 candidates, evaluated every step) against the same scene without it, in the same run:
// the benchmark scene of issue 2 (gravity + drag + one-octave turbulence, one position keyframe
// on every particle).

#include "bench_registry.h"
#include "sim_scenes.h"

#include "sim/world.h"

#include <cstdio>

namespace {

using namespace ks;

struct Rate
{
    double wall = 0.0; // steps/s
    double cpu = 0.0;  // steps per CPU-second
};

Rate measure(const sim::SceneDef& def, const bench::BenchOptions& opts, int steps)
{
    sim::World w(def, {opts.threads});
    for (int s = 0; s < 3; ++s)
        w.step(); // activation, first touch
    const bench::Timing t = bench::medianTiming(opts.repetitions, [&] {
        for (int s = 0; s < steps; ++s)
            w.step();
    });
    return {steps / t.wall, steps / t.cpu};
}

int runPlausibilityBench(const bench::BenchOptions& opts)
{
    const std::uint64_t n = opts.quick ? 20'000 : 100'000;
    sim::SceneDef off = testing::benchScene(n, 1);
    sim::SceneDef on = off;
    auto& pd = on.keyframes[0].plausibility;
    pd.enabled = true;
    pd.window = 8;
    pd.maxAttempts = 4;
    pd.cadence = 1;
    pd.detour = 0.5;
    const int steps = opts.quick ? 5 : 20;
    const double loadBefore = bench::loadAverage();
    const Rate a = measure(off, opts, steps);
    const Rate b = measure(on, opts, steps);
    const double loadAfter = bench::loadAverage();
    std::printf("n=%8llu  without plausibility %7.1f steps/s   with (W=8, 4 candidates, every step) %6.1f steps/s"
                "   (%d threads, medians of %d x %d steps)\n",
                static_cast<unsigned long long>(n), a.wall, b.wall, opts.threads, opts.repetitions, steps);
    std::printf("            per CPU-second: without %7.1f  with %6.1f  (x%d threads: ~%.0f steps/s with plausibility if the"
                " cores were idle, an estimate)\n",
                a.cpu, b.cpu, opts.threads, b.cpu * opts.threads);
    std::printf("            candidate particle-steps/s: %.1f M; load average %.2f before, %.2f after\n",
                b.wall * double(n) * 4.0 * 8.0 / 1e6, loadBefore, loadAfter);
    std::printf("{\"bench\":\"plausibility\",\"n\":%llu,\"threads\":%d,\"steps_per_s_without\":%.1f,"
                "\"steps_per_s_with\":%.1f,\"cpu_steps_per_s_without\":%.1f,\"cpu_steps_per_s_with\":%.1f,"
                "\"window\":8,\"candidates\":4,\"cadence\":1,\"load_average\":%.2f}\n",
                static_cast<unsigned long long>(n), opts.threads, a.wall, b.wall, a.cpu, b.cpu, loadAfter);
    return 0;
}

} // namespace

KEYSWARM_BENCH(plausibility, "steps/s at 100k particles with plausibility (W=8, 4 candidates) vs without",
               runPlausibilityBench);
