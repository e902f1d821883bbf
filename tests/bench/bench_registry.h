#pragma once

// keyswarm_bench cases register themselves with one line at file scope:
//
//     KEYSWARM_BENCH(step, "engine vs reference particle step", runStepBench);
//
// and live in their own bench_<case>.cpp listed in tests/bench/CMakeLists.txt.

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace ks::bench {

/// Options every case receives (parsed from the command line by main.cpp).
struct BenchOptions
{
    int threads = 2;      ///< --threads N (default: hardware threads)
    int repetitions = 5;  ///< --reps N: each figure is the median of this many runs
    bool quick = false;   ///< --quick: smaller sizes, for smoke-testing the bench itself
};

/// A case returns 0 on success; it prints human lines and ends with one JSON line.
using BenchFunction = int (*)(const BenchOptions&);

struct BenchCase
{
    std::string name;
    std::string description;
    BenchFunction run;
};

/// Every registered case (in registration order; main sorts by name).
std::vector<BenchCase>& registry();

/// Static registrar used by KEYSWARM_BENCH.
struct Registration
{
    Registration(const char* name, const char* description, BenchFunction run)
    {
        registry().push_back({name, description, run});
    }
};

/// Median wall time in seconds of `repetitions` calls of body().
double medianSeconds(int repetitions, const std::function<void()>& body);

/// Median wall and process-CPU seconds of `repetitions` calls of body(). On a shared machine the
/// CPU time shows what the code costs when other processes take cores away.
struct Timing
{
    double wall = 0.0;
    double cpu = 0.0;
};
Timing medianTiming(int repetitions, const std::function<void()>& body);

/// The one-minute load average (/proc/loadavg), printed beside figures taken on a shared machine;
/// -1 when it cannot be read.
double loadAverage();

} // namespace ks::bench

#define KEYSWARM_BENCH(name, description, function) \
    static const ::ks::bench::Registration keyswarm_bench_registration_##name(#name, description, function)
