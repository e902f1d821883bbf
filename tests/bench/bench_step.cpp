// Case "step" (issues 2, 14): the engine's step against two references of the same physics, at
// 10k, 100k and 1M particles with gravity + drag + one-octave turbulence and one position keyframe
// active on every particle: a plain scalar one (AoS, one thread, std::cos) and a hand-written SoA
// loop with OpenMP threads and SIMD (simd_reference.h), measured in the same run.
// Beside the plain engine run, the same scene with the turbulence strength, frequency and speed
// animated (issue 25: linear ramps over the run, evaluated every step; the speed by its integral) and their ratio, which must stay >= 0.95.
// Case "step10m" (issue 14): the engine alone at 10M particles, same scene.

#include "bench_registry.h"
#include "sim_scenes.h"
#include "simd_reference.h"

#include "base/rng.h"
#include "sim/curl_noise.h"
#include "sim/weight.h"
#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace ks;

// The reference: array of structs, one thread, the paper's (s_i F_i + f_i) h written
// straightforwardly, the turbulence evaluated mode by mode with std::cos.
struct RefParticle
{
    float x, y, z, vx, vy, vz;
    float r, g, b, a, size, age;
    float tx, ty, tz, rScale;
};

class Reference
{
public:
    explicit Reference(const sim::SceneDef& def)
        : m_def(def)
    {
        // Same initial state as the engine (taken from a world at step 0).
        const sim::World w(def);
        const auto& p = w.particles();
        m_p.resize(p.size());
        const auto& k = def.keyframes.at(0);
        for (std::size_t i = 0; i < p.size(); ++i) {
            const float rs = static_cast<float>(
                1.0 - (1.0 - k.rMin) * sim::uniformFloat(sim::randomBits(def.seed, p.id[i], sim::RandomPurpose::KeyframeScale, k.id)));
            m_p[i] = {p.x()[i], p.y()[i], p.z()[i], p.vx()[i], p.vy()[i], p.vz()[i], p.r()[i], p.g()[i], p.b()[i], p.a()[i], p.sizes[i], p.age[i],
                      float(k.target.points[i].x()), float(k.target.points[i].y()), float(k.target.points[i].z()), rs};
        }
        for (const auto& f : def.forces)
            if (f.kind == sim::ForceKind::Turbulence)
                m_noise.emplace_back(f.frequency, f.octaves, f.speed, sim::mix64(def.seed ^ sim::mix64(f.seed ^ f.id)));
    }

    void step()
    {
        const double h = m_def.grid.stepSeconds();
        const auto& k = m_def.keyframes[0];
        const double N = static_cast<double>(k.arrival - m_step);
        const double s = sim::weightAt(k.weight, double(m_step + 1 - k.activation) / double(k.arrival - k.activation));
        for (auto& n : m_noise)
            n.setTime(double(m_step) * h);
        for (auto& q : m_p) {
            double F[3] = {0.0, 0.0, 0.0};
            std::size_t noise = 0;
            for (const auto& f : m_def.forces) {
                if (f.kind == sim::ForceKind::Gravity || f.kind == sim::ForceKind::Wind) {
                    for (int c = 0; c < 3; ++c)
                        F[c] += f.strength * f.direction[c];
                } else if (f.kind == sim::ForceKind::Drag) {
                    const double speed = std::sqrt(q.vx * q.vx + q.vy * q.vy + q.vz * q.vz);
                    const double c = f.strength * (f.linear + f.quadratic * speed);
                    F[0] -= c * q.vx;
                    F[1] -= c * q.vy;
                    F[2] -= c * q.vz;
                } else if (f.kind == sim::ForceKind::Turbulence) {
                    float u[3];
                    m_noise[noise++].evaluatePlain(q.x, q.y, q.z, u);
                    for (int c = 0; c < 3; ++c)
                        F[c] += f.strength * u[c];
                }
            }
            // f_i: the force that, applied for the remaining N steps, lands on the target.
            const double denom = h * h * N * (N + 1.0) / 2.0;
            const double fx = (q.tx - q.x - N * h * q.vx) / denom;
            const double fy = (q.ty - q.y - N * h * q.vy) / denom;
            const double fz = (q.tz - q.z - N * h * q.vz) / denom;
            q.vx += static_cast<float>(h * (q.rScale * s * F[0] + fx));
            q.vy += static_cast<float>(h * (q.rScale * s * F[1] + fy));
            q.vz += static_cast<float>(h * (q.rScale * s * F[2] + fz));
            q.x += static_cast<float>(h * q.vx);
            q.y += static_cast<float>(h * q.vy);
            q.z += static_cast<float>(h * q.vz);
            q.age += static_cast<float>(h);
        }
        ++m_step;
    }

    const std::vector<RefParticle>& particles() const { return m_p; }

private:
    sim::SceneDef m_def;
    std::vector<RefParticle> m_p;
    std::vector<sim::CurlNoise> m_noise;
    std::int64_t m_step = 0;
};

