// glTF assets as scenes: an 82k-triangle mesh under a 24-node hierarchy whose
// every node is animated (10 s at 60 fps, baked by `versor export` to 601
// LINEAR keys a channel). Prints the time to read the file's bytes, to import
// it as a scene (parse, check every accessor, build the meshes and curves),
// and to sample every frame, with the peak memory.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "versor/scene/animation.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/scene/gltf_export.hpp"
#include "versor/scene/loader.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }
double peakMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024;
}

// A chain of 24 arms, each turning at its own rate, the first carrying a
// sphere of 81,920 triangles.
std::string chainScene() {
    std::string toml = "[output]\nfps = 60\nduration = 10\n";
    for (int i = 0; i < 24; ++i) {
        toml += "[[object]]\nname = \"arm" + std::to_string(i) + "\"\n";
        toml += i == 0 ? "mesh = { shape = \"icosphere\", subdivisions = 6 }\n" : "mesh = \"cube\"\nparent = \"arm" + std::to_string(i - 1) + "\"\n";
        toml += "position = [" + std::string(i == 0 ? "0" : "1.5") + ", 0, 0]\nscale = 0.9\n";
        toml += "keys = [{ time = 0, axis = [0, 1, 1], angle = 0 }, { time = 10, axis = [0, 1, 1], angle = " + std::to_string(90 + 30 * i) + " }]\n";
    }
    return toml;
}
}  // namespace

int main() {
    const fs::path dir = fs::temp_directory_path() / "versor-gltf-bench";
    fs::create_directories(dir);
    const auto source = versor::scene::loadSceneText(chainScene(), "chain.toml", dir.string());
    if (!source.scene) {
        std::fprintf(stderr, "gltf_bench: the benchmark scene did not load\n");
        return 1;
    }
    std::string bytes;
    if (const auto problem = versor::scene::exportGltf(*source.scene, true, bytes)) {
        std::fprintf(stderr, "gltf_bench: %s\n", problem->c_str());
        return 1;
    }
    const fs::path file = dir / "chain.glb";
    std::ofstream(file, std::ios::binary) << bytes;

    constexpr int kRuns = 5;
    double readBest = 1e9, importBest = 1e9, sampleBest = 1e9;
    std::size_t triangles = 0, objects = 0;
    std::int64_t frames = 0;
    for (int run = 0; run < kRuns; ++run) {
        std::string error;
        auto t0 = Clock::now();
        const auto read = versor::scene::readWholeFile(file, versor::scene::kMaxAssetFileBytes, error);
        readBest = std::min(readBest, seconds(t0));
        if (!read) return 1;
        t0 = Clock::now();
        const auto loaded = versor::scene::loadSceneFile(file.string());
        importBest = std::min(importBest, seconds(t0));
        if (!loaded.scene) return 1;
        const versor::scene::Scene& s = *loaded.scene;
        objects = s.objects.size();
        frames = s.output.frameCount;
        triangles = 0;
        for (const auto& o : s.objects) triangles += o.mesh ? o.mesh->triangleCount() : 0;
        std::vector<versor::scene::ObjectState> states;
        t0 = Clock::now();
        for (std::int64_t f = 0; f < frames; ++f) versor::scene::evaluateScene(s, s.output.timeOfFrame(f), states);
        sampleBest = std::min(sampleBest, seconds(t0));
    }
    std::printf("glTF import: %.1f MiB GLB, %zu nodes, %zu triangles, %lld frames (best of %d)\n", double(bytes.size()) / (1 << 20),
                objects, triangles, static_cast<long long>(frames), kRuns);
    std::printf("  read the file      %8.2f ms\n", readBest * 1e3);
    std::printf("  import as a scene  %8.2f ms (%.1fx the read)\n", importBest * 1e3, importBest / readBest);
    std::printf("  sample every frame %8.2f ms (%.2f us a frame, %.0f ns a node)\n", sampleBest * 1e3, sampleBest * 1e6 / double(frames),
                sampleBest * 1e9 / double(frames) / double(objects));
    std::printf("  peak memory        %8.1f MiB\n", peakMiB());
    fs::remove_all(dir);
    return 0;
}
