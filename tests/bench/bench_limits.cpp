// keyswarm_bench limits: what the largest input the document limits accept costs (issue 13). Each
// input is written as a document and run through the real `keyswarm` binary (beside this bench):
// `validate`, then a 3-frame `render` at 320x180, each measured as the child's wall time, CPU time
// (user + system) and peak resident memory (getrusage of the child, via wait4).
//   rings:     two drawn shapes of 650k vertices each (3.9M of the 4M JSON values, which bound
//              the points of all rings together), the first a target active from frame 0
//   segments:  an SVG path of 99,000 segments (kMaxUnionSegments = 100k) as the target
//   shapes:    10,000 drawn shapes (kMaxItems), one of them the target
//   particles: 10M particles (kMaxParticles) forming the letter-s "S"
// Targets: validate <= 2 s, render <= 30 s, <= 2 GB.

#include "bench_registry.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

struct ChildCost
{
    int exitCode = -1;
    double wall = 0.0;
    double cpu = 0.0;
    double peakMB = 0.0;
};

ChildCost runChild(const std::vector<std::string>& args)
{
    std::vector<char*> argv;
    for (const std::string& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
        // "FILE: ok" would interleave with the bench's own lines.
        if (const int null = ::open("/dev/null", O_WRONLY); null >= 0)
            ::dup2(null, STDOUT_FILENO);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ChildCost cost;
    int status = 0;
    rusage usage{};
    if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid)
        return cost;
    cost.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    cost.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    cost.cpu = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
               static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
    cost.peakMB = static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
    return cost;
}

std::string circle(double cx, double cy, double r, std::size_t n)
{
    std::string s = "[";
    char buf[64];
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
        std::snprintf(buf, sizeof buf, "%s[%.7f,%.7f]", i ? "," : "", cx + r * std::cos(a), cy + r * std::sin(a));
        s += buf;
    }
    return s + "]";
}

/// A letter-s-like document: one ball source of `particles`, turbulence and drag, and a position
/// keyframe from frame 0 to 60 onto the shape with id 1 among `shapes`.
std::string document(const std::string& shapes, long long particles)
{
    return R"({"format":"keyswarm","version":2,"settings":{"fps":30,"substeps":4,"durationFrames":120,"seed":5},)"
           R"("sources":[{"id":100001,"name":"smoke","shape":"ball","center":[-0.9,-0.45,0],"radius":0.25,"count":)" +
           std::to_string(particles) +
           R"(,"size":0.01}],"forces":[{"id":100002,"name":"t","kind":"turbulence","strength":1.5,"frequency":2.5,)"
           R"("octaves":3},{"id":100003,"name":"d","kind":"drag","linear":1}],"shapes":[)" +
           shapes +
           R"(],"keyframes":[{"id":100004,"name":"form","kind":"position","activation":0,"arrival":60,)"
           R"("target":{"kind":"shape","shape":1}}]})";
}

bool writeText(const std::filesystem::path& path, const std::string& text)
{
    std::ofstream f(path, std::ios::binary);
    f << text;
    return static_cast<bool>(f);
}

