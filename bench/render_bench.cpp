// versor's render benchmark: whole-process figures for each workload beside
// the cost floor of writing the same frames as PNG with OpenImageIO alone,
// and a suite workload: 20 small scenes checked against their goldens in one
// `versor check` run. Prints a table; never fails on time.
//
//   render_bench [--versor build/bin/versor] [--workloads bench/workloads]
//                [--runs 5] [--jobs N] [--png-compression L]
#include <OpenImageIO/imageio.h>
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

#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "whole_process.hpp"  // versor's PNG settings, so the floor uses the same

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point from) { return versor::bench::secondsSince(from); }

// Runs versor as its own process, watching for the first frame to land.
versor::bench::ProcessRun runVersor(const std::string& versor, const std::vector<std::string>& args, const fs::path& firstFile) {
    return versor::bench::runWholeProcess("render_bench", versor, args, firstFile);
}

struct Frame {
    int width, height, channels;
    std::vector<unsigned char> pixels;
};

std::vector<Frame> readFrames(const fs::path& dir, std::size_t& bytes) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".png") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    std::vector<Frame> frames;
    bytes = 0;
    for (const auto& f : files) {
        bytes += fs::file_size(f);
        auto in = OIIO::ImageInput::open(f.string());
        const auto& spec = in->spec();
        Frame frame{spec.width, spec.height, spec.nchannels, {}};
        frame.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
        in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, frame.pixels.data());
        frames.push_back(std::move(frame));
    }
    return frames;
}

// The floor: the same frames written as PNG files by OpenImageIO on `jobs`
// threads at the same zlib level, nothing else.
double encodeFloor(const std::vector<Frame>& frames, const fs::path& dir, int jobs, int level) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::atomic<std::size_t> next{0};
    const auto start = Clock::now();
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs; ++j)
        workers.emplace_back([&] {
            for (std::size_t i; (i = next++) < frames.size();) {
                const Frame& f = frames[i];
                const std::string path = (dir / ("frame_" + std::to_string(i) + ".png")).string();
                auto out = OIIO::ImageOutput::create(path);
                OIIO::ImageSpec spec(f.width, f.height, f.channels, OIIO::TypeDesc::UINT8);
                spec.attribute("png:compressionLevel", level);
                spec.attribute("png:filter", versor::image::pngFilterFlags(versor::image::EncodeOptions{}.pngFilter));
                out->open(path, spec);
                out->write_image(OIIO::TypeDesc::UINT8, f.pixels.data());
                out->close();
            }
        });
    for (auto& w : workers) w.join();
    return seconds(start);
}

