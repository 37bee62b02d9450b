#pragma once
// One program run as its own process, the way a user runs it: wall time from
// fork to exit, when a chosen file first appeared, and the peak resident set
// (wait4's ru_maxrss). The benchmarks that time versor whole share it.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace versor::bench {

struct ProcessRun {
    double seconds = 0;
    double firstFile = -1;  ///< seconds until `watch` existed; -1 if it never did
    long peakKiB = 0;
};

inline double secondsSince(std::chrono::steady_clock::time_point from) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - from).count();
}

/// Runs `binary args...` with stdout to /dev/null (its lines would break up
/// the tables), polling every 250 us for `watch` to appear when it is not
/// empty. A run that fails ends the benchmark: `who` names it in the message.
inline ProcessRun runWholeProcess(const char* who, const std::string& binary, const std::vector<std::string>& args,
                                  const std::filesystem::path& watch) {
    std::vector<char*> argv{const_cast<char*>(binary.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ProcessRun run;
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        if (const int null = open("/dev/null", O_WRONLY); null >= 0) dup2(null, STDOUT_FILENO);
        execv(binary.c_str(), argv.data());
        _exit(127);
    }
    std::atomic<bool> done{false};
    std::thread watcher([&] {
        while (!done && !watch.empty()) {
            if (std::filesystem::exists(watch)) {
                run.firstFile = secondsSince(start);
                return;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(250));
        }
    });
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    run.seconds = secondsSince(start);
    done = true;
    watcher.join();
    run.peakKiB = usage.ru_maxrss;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "%s: %s %s failed (status %d)\n", who, binary.c_str(), args.empty() ? "" : args[0].c_str(), status);
        std::exit(1);
    }
    return run;
}

}  // namespace versor::bench
