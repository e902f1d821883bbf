// Case "assign" (issue 3): least-travel against random assignment of particles to destinations on
// the Howdy scene — a ball of particles (a 3D ball seen from the front) centred on DejaVu Sans
// "Howdy" becomes the text. Reports total travel, the reduction (target >= 30%) and the time of
// assign() at 12k and 100k points (target < 1 s at 100k on 2 cores), plus the sampling times.
// The glyph outlines come from tests/data/howdy_dejavu_sans.rings (written by the text importer's
// test), so the bench needs no Qt.

#include "bench_registry.h"
#include "howdy_rings.h"

#include "base/rng.h"
#include "geometry/assignment.h"
#include "geometry/sampling.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {

using namespace ks;

/// The 1-minute load average: wall-clock figures on a shared 2-core machine need it beside them.
std::string loadAverage()
{
    std::ifstream in("/proc/loadavg");
    std::string first;
    in >> first;
    return first.empty() ? "?" : first;
}

/// n points of a radius-`radius` ball around `centre`, projected onto the view plane.
std::vector<geometry::Point> projectedBall(std::size_t n, geometry::Point centre, double radius)
{
    std::vector<geometry::Point> pts;
    pts.reserve(n);
    for (std::uint64_t i = 0; i < n; ++i) {
        auto u = [i](std::uint64_t c) {
            return sim::uniformDouble(sim::randomBits(5, i, sim::RandomPurpose::SourcePosition, c));
        };
        const double r = std::cbrt(u(0)), cosTheta = 2.0 * u(1) - 1.0, phi = 6.283185307179586 * u(2);
        const double sinTheta = std::sqrt(1.0 - cosTheta * cosTheta);
        pts.push_back(centre + radius * r * sinTheta * geometry::Point(std::cos(phi), std::sin(phi)));
    }
    return pts;
}

int runAssignBench(const bench::BenchOptions& opts)
{
    const std::string rings = bench::howdyRingsPath();
    const geometry::Shape howdy = bench::readRings(rings);
    if (howdy.parts.size() != 5) {
        std::fprintf(stderr, "assign: cannot read the Howdy outlines from %s\n", rings.c_str());
        return 1;
    }
    const geometry::ShapeSampler text(howdy);
    const auto b = geometry::bounds(text.shape());
    const geometry::Point centre = 0.5 * (b.min + b.max);
    const double height = b.max.y() - b.min.y();
    std::printf("Howdy: %zu parts, %zu triangles, area %.0f, %.0f x %.0f\n", text.shape().parts.size(),
                text.triangles().size(), text.area(), b.max.x() - b.min.x(), height);

    const std::vector<std::size_t> sizes =
        opts.quick ? std::vector<std::size_t>{12000} : std::vector<std::size_t>{12000, 100000};
    std::string json = "{\"bench\":\"assign\",\"cases\":[";
    for (const std::size_t n : sizes) {
        std::vector<geometry::Point> dst;
        const double tUniform = bench::medianSeconds(
            opts.repetitions, [&] { dst = text.sample(n, geometry::SamplingMethod::UniformRandom, 2); });
        std::vector<geometry::Point> blue;
        const double tBlue = bench::medianSeconds(std::min(opts.repetitions, 3), [&] {
            blue = text.sample(n, geometry::SamplingMethod::BlueNoise, 2);
        });
        std::printf("n=%6zu  sample: uniform %.3f s, blue noise %.3f s\n", n, tUniform, tBlue);
        // Ball radius = text height is the default scene (radius-1 ball, text fitted to the frame);
        // half of it shows how the achievable gain shrinks when every particle must travel far.
        for (const double ballScale : {1.0, 0.5}) {
            const auto src = projectedBall(n, centre, ballScale * height);
            std::vector<std::uint32_t> random, least;
            const bench::Timing tRandom = bench::medianTiming(opts.repetitions, [&] {
                random = geometry::assign(src, dst, geometry::AssignmentMethod::Random, 3);
            });
            const bench::Timing tLeast = bench::medianTiming(opts.repetitions, [&] {
                least = geometry::assign(src, dst, geometry::AssignmentMethod::LeastTravel, 3);
            });
            const double dRandom = geometry::totalTravel(src, dst, random);
            const double dLeast = geometry::totalTravel(src, dst, least);
            const double cut = 100.0 * (1.0 - dLeast / dRandom);
            std::printf(
                "n=%6zu  ball radius %.1f x text height: travel random %.4g  least %.4g  (%.1f%% less)\n"
                "          least-travel %.3f s wall, %.3f s CPU (all threads); random %.4f s\n",
                n, ballScale, dRandom, dLeast, cut, tLeast.wall, tLeast.cpu, tRandom.wall);
            char buf[320];
            std::snprintf(buf, sizeof buf,
                          "%s{\"n\":%zu,\"ball_scale\":%.1f,\"travel_random\":%.6g,\"travel_least\":%.6g,"
                          "\"reduction_percent\":%.2f,\"seconds_least\":%.5f,\"cpu_seconds_least\":%.5f,"
                          "\"seconds_random\":%.5f}",
                          json.back() == '[' ? "" : ",", n, ballScale, dRandom, dLeast, cut, tLeast.wall,
                          tLeast.cpu, tRandom.wall);
            json += buf;
        }
    }
    json += "],\"load_average\":\"" + loadAverage() + "\"}";
    std::printf("load average while measuring: %s\n%s\n", loadAverage().c_str(), json.c_str());
    return 0;
}

} // namespace

KEYSWARM_BENCH(assign, "least-travel vs random assignment on the Howdy scene", runAssignBench);
