// Case "sampling" (issue 14): blue-noise (Poisson-disk) fill of 100k points into the DejaVu Sans
// "Howdy" outlines, the destinations of a Shape keyframe with BlueNoise sampling; the uniform
// sampler beside it for scale. Also checks what the fill promises: exactly n points, all inside.

#include "bench_registry.h"
#include "howdy_rings.h"

#include "geometry/sampling.h"

#include <cstdio>

namespace {

using namespace ks;

int runSamplingBench(const bench::BenchOptions& opts)
{
    const geometry::Shape howdy = bench::readRings(bench::howdyRingsPath());
    if (howdy.parts.size() != 5) {
        std::fprintf(stderr, "sampling: cannot read the Howdy outlines from %s\n", bench::howdyRingsPath().c_str());
        return 1;
    }
    const std::size_t n = opts.quick ? 12'000 : 100'000;
    const double loadBefore = bench::loadAverage();
    const geometry::ShapeSampler text(howdy);
    std::vector<geometry::Point> blue, uniform;
    const bench::Timing tBlue = bench::medianTiming(opts.repetitions, [&] {
        blue = text.sample(n, geometry::SamplingMethod::BlueNoise, 2);
    });
    const bench::Timing tUniform = bench::medianTiming(opts.repetitions, [&] {
        uniform = text.sample(n, geometry::SamplingMethod::UniformRandom, 2);
    });
    std::size_t outside = 0;
    for (const auto& q : blue)
        outside += text.contains(q) ? 0 : 1;
    std::printf("n=%zu  blue noise %.4f s (%.4f s CPU), uniform %.4f s; %zu points, %zu outside; load average %.2f\n", n,
                tBlue.wall, tBlue.cpu, tUniform.wall, blue.size(), outside, loadBefore);
    std::printf("{\"bench\":\"sampling\",\"n\":%zu,\"blue_noise_seconds\":%.4f,\"blue_noise_cpu_seconds\":%.4f,"
                "\"uniform_seconds\":%.4f,\"points\":%zu,\"outside\":%zu,\"load_average_before\":%.2f,"
                "\"load_average_after\":%.2f}\n",
                n, tBlue.wall, tBlue.cpu, tUniform.wall, blue.size(), outside, loadBefore, bench::loadAverage());
    return blue.size() == n && outside == 0 ? 0 : 1;
}

} // namespace

KEYSWARM_BENCH(sampling, "blue-noise fill of 100k points into the Howdy outlines", runSamplingBench);