// The suite workload: 20 scenes of 4 frames at 320x240, each a cube turning
// about its own axis, written into `dir`.
void writeSuiteScenes(const fs::path& dir) {
    fs::create_directories(dir);
    for (int i = 0; i < 20; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "suite-%02d.toml", i);
        FILE* f = std::fopen((dir / name).c_str(), "w");
        if (!f) {
            std::fprintf(stderr, "render_bench: cannot write %s\n", (dir / name).c_str());
            std::exit(1);
        }
        std::fprintf(f,
                     "[output]\nsize = [320, 240]\nfps = 30\nframes = 4\nsamples = 4\n\n"
                     "[camera]\nposition = [4, 3, 5]\ntarget = [0, 0, 0]\nfov = 40\n\n"
                     "[[object]]\nname = \"cube\"\nmesh = \"cube\"\ncolor = [0.85, 0.55, 0.25]\n\n"
                     "[[object.keys]]\ntime = 0\naxis = [1, %d, 0.5]\nangle = 0\n\n"
                     "[[object.keys]]\ntime = 0.1\naxis = [1, %d, 0.5]\nangle = %d\n",
                     i + 1, i + 1, 10 + 4 * i);
        std::fclose(f);
    }
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}
}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"versor render benchmark"};
    std::string versor = "build/bin/versor", workloads = "bench/workloads";
    int runs = 5, jobs = int(std::max(1u, std::thread::hardware_concurrency())), level = -1;
    app.add_option("--versor", versor, "The versor binary")->capture_default_str();
    app.add_option("--workloads", workloads, "Folder of workload scenes")->capture_default_str();
    app.add_option("--runs", runs, "Runs of each workload")->capture_default_str();
    app.add_option("--jobs", jobs, "Encoder threads for versor and for the floor")->capture_default_str();
    app.add_option("--png-compression", level, "zlib level for both (default: versor's default)");
    CLI11_PARSE(app, argc, argv);

    const fs::path scratch = fs::temp_directory_path() / ("versor-bench-" + std::to_string(getpid()));
    std::vector<std::string> common = {"-q", "--jobs", std::to_string(jobs)};
    if (level >= 0) common.insert(common.end(), {"--png-compression", std::to_string(level)});
    const int floorLevel = level >= 0 ? level : versor::image::EncodeOptions{}.pngCompression;
    std::printf("versor render benchmark: %d runs each, --jobs %d, PNG level %d (versor's filter for both), %u cores\n"
                "floor: the same frames written by OpenImageIO alone on %d threads; floor/v = floor seconds / versor seconds\n\n",
                runs, jobs, floorLevel, std::thread::hardware_concurrency(), jobs);
    std::printf("%-18s %7s %9s %8s %8s %9s %9s %10s %9s %7s\n", "workload", "frames", "wall s", "spread", "fps",
                "1st frame", "peak MiB", "PNG KiB/f", "floor s", "floor/v");
    for (const char* name : {"w2-cube", "w1-icosphere-20k", "w1-icosphere-82k"}) {
        const fs::path scene = fs::path(workloads) / (std::string(name) + ".toml");
        const fs::path out = scratch / name;
        std::vector<double> walls, firsts, floors;
        long peak = 0;
        for (int r = 0; r < runs; ++r) {
            fs::remove_all(out);
            std::vector<std::string> args = {"render", scene.string(), "-o", out.string()};
            args.insert(args.end(), common.begin(), common.end());
            const auto run = runVersor(versor, args, out / "frame_0000.png");
            walls.push_back(run.seconds);
            firsts.push_back(run.firstFile);
            peak = std::max(peak, run.peakKiB);
        }
        std::size_t bytes = 0;
        const std::vector<Frame> frames = readFrames(out, bytes);
        for (int r = 0; r < runs; ++r) floors.push_back(encodeFloor(frames, scratch / "floor", jobs, floorLevel));
        const double wall = median(walls), floor = median(floors);
        const auto [lo, hi] = std::minmax_element(walls.begin(), walls.end());
        std::printf("%-18s %7zu %9.3f %8.3f %8.1f %9.3f %9.1f %10.1f %9.3f %7.2f\n", name, frames.size(), wall, *hi - *lo,
                    double(frames.size()) / wall, median(firsts), double(peak) / 1024, double(bytes) / 1024 / double(frames.size()),
                    floor, floor / wall);
    }
    // Memory must not grow with the number of frames.
    std::printf("\nmemory: peak resident set of W2 drawn as 100 and as 1000 frames\n");
    long peaks[2] = {0, 0};
    int i = 0;
    for (const char* name : {"w2-cube-100", "w2-cube-1000"}) {
        const fs::path out = scratch / name;
        fs::remove_all(out);
        std::vector<std::string> args = {"render", (fs::path(workloads) / (std::string(name) + ".toml")).string(), "-o", out.string()};
        args.insert(args.end(), common.begin(), common.end());
        peaks[i++] = runVersor(versor, args, out / "frame_0000.png").peakKiB;
    }
    std::printf("  100 frames: %.1f MiB, 1000 frames: %.1f MiB, ratio %.3f\n", peaks[0] / 1024.0, peaks[1] / 1024.0,
                double(peaks[1]) / double(peaks[0]));

    // Many small scenes in one process: the cost of a suite is its frames,
    // not 20 process start-ups and 20 GL contexts.
    const fs::path suite = scratch / "suite", goldens = scratch / "suite-goldens";
    writeSuiteScenes(suite);
    std::vector<std::string> check = {"check", suite.string(), "--golden-root", goldens.string(), "-q"};
    std::vector<std::string> make = check;
    make.insert(make.end(), {"--update", "missing"});
    runVersor(versor, make, scratch / "none");
    std::vector<double> suiteWalls;
    for (int r = 0; r < runs; ++r) suiteWalls.push_back(runVersor(versor, check, scratch / "none").seconds);
    const auto [suiteLo, suiteHi] = std::minmax_element(suiteWalls.begin(), suiteWalls.end());
    std::printf("\nsuite: 20 scenes of 4 frames at 320x240 checked in one versor check run\n"
                "  wall %.3f s (median of %d, spread %.3f s)\n",
                median(suiteWalls), runs, *suiteHi - *suiteLo);
    fs::remove_all(scratch);
    return 0;
}
