#pragma once

// Private to keyswarm_sim (not installed): the World::Impl definition and the small types and hot-loop
// helpers its member definitions share. The members are defined by job in world.cpp (setup, emission,
// activation, step), world_obstacles.cpp, world_plausibility.cpp and world_diagnostics.cpp.

#include "geometry/morph.h"
#include "sim/curl_noise.h"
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

// The step loops are built for AVX2 and baseline x86-64 and picked at load time; see curl_noise.cpp
// for why both give bit-identical results.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define KS_SIM_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define KS_SIM_CLONES
#endif

// Particles are stepped in chunks whose force accumulators fit in L1; each force is a separate
// vectorised pass over the chunk (STYLE §4: forces as pure functions over spans).
constexpr std::size_t kChunk = 512;

enum class SlotMode : std::uint8_t { Free, Travel, Hold };

// Chunk summary value: particles of several keyframes (or holding) share the chunk.
constexpr std::uint16_t kMixed = 0xffff;

/// One slice's share of a step's KeyframeStats counts. Integer counts, so the sum over slices is
/// the same for any partition and thread count.
struct StatsSlice
{
    std::vector<std::vector<std::uint64_t>> velocityHistogram; ///< per keyframe; empty until used
    std::vector<std::uint64_t> obstacleEntries;                ///< per keyframe
};

// Per-step constants of one driving keyframe (slot = keyframe index + 1; slot 0 = free).
struct SlotParams
{
    SlotMode mode = SlotMode::Free;
    float s = 1.0f;     // the paper's s_i at the end of this step
    float nh = 0.0f;    // N h
    float c2 = 0.0f;    // 2 / (h^2 N (N + 1)), or the position gain of the arrive-at-rest plan
    float cv = 0.0f;    // velocity gain of the arrive-at-rest plan, a_key += cv v (0 otherwise)
    float stiffness = 0.0f;
    float damping = 0.0f;
    float jitter = 0.0f;
    bool detour = false; // Travel: plausibility may have chosen per-particle detours (pathDx/y/z)
};

inline std::string at(const char* base, std::size_t i)
{
    return std::string(base) + "[" + std::to_string(i) + "]";
}

// Paper §3 / DESIGN §3.1, one keyframe: a = r_i s_i F_i + a_key with the discrete-exact
// a_key = (p_n - x_i - N h v_i) / (h^2 N (N + 1) / 2), N the steps left; particles of the chunk that
// the keyframe does not drive (r = 0) get plain F_i.
template <bool Detour>
[[gnu::always_inline]] inline void integrateTravel(float* __restrict x, float* __restrict y, float* __restrict z, float* __restrict vx,
                     float* __restrict vy, float* __restrict vz, float* __restrict age, const float* __restrict ax,
                     const float* __restrict ay, const float* __restrict az, const float* __restrict r,
                     const float* __restrict px, const float* __restrict py, const float* __restrict pz,
                     const float* __restrict dx, const float* __restrict dy, const float* __restrict dz,
                     std::size_t n, float hf, SlotParams sp)
{
    for (std::size_t i = 0; i < n; ++i) {
        const bool on = r[i] > 0.0f;
        const float w = on ? sp.s * r[i] : 1.0f;
        const float c = on ? sp.c2 : 0.0f;
        const float cv = on ? sp.cv : 0.0f;
        const float kx = (px[i] - x[i] - sp.nh * vx[i]) * c + cv * vx[i];
        const float ky = (py[i] - y[i] - sp.nh * vy[i]) * c + cv * vy[i];
        const float kz = (pz[i] - z[i] - sp.nh * vz[i]) * c + cv * vz[i];
        // The detour (plausibility, 0 unless chosen) is weighted like F_i: gone on the last step.
        // Without detours the arrays are not read at all: at 1M particles the step is memory-bound.
        vx[i] += hf * (w * (ax[i] + (Detour ? dx[i] : 0.0f)) + kx);
        vy[i] += hf * (w * (ay[i] + (Detour ? dy[i] : 0.0f)) + ky);
        vz[i] += hf * (w * (az[i] + (Detour ? dz[i] : 0.0f)) + kz);
        x[i] += hf * vx[i];
        y[i] += hf * vy[i];
        z[i] += hf * vz[i];
        age[i] += hf;
    }
}

