// Loading attitude logs: an hour of a 1 kHz IMU (3.6 million rows) as CSV
// and as JSON Lines, through the scene loader as a user's scene reads it.
// Prints the load time, the parsing rate, the bytes a row costs on disk and
// in memory, and the time to sample one frame.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "versor/scene/animation.hpp"
#include "versor/io/scene_loader.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double peakMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024;
}

// t, w, x, y, z of a slow tumble, each number with 17 significant digits.
void writeLog(const fs::path& path, std::size_t rows, bool json) {
    std::ofstream out(path, std::ios::binary);
    if (!json) out << "t,qw,qx,qy,qz\n";
    char line[256];
    for (std::size_t i = 0; i < rows; ++i) {
        const double t = double(i) / 1000, a = 0.3 * t, b = 0.7 * t;
        const double w = std::cos(a) * std::cos(b), x = std::sin(a) * std::cos(b), y = std::cos(a) * std::sin(b),
                     z = std::sin(a) * std::sin(b);
        const int n = json ? std::snprintf(line, sizeof line, "{\"t\":%.17g,\"qw\":%.17g,\"qx\":%.17g,\"qy\":%.17g,\"qz\":%.17g}\n", t, w, x, y, z)
                           : std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", t, w, x, y, z);
        out.write(line, n);
    }
}

void run(const fs::path& dir, const std::string& file, std::size_t rows) {
    const fs::path scene = dir / (file + ".toml");
    std::ofstream(scene) << "[output]\nfps = 30\n[[object]]\nname = \"imu\"\nmesh = \"arrow\"\n"
                            "keys = { file = \"" << file << "\", time = \"t\", wxyz = [\"qw\", \"qx\", \"qy\", \"qz\"] }\n";
    const double before = peakMiB();
    const auto start = Clock::now();
    const auto r = versor::io::loadSceneFile(scene.string());
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!r.scene) {
        r.diagnostics.print(std::cerr);
        return;
    }
    const auto& track = r.scene->objects[0].track;
    const double bytes = double(fs::file_size(dir / file));
    // Sampling: every frame of the hour, which touches every part of the log.
    const std::int64_t frames = r.scene->output.frameCount;
    std::vector<versor::scene::ObjectState> states;
    const auto sampleStart = Clock::now();
    double sink = 0;
    for (std::int64_t f = 0; f < frames; ++f) {
        versor::scene::evaluateScene(*r.scene, r.scene->output.timeOfFrame(f), states);
        sink += states[0].rotation.w();
    }
    const double perFrame = std::chrono::duration<double, std::nano>(Clock::now() - sampleStart).count() / double(frames);
    std::printf("| %-10s | %9zu | %7.1f | %6.3f | %7.2f | %6.1f | %5.1f | %6.1f | %6.0f |%s\n", file.c_str(), track.keyCount(),
                bytes / (1 << 20), seconds, double(rows) / seconds / 1e6, bytes / double(rows),
                double(track.keyCount()) * 40 / double(rows), peakMiB() - before, perFrame, sink == 0.5 ? " " : "");
}
}  // namespace

int main(int argc, char** argv) {
    const std::size_t rows = argc > 1 ? std::stoul(argv[1]) : 3'600'000;
    const fs::path dir = fs::temp_directory_path() / "versor-key-file-bench";
    fs::create_directories(dir);
    writeLog(dir / "imu.csv", rows, false);
    writeLog(dir / "imu.jsonl", rows, true);
    std::printf("Attitude logs: %zu rows (an hour at 1 kHz), 5 numbers a row, loaded through a scene\n", rows);
    std::printf("| file       |   samples |    MiB  | load s | Mrow/s | B/row  | mem B/row | peak +MiB | ns/frame |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const char* file : {"imu.csv", "imu.jsonl"}) run(dir, file, rows);
    fs::remove_all(dir);
}
