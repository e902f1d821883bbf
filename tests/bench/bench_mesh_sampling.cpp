// Case "mesh_sampling" (issue 16): a 100k-triangle torus (a 250 x 200 grid, written as OFF and
// read back through readMesh) sampled with 100k blue-noise points on its surface and 100k in its
// volume, then least-travel assignment in 3D of a ball of particles round it onto the surface
// points against a random one (target >= 30% less travel, < 1 s at 100k). Then the editor's cold
// jump (issue 14): a World of a ball of particles keyframed onto the torus surface, built and
// stepped to the arrival, without a target cache and with a warm one (what SimulationWorker keeps
// across the Worlds of an editing session, after an edit that leaves the target alone).

#include "bench_registry.h"

#include "base/rng.h"
#include "geometry/assignment.h"
#include "geometry/mesh.h"
#include "geometry/mesh_sampling.h"
#include "sim/target_cache.h"
#include "sim/world.h"
#include "sim_scenes.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace ks;

std::string torusOff(int u, int v)
{
    std::string off = "OFF\n" + std::to_string(u * v) + " " + std::to_string(2 * u * v) + " 0\n";
    char line[128];
    for (int i = 0; i < u; ++i)
        for (int j = 0; j < v; ++j) {
            const double a = 6.283185307179586 * i / u, b = 6.283185307179586 * j / v;
            const double r = 1.0 + 0.35 * std::cos(b);
            std::snprintf(line, sizeof line, "%.9f %.9f %.9f\n", r * std::cos(a), r * std::sin(a), 0.35 * std::sin(b));
            off += line;
        }
    for (int i = 0; i < u; ++i)
        for (int j = 0; j < v; ++j) {
            const int p = i * v + j, q = ((i + 1) % u) * v + j, r = ((i + 1) % u) * v + (j + 1) % v,
                      s = i * v + (j + 1) % v;
            std::snprintf(line, sizeof line, "3 %d %d %d\n3 %d %d %d\n", p, q, r, p, r, s);
            off += line;
        }
    return off;
}

/// A ball of n particles keyframed onto the mesh's surface (least travel) over steps 8 -> 40.
sim::SceneDef meshJumpScene(const geometry::Mesh& mesh, std::size_t n)
{
    sim::SceneDef def = testing::ballScene(n);
    def.forces = {testing::turbulence(1)};
    sim::KeyframeDef k;
    k.id = 2;
    k.kind = sim::KeyframeKind::Position;
    k.activation = 8;
    k.arrival = 40;
    k.target.kind = sim::TargetKind::Mesh;
    k.target.mesh = mesh;
    k.target.fill = geometry::MeshFill::Surface;
    k.target.assignment = geometry::AssignmentMethod::LeastTravel;
    def.keyframes = {k};
    return def;
}

/// Builds a World of def and steps it to its keyframe's arrival; returns the state hash.
std::uint64_t jumpToArrival(const sim::SceneDef& def, int threads, std::shared_ptr<sim::TargetCache> cache)
{
    sim::WorldOptions options;
    options.threads = threads;
    options.targets = std::move(cache);
    sim::World world(def, options);
    while (world.currentStep() < def.keyframes[0].arrival)
        world.step();
    return world.stateHash();
}