// An obstacle prepared for per-particle queries: bounds for a quick reject and, for polygons,
// every edge of every ring (outer boundaries and holes), so the even-odd rule and the nearest edge
// need no triangulation.
struct ObstacleGeom
{
    bool circle = true;
    double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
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
    std::vector<float> rs;         // r_i of the driving keyframe, 0 when free
    std::vector<float> tx, ty, tz; // destination (density: the division's effective target)
    // Per chunk of kChunk particles: 0 all free, a slot when one keyframe drives all its driven
    // particles, kMixed otherwise. Valid for particles below summaryValid.
    std::vector<std::uint16_t> chunkSlot;
    std::size_t summaryValid = 0;

    std::vector<std::optional<CurlNoise>> noise; // per force
    std::vector<SlotParams> slots;
    std::unique_ptr<ThreadPool> pool;
    StepHook hook;

    // Plausibility's path choice per particle (state, in the checkpoint): r_i (0 = the keyframe's
    // own r_i) and the detour acceleration, weighted like F_i.
    std::vector<float> pathR, pathDx, pathDy, pathDz;
    std::vector<KeyframeStats> stats;     // state, one per keyframe
    std::vector<KeyframeDiagnostics> diag; // derived from stats after every step
    std::vector<ObstacleGeom> obstacles;  // the enabled ones
    double obMinX = 0.0, obMinY = 0.0, obMaxX = 0.0, obMaxY = 0.0;
    std::vector<double> targetSize; // per keyframe: L, the diagonal of its destinations' bounds
    // Morph keyframes (paper §5): the morph per keyframe (null otherwise) and, per particle, its
    // destination as a MorphAnchor. Derived from the def and kf, rebuilt on restore.
    std::vector<std::unique_ptr<geometry::Morph>> morphs;
    std::vector<geometry::MorphAnchor> anchorOf;
    // Scratch of one plausibility evaluation, indexed by position in the evaluated list.
    std::vector<std::uint32_t> evalList;
    std::vector<double> evalLogG;
    std::vector<std::uint8_t> evalAttempts, evalReplaced;

    explicit Impl(SceneDef d) : def(std::move(d)) {}

    void init();
    void rebuildDerived();
    void emit(std::int64_t k);
    void spawn(const SourceDef& s, std::uint64_t j, std::size_t index);
    void recordSnapshots(std::int64_t k);
    void activate(std::size_t index);
    std::vector<std::uint32_t> select(const KeyframeDef& k) const;
    void claim(std::size_t index, const std::vector<std::uint32_t>& selected);
    void release(std::size_t index, std::int64_t k);
    void planDensity(std::size_t index, std::int64_t k);
    void integrate(std::size_t b, std::size_t e, std::int64_t k, const float constAccel[3], StatsSlice& slice);
    void applyForces(std::size_t b, std::size_t n, std::int64_t k, float* ax, float* ay, float* az) const;
    void blendAttributes(std::size_t index, std::int64_t k);
    void doStep();
    void summarize();
    void applyForcesAt(std::int64_t k, const std::optional<CurlNoise>* noises, const float* x, const float* y,
                       const float* z, const float* vx, const float* vy, const float* vz, const float* age,
                       std::size_t n, float* ax, float* ay, float* az) const;
    void constantAccel(std::int64_t k, float out[3]) const;
    SlotParams travelParams(const KeyframeDef& d, std::int64_t k) const;
    bool insideAnyObstacle(double x, double y) const;
    void collide(std::size_t b, std::size_t e);
    void evaluatePaths(std::size_t index, std::int64_t k);
    void evaluateBlock(std::size_t index, std::int64_t k, std::int64_t window, std::uint64_t evaluation,
                       const std::vector<SlotParams>& sp, const std::vector<std::array<float, 3>>& accel,
                       const std::vector<std::vector<std::optional<CurlNoise>>>& noiseAt, std::size_t lo,
                       std::size_t hi);
    void mergeStats(const StatsSlice& slice);
    void refreshDiagnostics();
    void computeTargetSize(std::size_t index);
    void resetStats();
    void prepareMorph(std::size_t index);
    float rOf(std::size_t index, std::uint32_t particle) const;
};

} // namespace ks::sim
