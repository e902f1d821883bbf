// keyswarm_bench [case ...] [--threads N] [--reps N] [--quick] [--list]
// Runs the named cases (default: all, sorted by name). Not a ctest test: it measures.

#include "bench_registry.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <thread>

namespace ks::bench {

std::vector<BenchCase>& registry()
{
    static std::vector<BenchCase> cases;
    return cases;
}

double medianSeconds(int repetitions, const std::function<void()>& body)
{
    std::vector<double> t;
    for (int r = 0; r < std::max(1, repetitions); ++r) {
        const auto start = std::chrono::steady_clock::now();
        body();
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

double loadAverage()
{
    std::ifstream f("/proc/loadavg");
    double l = -1.0;
    f >> l;
    return l;
}

Timing medianTiming(int repetitions, const std::function<void()>& body)
{
    auto cpuNow = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    };
    std::vector<double> wall, cpu;
    for (int r = 0; r < std::max(1, repetitions); ++r) {
        const double c0 = cpuNow();
        const auto start = std::chrono::steady_clock::now();
        body();
        wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        cpu.push_back(cpuNow() - c0);
    }
    std::sort(wall.begin(), wall.end());
    std::sort(cpu.begin(), cpu.end());
    return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

} // namespace ks::bench

int main(int argc, char** argv)
{
    using namespace ks::bench;
    BenchOptions opts;
    opts.threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::string> wanted;
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> int {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "keyswarm_bench: %s needs a value\n", a.c_str());
                std::exit(2);
            }
            return std::atoi(argv[++i]);
        };
        if (a == "--threads")
            opts.threads = std::max(1, value());
        else if (a == "--reps")
            opts.repetitions = std::max(1, value());
        else if (a == "--quick")
            opts.quick = true;
        else if (a == "--list")
            list = true;
        else if (a == "-h" || a == "--help") {
            std::printf("usage: keyswarm_bench [case ...] [--threads N] [--reps N] [--quick] [--list]\n");
            return 0;
        } else
            wanted.push_back(a);
    }
    auto cases = registry();
    std::sort(cases.begin(), cases.end(), [](const BenchCase& a, const BenchCase& b) { return a.name < b.name; });
    if (list) {
        for (const auto& c : cases)
            std::printf("%-12s %s\n", c.name.c_str(), c.description.c_str());
        return 0;
    }
    for (const auto& w : wanted)
        if (std::none_of(cases.begin(), cases.end(), [&](const BenchCase& c) { return c.name == w; })) {
            std::fprintf(stderr, "keyswarm_bench: unknown case '%s' (try --list)\n", w.c_str());
            return 2;
        }
    int status = 0;
    for (const auto& c : cases) {
        if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), c.name) == wanted.end())
            continue;
        std::printf("== %s: %s (threads %d, median of %d)\n", c.name.c_str(), c.description.c_str(), opts.threads,
                    opts.repetitions);
        std::fflush(stdout);
        status |= c.run(opts);
        std::fflush(stdout);
    }
    return status;
}