int runMeshSamplingBench(const bench::BenchOptions& opts)
{
    const int u = opts.quick ? 50 : 250, v = opts.quick ? 40 : 200;
    const std::size_t n = opts.quick ? 10'000 : 100'000;
    const std::string off = torusOff(u, v);
    geometry::Mesh mesh;
    const double read = bench::medianSeconds(1, [&] { mesh = geometry::readMesh(off, "off"); });
    // What a cache of the prepared samplers (not only of their samples) would save per World.
    const bench::Timing ps = bench::medianTiming(
        opts.repetitions, [&] { const geometry::MeshSampler built(mesh, geometry::MeshFill::Surface); });
    const bench::Timing pv = bench::medianTiming(
        opts.repetitions, [&] { const geometry::MeshSampler built(mesh, geometry::MeshFill::Volume); });
    const geometry::MeshSampler surface(mesh, geometry::MeshFill::Surface);
    const geometry::MeshSampler volume(mesh, geometry::MeshFill::Volume);
    geometry::MeshSamples onSurface, inside;
    const bench::Timing s = bench::medianTiming(opts.repetitions, [&] { onSurface = surface.sample(n, 1); });
    const bench::Timing w = bench::medianTiming(opts.repetitions, [&] { inside = volume.sample(n, 1); });

    std::vector<geometry::Point3> ball;
    for (std::uint64_t i = 0; ball.size() < n; ++i) {
        auto r = [i](std::uint64_t c) {
            return 2.0 * sim::uniformDouble(sim::randomBits(5, i, sim::RandomPurpose::SourcePosition, c)) - 1.0;
        };
        const geometry::Point3 q(r(0), r(1), r(2));
        if (q.norm() <= 1.0)
            ball.push_back(1.5 * q);
    }
    std::vector<std::uint32_t> least;
    const bench::Timing a = bench::medianTiming(opts.repetitions, [&] {
        least = geometry::assign3d(ball, onSurface.points, geometry::AssignmentMethod::LeastTravel, 1);
    });
    const auto random = geometry::assign3d(ball, onSurface.points, geometry::AssignmentMethod::Random, 1);
    const double lt = geometry::totalTravel3d(ball, onSurface.points, least);
    const double rt = geometry::totalTravel3d(ball, onSurface.points, random);

    const sim::SceneDef jump = meshJumpScene(mesh, n);
    std::uint64_t coldHash = 0, warmHash = 0;
    const bench::Timing cold =
        bench::medianTiming(opts.repetitions, [&] { coldHash = jumpToArrival(jump, opts.threads, nullptr); });
    auto cache = std::make_shared<sim::TargetCache>();
    jumpToArrival(jump, opts.threads, cache);
    const bench::Timing warm =
        bench::medianTiming(opts.repetitions, [&] { warmHash = jumpToArrival(jump, opts.threads, cache); });
    const sim::TargetCache::Stats cs = cache->stats();

    std::printf("mesh: %zu triangles read in %.3f s\n", mesh.triangles.size(), read);
    std::printf("sampler construction: surface %.3f s (cpu %.3f s), volume %.3f s (cpu %.3f s)\n", ps.wall,
                ps.cpu, pv.wall, pv.cpu);
    std::printf("surface: %zu points in %.3f s (cpu %.3f s)\n", n, s.wall, s.cpu);
    std::printf("volume: %zu points in %.3f s (cpu %.3f s)\n", n, w.wall, w.cpu);
    std::printf("assign3d: %.3f s (cpu %.3f s), travel %.1f vs random %.1f (%.1f%% less)\n", a.wall, a.cpu, lt,
                rt, 100.0 * (1.0 - lt / rt));
    std::printf(
        "jump to arrival (step %lld, %d threads): cold %.3f s (cpu %.3f s), warm cache %.3f s (cpu %.3f s), "
        "%s bits; cache %zu mesh-sample and %zu assign3d hits, %.1f MB held\n",
        static_cast<long long>(jump.keyframes[0].arrival), opts.threads, cold.wall, cold.cpu, warm.wall,
        warm.cpu, coldHash == warmHash ? "same" : "DIFFERENT", cs.meshSampleHits, cs.assign3dHits,
        static_cast<double>(cs.bytes) / 1e6);
    std::printf(
        "{\"case\":\"mesh_sampling\",\"triangles\":%zu,\"points\":%zu,\"read_s\":%.4f,\"surface_s\":%.4f,"
        "\"volume_s\":%.4f,\"assign_s\":%.4f,\"travel_reduction\":%.4f,\"cold_jump_s\":%.4f,"
        "\"warm_jump_s\":%.4f,\"same_bits\":%s}\n",
        mesh.triangles.size(), n, read, s.wall, w.wall, a.wall, 1.0 - lt / rt, cold.wall, warm.wall,
        coldHash == warmHash ? "true" : "false");
    return 0;
}

} // namespace

KEYSWARM_BENCH(mesh_sampling, "blue-noise points on and in a 100k-triangle mesh, 3D least travel", runMeshSamplingBench);
