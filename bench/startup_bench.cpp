// versor's start-up benchmark: each command as a whole process, run several
// times, its median wall time and peak resident set; then what bounds the
// commands that do load the heavy libraries: dlopen of the image plugin
// (OpenImageIO and its libraries), libOSMesa and libLLVM alone, each in a
// fresh process. Prints a table; never fails on time.
//
//   startup_bench [--versor build/bin/versor] [--baseline OTHER_VERSOR]
//                 [--scenes scenes] [--workloads bench/workloads] [--runs 11]
// With --baseline, each run of a command alternates the two binaries (the
// same sitting, the same load from other processes) and both are printed.
#include <dlfcn.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "whole_process.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point from) { return versor::bench::secondsSince(from); }

using Run = versor::bench::ProcessRun;
Run runProcess(const std::string& binary, const std::vector<std::string>& args, const fs::path& watch) {
    return versor::bench::runWholeProcess("startup_bench", binary, args, watch);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

struct Figures {
    std::vector<double> wall, first, peak;
    void add(const Run& r) {
        wall.push_back(r.seconds);
        if (r.firstFile >= 0) first.push_back(r.firstFile);
        peak.push_back(double(r.peakKiB) / 1024);
    }
    void print(const char* name, const char* binary) const {
        const auto [low, high] = std::minmax_element(wall.begin(), wall.end());
        std::printf("%-34s %-9s %9.1f %7.1f-%-7.1f", name, binary, 1e3 * median(wall), 1e3 * *low, 1e3 * *high);
        if (first.empty()) std::printf(" %11s", "-");
        else std::printf(" %11.1f", 1e3 * median(first));
        std::printf(" %9.1f\n", *std::max_element(peak.begin(), peak.end()));
    }
};

// Seconds to dlopen `file` in a fresh process (nothing else loaded but the
// benchmark itself), or -1 when it does not open.
double dlopenSeconds(const std::string& file) {
    int fds[2];
    if (pipe(fds) != 0) return -1;
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const auto start = Clock::now();
        double took = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL) ? seconds(start) : -1;
        if (write(fds[1], &took, sizeof took) != sizeof took) _exit(1);
        _exit(0);
    }
    close(fds[1]);
    double took = -1;
    if (read(fds[0], &took, sizeof took) != sizeof took) took = -1;
    close(fds[0]);
    waitpid(pid, nullptr, 0);
    return took;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"versor start-up benchmark"};
    std::string versor = "build/bin/versor", baseline, scenes = "scenes", workloads = "bench/workloads";
    int runs = 11;
    app.add_option("--versor", versor, "The versor binary");
    app.add_option("--baseline", baseline, "Another versor binary, run alternately with the first");
    app.add_option("--scenes", scenes, "Folder of example scenes");
    app.add_option("--workloads", workloads, "Folder of benchmark workloads");
    app.add_option("--runs", runs, "Runs of each command")->check(CLI::Range(1, 1000));
    CLI11_PARSE(app, argc, argv);

    const fs::path scratch = fs::temp_directory_path() / ("versor-startup-bench-" + std::to_string(getpid()));
    fs::create_directories(scratch);
    const std::string demo = (fs::path(scenes) / "demo.toml").string();
    const std::string w2 = (fs::path(workloads) / "w2-cube.toml").string();
    const std::string w1 = (fs::path(workloads) / "w1-icosphere-20k.toml").string();
    struct Command {
        const char* name;
        std::vector<std::string> args;
        fs::path watch;  ///< the first frame, for renders
        int runs;
    };
    const fs::path frames = scratch / "frames";
    const int few = std::max(1, runs / 2 | 1);  // whole renders: fewer, and odd for a true median
    const std::vector<Command> commands = {
        {"--version", {"--version"}, {}, runs},
        {"--help", {"--help"}, {}, runs},
        {"validate demo.toml", {"validate", demo}, {}, runs},
        {"sample demo.toml", {"sample", demo}, {}, runs},
        {"export demo.toml", {"export", demo, "-o", (scratch / "demo.glb").string()}, {}, runs},
        {"render W2, one frame", {"render", w2, "--frame", "0", "-q", "-o", frames.string()}, frames / "frame_0000.png", runs},
        {"render W2 (60 frames 640x480)", {"render", w2, "-q", "-o", frames.string()}, frames / "frame_0000.png", few},
        {"render W1 20k (120 frames 720p)", {"render", w1, "-q", "-o", frames.string()}, frames / "frame_0000.png", few},
    };
    std::printf("whole-process start-up, %d runs (renders %d), median and range of wall ms, first frame file ms, peak MiB\n",
                runs, few);
    std::printf("%-34s %-9s %9s %15s %11s %9s\n", "command", "binary", "median", "range", "first frame", "peak MiB");
    for (const Command& c : commands) {
        Figures mine, theirs;
        for (int i = 0; i < c.runs; ++i) {
            for (int which = 0; which < (baseline.empty() ? 1 : 2); ++which) {
                fs::remove_all(frames);
                (which ? theirs : mine).add(runProcess(which ? baseline : versor, c.args, c.watch));
            }
        }
        mine.print(c.name, "versor");
        if (!baseline.empty()) theirs.print("", "baseline");
    }

    // What the heavy commands pay, each library alone in a fresh process.
    std::error_code ec;
    const fs::path plugin = fs::canonical(fs::path(versor).parent_path() / VERSOR_IMAGE_PLUGIN_FROM_BINDIR, ec);
    std::printf("\ndlopen alone, fresh process, median of %d (ms):\n", runs);
    for (const std::string& file : {plugin.string(), std::string("libOSMesa.so.8"), std::string("libLLVM-15.so.1"),
                                    std::string("libEGL.so.1")}) {
        std::vector<double> took;
        for (int i = 0; i < runs; ++i) took.push_back(dlopenSeconds(file));
        if (*std::min_element(took.begin(), took.end()) < 0) std::printf("  %-60s does not open\n", file.c_str());
        else std::printf("  %-60s %7.1f\n", file.c_str(), 1e3 * median(took));
    }
    fs::remove_all(scratch);
    return 0;
}