// What one particle costs in memory besides its ParticleBuffer arrays: the world's derived
// per-particle arrays (drive slot, r_i, destination; plausibility's path r and detour).
constexpr std::size_t kDerivedBytes = sizeof(std::uint16_t) + 8 * sizeof(float);

int runStepBench(const bench::BenchOptions& opts)
{
    const std::vector<std::uint64_t> sizes = opts.quick ? std::vector<std::uint64_t>{10'000, 100'000}
                                                        : std::vector<std::uint64_t>{10'000, 100'000, 1'000'000};
    std::printf("bytes of particle state per particle: %zu (ParticleBuffer) + %zu (keyframe drive, r_i, target, path)\n",
                sim::ParticleBuffer::kBytesPerParticle, kDerivedBytes);

    // Sanity: engine and reference simulate the same thing (they differ only by the polynomial cos).
    {
        const sim::SceneDef def = testing::benchScene(2000, 1, 400);
        sim::World w(def);
        Reference ref(def);
        double worst = 0.0;
        double midway = 0.0;
        for (int s = 0; s < 400; ++s) {
            w.step();
            ref.step();
            if (s == 199)
                for (std::size_t i = 0; i < 2000; ++i)
                    midway = std::max(midway, double(std::abs(w.particles().x()[i] - ref.particles()[i].x)));
        }
        for (std::size_t i = 0; i < 2000; ++i)
            worst = std::max(worst, double(std::abs(w.particles().x()[i] - ref.particles()[i].x)));
        std::printf("engine vs reference, 2000 particles: max |dx| %.2e half way, %.2e at arrival (step 400)\n",
                    midway, worst);
        bench::SimdReference simd(def);
        sim::World w2(def);
        double simdWorst = 0.0;
        for (int s = 0; s < 200; ++s) {
            w2.step();
            simd.step(opts.threads);
        }
        for (std::size_t i = 0; i < 2000; ++i)
            simdWorst = std::max(simdWorst, double(std::abs(w2.particles().x()[i] - simd.x()[i])));
        std::printf("engine vs SIMD reference, 2000 particles: max |dx| %.2e half way\n", simdWorst);
    }

    const double loadBefore = bench::loadAverage();
    double engineRate = 0.0, refRate = 0.0, ratio = 0.0, simdRate = 0.0, animatedRatio = 0.0;
    std::uint64_t lastN = 0;
    for (const std::uint64_t n : sizes) {
        const sim::SceneDef def = testing::benchScene(n, 1);
        sim::World w(def, {opts.threads});
        for (int s = 0; s < 3; ++s)
            w.step(); // warm up: activation, first touch
        const int engineSteps = static_cast<int>(std::max<std::uint64_t>(10, 40'000'000 / n));
        const bench::Timing te = bench::medianTiming(opts.repetitions, [&] {
            for (int s = 0; s < engineSteps; ++s)
                w.step();
        });
        // The same scene with the turbulence strength keyed (a ramp through the plain value), timed
        // alternately with the plain world so both see the same machine.
        sim::SceneDef animatedDef = def;
        for (sim::ForceDef& f : animatedDef.forces)
            if (f.kind == sim::ForceKind::Turbulence) {
                sim::ForceAnimation a;
                a.param = sim::ForceParam::Strength;
                a.curve.keys.resize(2);
                a.curve.keys[0].value[0] = 0.5 * f.strength;
                a.curve.keys[1].time = 1e6;
                a.curve.keys[1].value[0] = 1.5 * f.strength;
                f.animations.push_back(a);
                // Frequency and speed too: the wave vectors rescaled and the phase set from the
                // speed's integral at every step.
                a.param = sim::ForceParam::Frequency;
                a.curve.keys[0].value[0] = 0.9 * f.frequency;
                a.curve.keys[1].value[0] = 1.1 * f.frequency;
                f.animations.push_back(a);
                a.param = sim::ForceParam::Speed;
                a.curve.keys[0].value[0] = 0.5 * f.speed;
                a.curve.keys[1].value[0] = 1.5 * f.speed;
                f.animations.push_back(a);
            }
        sim::World wa(animatedDef, {opts.threads});
        for (int s = 0; s < 3; ++s)
            wa.step();
        std::vector<double> plainWall, animatedWall;
        for (int r = 0; r < opts.repetitions; ++r) {
            plainWall.push_back(bench::medianTiming(1, [&] {
                for (int s = 0; s < engineSteps; ++s)
                    w.step();
            }).wall);
            animatedWall.push_back(bench::medianTiming(1, [&] {
                for (int s = 0; s < engineSteps; ++s)
                    wa.step();
            }).wall);
        }
        std::sort(plainWall.begin(), plainWall.end());
        std::sort(animatedWall.begin(), animatedWall.end());
        const double plainMedian = plainWall[plainWall.size() / 2], animatedMedian = animatedWall[animatedWall.size() / 2];
        animatedRatio = plainMedian / animatedMedian;
        std::printf("n=%8llu  animated turbulence strength, frequency, speed: engine %8.1f M particle-steps/s against %8.1f M plain"
                    " (medians of %d, alternating): animated / plain %.3f\n",
                    static_cast<unsigned long long>(n), double(n) * engineSteps / animatedMedian / 1e6,
                    double(n) * engineSteps / plainMedian / 1e6, opts.repetitions, animatedRatio);
        Reference ref(def);
        ref.step();
        const int refSteps = static_cast<int>(std::max<std::uint64_t>(2, 4'000'000 / n));
        const bench::Timing tr = bench::medianTiming(opts.repetitions, [&] {
            for (int s = 0; s < refSteps; ++s)
                ref.step();
        });
        bench::SimdReference simd(def);
        simd.step(opts.threads);
        const bench::Timing ts = bench::medianTiming(opts.repetitions, [&] {
            for (int s = 0; s < engineSteps; ++s)
                simd.step(opts.threads);
        });
        engineRate = double(n) * engineSteps / te.wall;
        refRate = double(n) * refSteps / tr.wall;
        simdRate = double(n) * engineSteps / ts.wall;
        ratio = engineRate / refRate;
        lastN = n;
        std::printf("n=%8llu  engine %8.1f M particle-steps/s (%7.1f steps/s, %d threads)  reference %7.1f M/s  ratio %5.1f\n"
                    "            SIMD reference %8.1f M/s: engine / SIMD reference %.2f\n",
                    static_cast<unsigned long long>(n), engineRate / 1e6, engineRate / double(n), opts.threads,
                    refRate / 1e6, ratio, simdRate / 1e6, engineRate / simdRate);
        // Per CPU-second: what the code does with the cores it actually got (a busy machine
        // lowers the wall figures above but not these).
        std::printf("            per CPU-second: engine %8.1f M  reference %7.1f M  SIMD reference %8.1f M  (x%d threads: ~%.0f M/s"
                    " if the cores were idle, an estimate)\n",
                    double(n) * engineSteps / te.cpu / 1e6, double(n) * refSteps / tr.cpu / 1e6,
                    double(n) * engineSteps / ts.cpu / 1e6, opts.threads, double(n) * engineSteps / te.cpu / 1e6 * opts.threads);
        std::fflush(stdout);
    }
    std::printf("{\"bench\":\"step\",\"n\":%llu,\"threads\":%d,\"engine_particle_steps_per_s\":%.0f,"
                "\"reference_particle_steps_per_s\":%.0f,\"ratio\":%.2f,\"simd_reference_particle_steps_per_s\":%.0f,"
                "\"ratio_simd\":%.3f,\"ratio_animated\":%.3f,\"load_average_before\":%.2f,\"load_average_after\":%.2f}\n",
                static_cast<unsigned long long>(lastN), opts.threads, engineRate, refRate, ratio, simdRate,
                engineRate / simdRate, animatedRatio, loadBefore, bench::loadAverage());
    return 0;
}

