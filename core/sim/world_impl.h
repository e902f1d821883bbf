#pragma once

// Private to keyswarm_sim (not installed): the World::Impl definition and the small types its member
// definitions share. The members are defined by stage (Box2D v3's solver.c split): world.cpp (setup,
// the step's orchestration, public API, save / restore), world_emission.cpp, keyframe_activation.cpp,
// keyframe_runtime.cpp (plan constants, blending, phases), density_plan.cpp, world_integrate.cpp (the
// integration stage; kernels in integrator.h, forces in forces.h), world_obstacles.cpp,
// world_plausibility.cpp and world_diagnostics.cpp.

#include "geometry/morph.h"
#include "geometry/volume.h"
#include "sim/curl_noise.h"
#include "sim/integrator.h"
#include "sim/target_cache.h"
#include "sim/thread_pool.h"
#include "sim/world.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ks::sim {

struct FusedForces;

// Chunk summary value: particles of several keyframes (or holding) share the chunk.
constexpr std::uint16_t kMixed = 0xffff;

/// One slice's share of a step's KeyframeStats counts. Integer counts, so the sum over slices is
/// the same for any partition and thread count.
struct StatsSlice
{
    std::vector<std::vector<std::uint64_t>> velocityHistogram; ///< per keyframe; empty until used
    std::vector<std::uint64_t> obstacleEntries;                ///< per keyframe
    /// Chunks driven by one keyframe count into kCopies interleaved histograms of kStride bins, bin
    /// b at b + 1 (0 takes the particles without a sample); per keyframe, empty until used.
    std::vector<std::vector<std::uint32_t>> binCounts;
    static constexpr std::size_t kCopies = 4;
    static constexpr std::size_t kStride = KeyframeStats::kVelocityBins + 1;
};

inline std::string at(const char* base, std::size_t i)
{
    return std::string(base) + "[" + std::to_string(i) + "]";
}

// An obstacle prepared for per-particle queries: bounds for a quick reject (a prism's z bounds are
// infinite), for polygons every edge of every ring (outer boundaries and holes), so the even-odd
// rule and the nearest edge need no triangulation, and for the 3D kinds the prepared volume.
struct ObstacleGeom
{
    bool circle = true;
    double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
    double minZ = 0.0, maxZ = 0.0;
    std::shared_ptr<const geometry::Volume> volume; // Sphere, Box, Mesh
    double cx = 0.0, cy = 0.0, radius = 0.0;
    std::vector<double> ax, ay, bx, by; // edges a -> b
    double restitution = 0.0;
    double friction = 0.0;
};

/// The enabled obstacle d prepared for per-particle queries (world_obstacles.cpp).
ObstacleGeom prepareObstacle(const ObstacleDef& d);

struct World::Impl
{
    SceneDef def;
    double h = 0.0;
    std::int64_t step = 0;
    ParticleBuffer p;
    std::vector<KeyframeTargets> kf;
    std::vector<Snapshot> snaps;

    // Derived from kf (rebuilt on restore): who drives each particle and toward what.
    std::vector<std::uint16_t> drive;
    StreamVector<float> rs;         // r_i of the driving keyframe, 0 when free
    StreamVector<float> tx, ty, tz; // destination (density: the division's effective target)
    // Per chunk of kChunk particles: 0 all free, a slot when one keyframe drives all its driven
    // particles, kMixed otherwise. Valid for particles below summaryValid.
    std::vector<std::uint16_t> chunkSlot;
    std::size_t summaryValid = 0;

    std::vector<std::optional<CurlNoise>> noise; // per force
    // Issue 25: with an animated force, the forces as they are at the current step (forcesAtStep);
    // activeForces() is what the step's force functions read.
    bool forcesAnimated = false;
    std::vector<ForceDef> forcesNow;
    const std::vector<ForceDef>& activeForces() const { return forcesAnimated ? forcesNow : def.forces; }
    std::vector<SlotParams> slots;
    std::unique_ptr<ThreadPool> pool;
    bool fusedKernels = true; // WorldOptions::fusedKernels
    std::shared_ptr<TargetCache> targets; // WorldOptions::targets (may be null)
    StepHook hook;