int runLimitsBench(const ks::bench::BenchOptions& opts)
{
    char self[4096] = {};
    if (::readlink("/proc/self/exe", self, sizeof self - 1) <= 0)
        return 1;
    const std::string keyswarm = (std::filesystem::path(self).parent_path() / "keyswarm").string();
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("keyswarm-bench-limits-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);

    const std::size_t ringVertices = opts.quick ? 200'000 : 650'000;
    const std::size_t svgSegments = opts.quick ? 20'000 : 99'000;
    const int shapeCount = opts.quick ? 1000 : 10'000;
    const long long particles = opts.quick ? 2'000'000 : 10'000'000;

    struct Input
    {
        std::string name;
        std::string text;
    };
    std::vector<Input> inputs;
    inputs.push_back({"rings", document(R"({"id":1,"name":"a","origin":"drawn","polygons":[{"outer":)" +
                                            circle(-0.5, 0, 0.3, ringVertices) +
                                            R"(}]},{"id":2,"name":"b","origin":"drawn","polygons":[{"outer":)" +
                                            circle(0.5, 0, 0.3, ringVertices) + "}]}",
                                        100'000)});
    {
        std::string d = "M";
        char buf[64];
        for (std::size_t i = 0; i < svgSegments; ++i) {
            const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(svgSegments);
            std::snprintf(buf, sizeof buf, "%.5f %.5f ", 50 + 45 * std::cos(a), 50 + 45 * std::sin(a));
            d += buf;
        }
        writeText(dir / "segments.svg",
                  R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100"><path d=")" + d + R"(Z"/></svg>)");
        inputs.push_back({"segments", document(R"({"id":1,"name":"svg","origin":"svg","svg":{"file":"segments.svg"},)"
                                               R"("placement":{"fit":{"min":[-0.8,-0.8],"max":[0.8,0.8]}}})",
                                               100'000)});
    }
    {
        std::string shapes;
        char buf[200];
        for (int i = 1; i <= shapeCount; ++i) {
            const double x = -0.9 + 1.8 * (i % 100) / 100.0, y = -0.9 + 1.8 * (i / 100 % 100) / 100.0;
            std::snprintf(buf, sizeof buf,
                          R"(%s{"id":%d,"name":"s","origin":"drawn","polygons":[{"outer":[[%.4f,%.4f],[%.4f,%.4f],[%.4f,%.4f]]}]})",
                          i > 1 ? "," : "", i, x, y, x + 0.015, y, x, y + 0.015);
            shapes += buf;
        }
        inputs.push_back({"shapes", document(shapes, 100'000)});
    }
    inputs.push_back({"particles", document(R"({"id":1,"name":"S","origin":"text","text":{"text":"S","weight":700},)"
                                            R"("placement":{"fit":{"min":[-0.8,-0.8],"max":[0.8,0.8]}}})",
                                            particles)});

    std::printf("limits: the largest accepted inputs through %s (wall on a shared machine; CPU = user + sys)\n",
                keyswarm.c_str());
    std::string json = "{\"case\":\"limits\"";
    int failures = 0;
    // Written and freed before any child starts: a forked child's peak memory counts the parent's
    // pages until it execs.
    std::vector<double> fileMB;
    for (Input& in : inputs) {
        writeText(dir / (in.name + ".keyswarm"), in.text);
        fileMB.push_back(static_cast<double>(in.text.size()) / 1e6);
        std::string().swap(in.text);
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const Input& in = inputs[i];
        const std::string file = (dir / (in.name + ".keyswarm")).string();
        const ChildCost v = runChild({keyswarm, "validate", file});
        const ChildCost r = runChild({keyswarm, "render", file, "-o", (dir / (in.name + "-out")).string(), "--frames",
                                      "0-2", "--size", "320x180", "--progress", "none", "--threads",
                                      std::to_string(opts.threads)});
        std::printf("  %-9s %6.1f MB file  validate: exit %d, %6.2f s wall %6.2f s CPU %7.0f MB   "
                    "render 3 frames: exit %d, %6.2f s wall %6.2f s CPU %7.0f MB\n",
                    in.name.c_str(), fileMB[i], v.exitCode, v.wall, v.cpu, v.peakMB,
                    r.exitCode, r.wall, r.cpu, r.peakMB);
        failures += (v.exitCode != 0) + (r.exitCode != 0);
        char buf[400];
        std::snprintf(buf, sizeof buf,
                      ",\"%s\":{\"validateWall\":%.3f,\"validateCpu\":%.3f,\"validatePeakMB\":%.0f,"
                      "\"renderWall\":%.3f,\"renderCpu\":%.3f,\"renderPeakMB\":%.0f}",
                      in.name.c_str(), v.wall, v.cpu, v.peakMB, r.wall, r.cpu, r.peakMB);
        json += buf;
    }
    std::printf("%s}\n", json.c_str());
    std::filesystem::remove_all(dir);
    return failures == 0 ? 0 : 1;
}

} // namespace

KEYSWARM_BENCH(limits, "validate and 3-frame render of the largest inputs the document limits accept", runLimitsBench);
