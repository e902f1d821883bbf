// The integration stage, per chunk of kChunk particles: the fused one-pass kernel
// (fused_kernel.h) where it applies, else F_i into chunk-local accumulators (forces.h) and one
// integration kernel (integrator.h); then the smoothness histogram and obstacle entries of
// travelling particles while the chunk is in cache.

#include "sim/world_impl.h"

#include "base/rng.h"
#include "sim/forces.h"
#include "sim/fused_kernel.h"
#include "sim/integrator.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace ks::sim {

namespace {

template <FusedDrag Drag, bool Turb, bool TurbFirst>
struct FreeKernel
{
    template <class... Args>
    [[gnu::always_inline]] static void run(const FusedForces& f, Args... args)
    {
        integrateFused<Drag, Turb, TurbFirst, false, false, false>(f, args...);
    }
};

// The fused travel kernel with or without the smoothness bins and the arrive-at-rest term.
template <bool Bins, bool Rest>
struct FusedTravel
{
    template <FusedDrag Drag, bool Turb, bool TurbFirst>
    struct Kernel
    {
        template <class... Args>
        [[gnu::always_inline]] static void run(const FusedForces& f, Args... args)
        {
            integrateFused<Drag, Turb, TurbFirst, true, Bins, Rest>(f, args...);
        }
    };

    template <class... Args>
    [[gnu::always_inline]] static void run(const FusedForces& f, Args... args)
    {
        dispatchFused<Kernel>(f, args...);
    }
};

// integrateTravel with the chunk's flags as template arguments.
template <bool Detour, bool Bins, bool Rest>
struct PassTravel
{
    template <class... Args>
    [[gnu::always_inline]] static void run(Args... args)
    {
        integrateTravel<Detour, Bins, Rest>(args...);
    }
};

// Kernel<flags...>::run(args...) with the run-time flags as template arguments.
template <template <bool...> class Kernel, bool... Fixed, std::size_t N, class... Args>
[[gnu::always_inline]] inline void dispatchFlags(const std::array<bool, N>& flags, Args&&... args)
{
    if constexpr (sizeof...(Fixed) == N)
        Kernel<Fixed...>::run(args...);
    else if (flags[sizeof...(Fixed)])
        dispatchFlags<Kernel, Fixed..., true>(flags, args...);
    else
        dispatchFlags<Kernel, Fixed..., false>(flags, args...);
}

} // namespace