    // Plausibility's path choice per particle (state, in the checkpoint): r_i (0 = the keyframe's
    // own r_i) and the detour acceleration, weighted like F_i.
    std::vector<float> pathR, pathDx, pathDy, pathDz;
    std::vector<KeyframeStats> stats;     // state, one per keyframe
    std::vector<KeyframeDiagnostics> diag; // derived from stats after every step
    std::vector<ObstacleGeom> obstacles;  // the enabled ones
    double obMinX = 0.0, obMinY = 0.0, obMaxX = 0.0, obMaxY = 0.0, obMinZ = 0.0, obMaxZ = 0.0;
    std::vector<double> targetSize; // per keyframe: L, the diagonal of its destinations' bounds
    // Morph keyframes (paper §5): the morph per keyframe (null otherwise) and, per particle, its
    // destination as a MorphAnchor. Derived from the def and kf, rebuilt on restore.
    std::vector<std::shared_ptr<const geometry::Morph>> morphs;
    std::vector<geometry::MorphAnchor> anchorOf;
    // Scratch of one plausibility evaluation, indexed by position in the evaluated list.
    std::vector<std::uint32_t> evalList;
    std::vector<double> evalG;
    std::vector<std::uint8_t> evalAttempts, evalReplaced;

    explicit Impl(SceneDef d) : def(std::move(d)) {}

    void init();
    void rebuildDerived();
    void emit(std::int64_t k);
    /// A source's birth values at the emission step (its keyed velocity, colour, size; issue 25).
    struct SourceLook
    {
        Vec3 velocity;
        Vec4 color;
        double size;
        double colorJitter, sizeJitter, velocityJitter, positionJitter;
    };
    void spawn(const SourceDef& s, const SourceLook& look, std::uint64_t j, std::size_t index);
    void recordSnapshots(std::int64_t k);
    void activate(std::size_t index);
    /// ShapeSampler(shape).sample(...), geometry::assign(...), MeshSampler(mesh, fill).sample(...)
    /// and geometry::assign3d(...), through `targets` when set.
    std::vector<geometry::Point> sampleShape(const geometry::Shape& shape, std::size_t count,
                                             geometry::SamplingMethod method, std::uint64_t seed) const;
    std::vector<std::uint32_t> assignTargets(std::span<const geometry::Point> sources,
                                             std::span<const geometry::Point> destinations,
                                             geometry::AssignmentMethod method, std::uint64_t seed) const;
    geometry::MeshSamples sampleMesh(const geometry::Mesh& mesh, geometry::MeshFill fill, std::size_t count,
                                     std::uint64_t seed) const;
    std::vector<std::uint32_t> assignTargets3d(std::span<const geometry::Point3> sources,
                                               std::span<const geometry::Point3> destinations,
                                               geometry::AssignmentMethod method, std::uint64_t seed) const;
    /// geometry::Morph(source, target, def), through `targets` when set.
    std::shared_ptr<const geometry::Morph> buildMorph(const geometry::Shape& source,
                                                      const geometry::Shape& target,
                                                      const geometry::MorphDef& def) const;
    std::vector<std::uint32_t> select(const KeyframeDef& k) const;
    void claim(std::size_t index, const std::vector<std::uint32_t>& selected);
    void release(std::size_t index, std::int64_t k);
    void planDensity(std::size_t index, std::int64_t k);
    void integrate(std::size_t b, std::size_t e, std::int64_t k, const float constAccel[3], const FusedForces* fused,
                   StatsSlice& slice);
    void blendAttributes(std::size_t index, std::int64_t k);
    void doStep();
    void advancePhases();
    void summarize();
    SlotParams travelParams(const KeyframeDef& d, std::int64_t k) const;
    bool insideAnyObstacle(double x, double y, double z) const;
    void collide(std::size_t b, std::size_t e);
    void evaluatePaths(std::size_t index, std::int64_t k);
    void evaluateBlock(std::size_t index, std::int64_t k, std::int64_t window, std::uint64_t evaluation,
                       const std::vector<SlotParams>& sp, const std::vector<std::array<float, 3>>& accel,
                       const std::vector<std::vector<std::optional<CurlNoise>>>& noiseAt,
                       const std::vector<std::optional<FusedForces>>& fusedAt,
                       const std::vector<std::vector<ForceDef>>& forcesAt, std::size_t lo, std::size_t hi);
    void mergeStats(const StatsSlice& slice);
    void refreshDiagnostics();
    void computeTargetSize(std::size_t index);
    void resetStats();
    void prepareMorph(std::size_t index);
    float rOf(std::size_t index, std::uint32_t particle) const;
};

} // namespace ks::sim
