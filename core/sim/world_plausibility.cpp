#include "sim/world_impl.h"

#include "base/interrupt.h"
#include "base/rng.h"
#include "geometry/morph.h"
#include "sim/candidate_kernel.h"
#include "sim/curl_noise.h"
#include "sim/forces.h"
#include "sim/thread_pool.h"
#include "sim/weight.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>

namespace ks::sim {

namespace {

template <FusedDrag Drag, bool Turb, bool TurbFirst>
struct CandidateStep
{
    template <class... Args>
    [[gnu::always_inline]] static void run(const FusedForces& f, Args... args)
    {
        stepCandidatesFused<Drag, Turb, TurbFirst>(f, args...);
    }
};

template <FusedDrag Drag, bool Turb, bool TurbFirst>
struct CandidateForces
{
    template <class... Args>
    [[gnu::always_inline]] static void run(const FusedForces& f, Args... args)
    {
        fusedAccelerations<Drag, Turb, TurbFirst>(f, args...);
    }
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Plausibility (paper §6, DESIGN §3.4)

void World::Impl::prepareMorph(std::size_t index)
{
    // The boundary-to-boundary morph of a Shape keyframe with a source shape (paper §5, DESIGN
    // §3.3): each driven particle's destination becomes an anchor that morph.carry() moves along
    // B(t), its temporary target for plausibility's hs.
    const KeyframeDef& d = def.keyframes[index];
    const KeyframeTargets& t = kf[index];
    if (!morphs[index]) {
        try {
            morphs[index] = buildMorph(*d.target.morphSource, d.target.shape, d.target.morph);
        } catch (const base::Interrupted&) {
            throw;
        } catch (const std::exception& e) {
            throw ValidationError(at("keyframes", index) + ".target.morphSource", e.what());
        }
    }
    anchorOf.resize(p.size());
    for (std::size_t c = 0; c < t.particles.size(); ++c)
        anchorOf[t.particles[c]] = morphs[index]->anchor({t.tx[c], t.ty[c]});
}

void World::Impl::evaluatePaths(std::size_t index, std::int64_t k)
{
    const KeyframeDef& d = def.keyframes[index];
    const PlausibilityDef& pd = d.plausibility;
    const KeyframeTargets& t = kf[index];
    const auto slot = static_cast<std::uint16_t>(index + 1);
    evalList.clear();
    for (const std::uint32_t i : t.particles)
        if (drive[i] == slot)
            evalList.push_back(i);
    if (evalList.empty())
        return;
    const std::int64_t left = d.arrival - k;
    const std::int64_t window = pd.window == 0 ? left : std::min(pd.window, left);
    const auto evaluation = static_cast<std::uint64_t>((k - d.activation) / pd.cadence);

    // What the real steps k .. k + window - 1 will use, so a candidate follows the same math.
    // The turbulence at each window step's time: one copy advanced step by step, kept per step only
    // where the pass-based path needs it.
    std::vector<SlotParams> sp(static_cast<std::size_t>(window));
    std::vector<std::array<float, 3>> accel(sp.size());
    std::vector<std::vector<std::optional<CurlNoise>>> noiseAt(sp.size());
    std::vector<std::optional<FusedForces>> fusedAt(sp.size());
    std::vector<std::optional<CurlNoise>> noiseNow = noise;
    // Animated forces (issue 25): their values at each window step.
    std::vector<std::vector<ForceDef>> forcesAt(forcesAnimated ? sp.size() : 0);
    for (std::size_t j = 0; j < sp.size(); ++j) {
        const std::int64_t kj = k + static_cast<std::int64_t>(j);
        sp[j] = travelParams(d, kj);
        if (forcesAnimated)
            forcesAtStep(def.forces, kj, forcesAt[j]);
        const std::vector<ForceDef>& forcesJ = forcesAnimated ? forcesAt[j] : def.forces;
        constantAcceleration(forcesJ, kj, accel[j].data());
        setNoisesAtStep(def.forces, kj, h, noiseNow.data());
        if (fusedKernels)
            fusedAt[j] = fusedForcesOf(forcesJ, noiseNow, kj, h, accel[j].data());
        if (!fusedAt[j])
            noiseAt[j] = noiseNow;
    }
    const std::size_t m = evalList.size();
    evalG.resize(m); // every entry is written by its block
    evalAttempts.resize(m);
    evalReplaced.resize(m);
    // Blocks of kChunk / maxAttempts particles (each with all its candidates): a pure function of
    // the list, so any thread count gives the same choices.
    const std::size_t perBlock = kChunk / static_cast<std::size_t>(pd.maxAttempts);
    pool->parallelFor(m, perBlock, [&](std::size_t lo, std::size_t hi) {
        for (std::size_t b = lo; b < hi && !base::interruptRequested(); b += perBlock)
            evaluateBlock(index, k, window, evaluation, sp, accel, noiseAt, fusedAt, forcesAt, b,
                          std::min(hi, b + perBlock));
    });
    // One evaluation can be minutes of candidate paths (10k obstacles): stop between blocks.
    base::throwIfInterrupted();

    // In locals, so the sum of g (serial, in particle order: the same bits for any thread count) runs
    // in a register rather than through the stats in memory.
    KeyframeStats& st = stats[index];
    double gSum = st.gSum;
    double gMin = st.evaluations == 0 ? evalG[0] : st.gMin;
    std::uint64_t candidates = 0, replacements = 0;
    int maxUsed = st.maxAttemptsUsed;
    for (std::size_t c = 0; c < m; ++c) {
        gSum += evalG[c];
        gMin = std::min(gMin, evalG[c]);
        candidates += evalAttempts[c];
        replacements += evalReplaced[c];
        maxUsed = std::max<int>(maxUsed, evalAttempts[c]);
    }
    st.gSum = gSum;
    st.gMin = gMin;
    st.candidates += candidates;
    st.replacements += replacements;
    st.maxAttemptsUsed = maxUsed;
    st.evaluations += m;
}

// Simulates every candidate of the particles evalList[lo, hi) over `window` steps, candidates
// side by side in one SoA chunk (lane = candidate * count + particle), scores them and keeps the
// choice. Each step is the real step's math: a = r (s F_i + s detour) + a_key, semi-implicit Euler.
//   log g = -|x_W - p|^2 / (2 (sigmaD L)^2)                      g(d)
//           - c sum_steps |v_c - v_p| / |v_p|                     g(v)  (|v_p| < 1e-3 skipped)
//           - k mean_steps |x - T(t)|^2 / L^2                     hs    (morph keyframes, 3D)
//   and -inf when any step ends inside an obstacle               hc    (viability)
KS_SIM_CLONES void World::Impl::evaluateBlock(std::size_t index, std::int64_t k, std::int64_t window,
                                              std::uint64_t evaluation, const std::vector<SlotParams>& sp,
                                              const std::vector<std::array<float, 3>>& accel,
                                              const std::vector<std::vector<std::optional<CurlNoise>>>& noiseAt,
                                              const std::vector<std::optional<FusedForces>>& fusedAt,
                                              const std::vector<std::vector<ForceDef>>& forcesAt, std::size_t lo,
                                              std::size_t hi)
{
    const KeyframeDef& d = def.keyframes[index];
    const PlausibilityDef& pd = d.plausibility;
    const auto cands = static_cast<std::size_t>(pd.maxAttempts);
    const std::size_t cnt = hi - lo;
    const std::size_t lanes = cnt * cands;
    const float hf = static_cast<float>(h);
    alignas(64) float x[kChunk], y[kChunk], z[kChunk], vx[kChunk], vy[kChunk], vz[kChunk], age[kChunk];
    alignas(64) float r[kChunk], dx[kChunk], dy[kChunk], dz[kChunk], px[kChunk], py[kChunk], pz[kChunk];
    alignas(64) float ax[kChunk], ay[kChunk], az[kChunk], rough[kChunk];
    alignas(64) float near[kChunk];
    alignas(64) std::uint8_t hit[kChunk];
    const geometry::Morph* morph = morphs[index].get();
    // The temporary targets T(t) at the end of every step of the window, per particle.
    // A morph's shapes lie in the plane z = target.z, so T(t) does too; hs measures in 3D.
    std::vector<float> mtx, mty;
    const auto mtz = static_cast<float>(d.target.z);
    if (morph) {
        mtx.resize(static_cast<std::size_t>(window) * cnt);
        mty.resize(mtx.size());
        const double span = static_cast<double>(d.arrival - d.activation);
        for (std::size_t j = 0; j < static_cast<std::size_t>(window); ++j) {
            const double u = static_cast<double>(k + static_cast<std::int64_t>(j) + 1 - d.activation) / span;
            for (std::size_t q = 0; q < cnt; ++q) {
                const geometry::Point c = morph->carry(anchorOf[evalList[lo + q]], u);
                mtx[j * cnt + q] = static_cast<float>(c.x());
                mty[j * cnt + q] = static_cast<float>(c.y());
            }
        }
    }
    const std::uint64_t keyed = static_cast<std::uint64_t>(d.id) << 40 ^ evaluation << 8;
    std::uint64_t streams[kChunk];
    for (std::size_t q = 0; q < cnt; ++q)
        streams[q] = randomStream(def.seed, p.id[evalList[lo + q]], RandomPurpose::Plausibility);
    const auto detour = static_cast<float>(pd.detour);
    // Every candidate starts from the particle's state: gathered once (an array at a time, so the
    // loop keeps its pointers in registers), then copied to the other candidates' lanes.
    const std::uint32_t* __restrict list = evalList.data() + lo;
    auto gather = [&](float* __restrict out, const float* __restrict in) {
        for (std::size_t q = 0; q < cnt; ++q)
            out[q] = in[list[q]];
        for (std::size_t c = 1; c < cands; ++c)
            std::copy_n(out, cnt, out + c * cnt);
    };
    gather(x, p.x().data());
    gather(y, p.y().data());
    gather(z, p.z().data());
    gather(vx, p.vx().data());
    gather(vy, p.vy().data());
    gather(vz, p.vz().data());
    gather(age, p.age.data());
    gather(px, tx.data());
    gather(py, ty.data());
    gather(pz, tz.data());
    std::fill_n(rough, lanes, 0.0f);
    std::fill_n(near, lanes, 0.0f);
    std::fill_n(hit, lanes, std::uint8_t{0});
    // The current path first: it is accepted unless a later candidate beats it.
    for (std::size_t q = 0; q < cnt; ++q) {
        const std::uint32_t i = evalList[lo + q];
        r[q] = rs[i];
        dx[q] = pathDx[i];
        dy[q] = pathDy[i];
        dz[q] = pathDz[i];
    }
    // The others: randomBits(seed, id, Plausibility, (keyframe, evaluation, candidate, axis)), in
    // loops of plain 64-bit integer and float arithmetic that vectorise. (bits >> 40) < 2^24, so
    // its conversion through 32 bits is exact: uniformFloat's value.
    const double spread = 1.0 - d.rMin;
    for (std::size_t c = 1; c < cands; ++c) {
        const std::uint64_t counter = keyed ^ (c << 2);
        float* __restrict rc = r + c * cnt;
        for (std::size_t q = 0; q < cnt; ++q) {
            const auto u = static_cast<float>(static_cast<std::uint32_t>(randomAt(streams[q], counter) >> 40)) * 0x1.0p-24f;
            rc[q] = static_cast<float>(1.0 - spread * static_cast<double>(u));
        }
        float* __restrict d3[3] = {dx + c * cnt, dy + c * cnt, dz + c * cnt};
        for (std::uint64_t a = 0; a < 3; ++a) {
            float* __restrict out = d3[a];
            if (detour > 0.0f)
                for (std::size_t q = 0; q < cnt; ++q) {
                    const auto u =
                        static_cast<float>(static_cast<std::uint32_t>(randomAt(streams[q], counter ^ (a + 1)) >> 40))
                        * 0x1.0p-24f;
                    out[q] = detour * (2.0f * u - 1.0f);
                }
            else
                for (std::size_t q = 0; q < cnt; ++q)
                    out[q] = 0.0f;
        }
    }
    const bool viability = pd.viability && !obstacles.empty();
    const CandidateLanes all{x, y, z, vx, vy, vz, age, r, px, py, pz, dx, dy, dz, rough};
    for (std::size_t j = 0; j < static_cast<std::size_t>(window); ++j) {
        const SlotParams s = sp[j];
        if (fusedAt[j] && j == 0) {
            // All candidates of a particle start from its state, so F_i of the first step is
            // computed once per particle and shared by its candidates' lanes.
            dispatchFused<CandidateForces>(*fusedAt[j], x, y, z, vx, vy, vz, ax, ay, az, cnt);
            for (std::size_t c = 0; c < cands; ++c)
                stepCandidatesWith(ax, ay, az, all + c * cnt, cnt, hf, s);
        } else if (fusedAt[j]) {
            // The common force set in one pass per lane (fused_kernel.h), the same expressions.
            dispatchFused<CandidateStep>(*fusedAt[j], all, lanes, hf, s);
        } else {
            for (std::size_t l = 0; l < lanes; ++l) {
                ax[l] = accel[j][0];
                ay[l] = accel[j][1];
                az[l] = accel[j][2];
            }
            accumulateForces(forcesAt.empty() ? def.forces : forcesAt[j], h, k + static_cast<std::int64_t>(j),
                             noiseAt[j].data(), x, y, z, vx, vy, vz,
                             age, lanes, ax, ay, az);
            stepCandidatesWith(ax, ay, az, all, lanes, hf, s);
        }
        if (viability)
            for (std::size_t l = 0; l < lanes; ++l)
                hit[l] |= static_cast<std::uint8_t>(insideAnyObstacle(x[l], y[l], z[l]));
        if (morph)
            for (std::size_t c = 0; c < cands; ++c)
                for (std::size_t q = 0; q < cnt; ++q) {
                    const std::size_t l = c * cnt + q;
                    const float ex = x[l] - mtx[j * cnt + q], ey = y[l] - mty[j * cnt + q], ez = z[l] - mtz;
                    near[l] += ex * ex + ey * ey + ez * ez;
                }
    }

    const double L = targetSize[index];
    const double inv2s2 = 1.0 / (2.0 * (pd.sigmaD * L) * (pd.sigmaD * L));
    const double logLevel = std::log(pd.level);
    const double logThreshold = std::log(pd.threshold);
    const double hsScale = morph ? pd.k / (L * L * static_cast<double>(window)) : 0.0;
    // log g of every lane in one loop (doubles, vectorised), then the choice per particle.
    alignas(64) double lg[kChunk];
    const double cg = pd.c;
    for (std::size_t l = 0; l < lanes; ++l) {
        const double ex = double(x[l]) - px[l], ey = double(y[l]) - py[l], ez = double(z[l]) - pz[l];
        const double v = -(ex * ex + ey * ey + ez * ez) * inv2s2 - cg * static_cast<double>(rough[l])
            - hsScale * static_cast<double>(near[l]);
        lg[l] = hit[l] ? -std::numeric_limits<double>::infinity() : v;
    }
    // Paper §6.1: the first candidate is accepted; a later one replaces it when
    // g(cand) / g(current) > threshold (in logs; 0 / 0 never replaces); stop at the level. A
    // particle's search is active while its current g is below the level (once it stops, its
    // current g no longer changes): candidate by candidate over all particles, without branches.
    alignas(64) double curLog[kChunk];
    alignas(64) std::uint8_t cur[kChunk], attempts[kChunk], replaced[kChunk];
    for (std::size_t q = 0; q < cnt; ++q) {
        curLog[q] = lg[q];
        cur[q] = 0;
        attempts[q] = 1;
        replaced[q] = 0;
    }
    for (std::size_t c = 1; c < cands; ++c)
        for (std::size_t q = 0; q < cnt; ++q) {
            const double cl = lg[c * cnt + q];
            const bool active = curLog[q] < logLevel;
            const bool take = active && cl - curLog[q] > logThreshold;
            attempts[q] += active;
            replaced[q] += take;
            cur[q] = take ? static_cast<std::uint8_t>(c) : cur[q];
            curLog[q] = take ? cl : curLog[q];
        }
    for (std::size_t q = 0; q < cnt; ++q) {
        const std::size_t l = cur[q] * cnt + q;
        const std::uint32_t i = evalList[lo + q];
        rs[i] = pathR[i] = r[l];
        pathDx[i] = dx[l];
        pathDy[i] = dy[l];
        pathDz[i] = dz[l];
        evalG[lo + q] = std::exp(curLog[q]); // here, in parallel; summed in order by evaluatePaths
        evalAttempts[lo + q] = attempts[q];
        evalReplaced[lo + q] = replaced[q];
    }
}

} // namespace ks::sim