int runStep10mBench(const bench::BenchOptions& opts)
{
    const std::uint64_t n = opts.quick ? 1'000'000 : 10'000'000;
    const double loadBefore = bench::loadAverage();
    sim::World w(testing::benchScene(n, 1), {opts.threads});
    for (int s = 0; s < 2; ++s)
        w.step(); // activation, first touch
    const int steps = opts.quick ? 5 : 10;
    const bench::Timing t = bench::medianTiming(std::min(opts.repetitions, 3), [&] {
        for (int s = 0; s < steps; ++s)
            w.step();
    });
    const std::size_t bytes = sim::ParticleBuffer::kBytesPerParticle + kDerivedBytes;
    std::printf("n=%llu  %.1f steps/s (%.1f M particle-steps/s, %d threads; %.1f steps per CPU-second), %zu bytes per particle"
                " (%zu state + %zu derived), load average %.2f before\n",
                static_cast<unsigned long long>(n), steps / t.wall, double(n) * steps / t.wall / 1e6, opts.threads,
                steps / t.cpu, bytes, sim::ParticleBuffer::kBytesPerParticle, kDerivedBytes, loadBefore);
    std::printf("{\"bench\":\"step10m\",\"n\":%llu,\"threads\":%d,\"steps_per_s\":%.2f,\"cpu_steps_per_s\":%.2f,"
                "\"bytes_per_particle\":%zu,\"load_average_before\":%.2f,\"load_average_after\":%.2f}\n",
                static_cast<unsigned long long>(n), opts.threads, steps / t.wall, steps / t.cpu, bytes, loadBefore,
                bench::loadAverage());
    return 0;
}

} // namespace

KEYSWARM_BENCH(step, "engine vs scalar and SIMD reference particle step (gravity + drag + turbulence + keyframe)",
               runStepBench);
KEYSWARM_BENCH(step10m, "engine step at 10M particles (turbulence + keyframe)", runStep10mBench);