KS_SIM_CLONES void World::Impl::integrate(std::size_t b, std::size_t e, std::int64_t k, const float constAccel[3],
                                         const FusedForces* fused, StatsSlice& slice)
{
    const bool obst = !obstacles.empty();
    const float hf = static_cast<float>(h);
    // The chunks whose particles enter the smoothness histogram (integrator.h).
    const std::size_t stride = smoothnessChunkStride(p.size());
    auto sampled = [stride](std::size_t cb) { return (cb / kChunk) % stride == 0; };
    // The smoothness bins of a sampled chunk driven by one travelling keyframe (-1 for its free
    // particles), counted into four interleaved copies of the histogram so that consecutive
    // particles, mostly in the same bin, do not wait on each other's increment (integer counts: the
    // same sums in any order).
    auto countBins = [&](std::uint16_t only, const std::int32_t* bins, std::size_t n) {
        std::vector<std::uint32_t>& counts = slice.binCounts[only - 1];
        if (counts.empty())
            counts.assign(StatsSlice::kCopies * StatsSlice::kStride, 0);
        std::uint32_t* __restrict c = counts.data();
        constexpr std::size_t S = StatsSlice::kStride;
        std::size_t i = 0;
        for (; i + 4 <= n; i += 4) {
            ++c[static_cast<std::size_t>(bins[i] + 1)];
            ++c[S + static_cast<std::size_t>(bins[i + 1] + 1)];
            ++c[2 * S + static_cast<std::size_t>(bins[i + 2] + 1)];
            ++c[3 * S + static_cast<std::size_t>(bins[i + 3] + 1)];
        }
        for (; i < n; ++i)
            ++c[static_cast<std::size_t>(bins[i] + 1)];
    };
    // The particles of a travelling keyframe's chunks that ended inside an obstacle.
    auto countEntries = [&](std::uint16_t only, const std::uint16_t* dr, const float* x, const float* y, const float* z,
                            std::size_t n) {
        if (obst)
            for (std::size_t j = 0; j < n; ++j)
                if (dr[j] != 0 && insideAnyObstacle(x[j], y[j], z[j]))
                    ++slice.obstacleEntries[only - 1];
    };
    // The chunks from cb on, up to e, that share cb's summary and are all outside the sample: one
    // call of the fused kernel for all of them keeps its per-call set-up (the broadcast turbulence
    // constants) off the per-chunk cost.
    auto runOf = [&](std::size_t cb, bool free) {
        std::size_t ce = cb + kChunk;
        while (ce < e && chunkSlot[ce / kChunk] == chunkSlot[cb / kChunk] && (free || !sampled(ce)))
            ce += kChunk;
        return std::min(ce, e) - cb;
    };
    for (std::size_t cb = b, n = 0; cb < e; cb += n) {
        n = std::min(kChunk, e - cb);
        float* __restrict x = p.x().data() + cb;
        float* __restrict y = p.y().data() + cb;
        float* __restrict z = p.z().data() + cb;
        float* __restrict vx = p.vx().data() + cb;
        float* __restrict vy = p.vy().data() + cb;
        float* __restrict vz = p.vz().data() + cb;
        float* __restrict age = p.age.data() + cb;
        const std::uint16_t* dr = drive.data() + cb;
        const float* __restrict r = rs.data() + cb;
        const float* __restrict px = tx.data() + cb;
        const float* __restrict py = ty.data() + cb;
        const float* __restrict pz = tz.data() + cb;
        alignas(64) std::int32_t bins[kChunk];

        // Which keyframes drive this chunk: none (0), exactly one (its slot) or several (kMixed).
        const std::uint16_t summary = chunkSlot[cb / kChunk];
        const std::uint16_t only = summary == kMixed ? 0 : summary;
        const bool mixed = summary == kMixed;

        // The common case in one pass (fused_kernel.h): free, or one travelling keyframe without
        // plausibility detours.
        if (fused && summary == 0) {
            n = runOf(cb, true);
            dispatchFused<FreeKernel>(*fused, x, y, z, vx, vy, vz, age, r, px, py, pz, bins, n, hf, slots[0]);
            continue;
        }
        const bool rest = slots[only].cv != 0.0f;
        if (fused && !mixed && slots[only].mode == SlotMode::Travel && !slots[only].detour) {
            if (!sampled(cb))
                n = runOf(cb, false);
            dispatchFlags<FusedTravel>(std::array{sampled(cb), rest}, *fused, x, y, z, vx, vy, vz, age, r, px, py, pz,
                                       bins, n, hf, slots[only]);
            if (sampled(cb))
                countBins(only, bins, n);
            countEntries(only, dr, x, y, z, n);
            continue;
        }

        // A chunk every particle of which one keyframe holds: no forces (they are off while held),
        // nothing for the smoothness histogram (it counts travel).
        if (!mixed && only != 0 && slots[only].mode == SlotMode::Hold &&
            std::all_of(dr, dr + n, [only](std::uint16_t d) { return d == only; })) {
            integrateHold(x, y, z, vx, vy, vz, age, px, py, pz, p.id.data() + cb, n, hf, slots[only], def.seed, k);
            continue;
        }

        alignas(64) float ax[kChunk], ay[kChunk], az[kChunk];
        for (std::size_t i = 0; i < n; ++i) {
            ax[i] = constAccel[0];
            ay[i] = constAccel[1];
            az[i] = constAccel[2];
        }
        accumulateForces(activeForces(), h, k, noise.data(), x, y, z, vx, vy, vz, age, n, ax, ay, az);
        if (summary == 0) {
            integrateFree(x, y, z, vx, vy, vz, age, ax, ay, az, n, hf);
            continue;
        }
        const float* __restrict dx = pathDx.data() + cb;
        const float* __restrict dy = pathDy.data() + cb;
        const float* __restrict dz = pathDz.data() + cb;
        if (!mixed && slots[only].mode == SlotMode::Travel) {
            // One travelling keyframe: the kernel writes the smoothness bins of a sampled chunk.
            dispatchFlags<PassTravel>(std::array{slots[only].detour, sampled(cb), rest}, x, y, z, vx, vy, vz, age, ax, ay,
                                      az, r, px, py, pz, dx, dy, dz, dr, bins, n, hf, slots[only]);
            if (sampled(cb))
                countBins(only, bins, n);
            countEntries(only, dr, x, y, z, n);
            continue;
        }
        const bool counted = sampled(cb);
        {
            // The velocities before the step, for the smoothness figure |dv| / |v| of driven
            // particles in a sampled chunk.
            alignas(64) float ovx[kChunk], ovy[kChunk], ovz[kChunk];
            if (counted) {
                std::memcpy(ovx, vx, n * sizeof(float));
                std::memcpy(ovy, vy, n * sizeof(float));
                std::memcpy(ovz, vz, n * sizeof(float));
            }
            // General case: several keyframes and/or holding particles in this chunk.
            for (std::size_t i = 0; i < n; ++i) {
                const SlotParams& sp = slots[dr[i]];
                float a[3] = {ax[i], ay[i], az[i]};
                if (sp.mode == SlotMode::Travel) {
                    const float w = sp.s * r[i];
                    a[0] = w * (a[0] + dx[i]) + (px[i] - x[i] - sp.nh * vx[i]) * sp.c2 + sp.cv * vx[i];
                    a[1] = w * (a[1] + dy[i]) + (py[i] - y[i] - sp.nh * vy[i]) * sp.c2 + sp.cv * vy[i];
                    a[2] = w * (a[2] + dz[i]) + (pz[i] - z[i] - sp.nh * vz[i]) * sp.c2 + sp.cv * vz[i];
                } else if (sp.mode == SlotMode::Hold) {
                    // Damped spring to the target; external forces are off while held.
                    a[0] = -sp.stiffness * (x[i] - px[i]) - sp.damping * vx[i];
                    a[1] = -sp.stiffness * (y[i] - py[i]) - sp.damping * vy[i];
                    a[2] = -sp.stiffness * (z[i] - pz[i]) - sp.damping * vz[i];
                    if (sp.jitter > 0.0f) {
                        const std::uint32_t id = p.id[cb + i];
                        for (int c = 0; c < 3; ++c)
                            a[c] += sp.jitter * (2.0f * uniformFloat(randomBits(def.seed, id, RandomPurpose::HoldJitter,
                                                                                std::uint64_t(k) * 3 + std::uint64_t(c))) - 1.0f);
                    }
                }
                vx[i] += hf * a[0];
                vy[i] += hf * a[1];
                vz[i] += hf * a[2];
                x[i] += hf * vx[i];
                y[i] += hf * vy[i];
                z[i] += hf * vz[i];
                age[i] += hf;
            }
            if (counted)
                for (std::size_t i = 0; i < n; ++i)
                    bins[i] = velocityBin(ovx[i], ovy[i], ovz[i], vx[i], vy[i], vz[i]);
        }
        // The smoothness histogram and obstacle entries of travelling particles, counted here while
        // the chunk is in cache (collide() never moves a travelling particle).
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint16_t d = dr[i];
            if (d == 0 || slots[d].mode != SlotMode::Travel)
                continue;
            if (counted && bins[i] >= 0) {
                std::vector<std::uint64_t>& hist = slice.velocityHistogram[d - 1];
                if (hist.empty())
                    hist.assign(KeyframeStats::kVelocityBins, 0);
                ++hist[static_cast<std::size_t>(bins[i])];
            }
            if (obst && insideAnyObstacle(x[i], y[i], z[i]))
                ++slice.obstacleEntries[d - 1];
        }
    }
}

} // namespace ks::sim
