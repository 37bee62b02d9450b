// glTF assets as scenes. Two assets:
// - an 82k-triangle mesh under a 24-node hierarchy whose every node is
//   animated (10 s at 60 fps, baked by `versor export` to 601 LINEAR keys a
//   channel);
// - a skinned tube of 100k triangles bent by a chain of 32 joints, each
//   turning through 601 LINEAR keys, every vertex weighted to two joints.
// Prints, for each, the time to read the file's bytes, to import it as a
// scene (parse, check every accessor, build the meshes, skins and curves),
// and to sample every frame, with the peak memory.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "versor/scene/animation.hpp"
#include "versor/base/file_access.hpp"
#include "versor/io/gltf_export.hpp"
#include "versor/io/scene_loader.hpp"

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
// Little-endian bytes of `values`, appended to `bin`, 4-byte aligned; the
// offset they start at.
template <typename T>
std::size_t append(std::string& bin, const std::vector<T>& values) {
    while (bin.size() % 4) bin.push_back('\0');
    const std::size_t offset = bin.size();
    bin.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    return offset;
}

// A tube along +y, `rings` x `segments` quads, skinned to a chain of
// `joints` joints spaced along it; each joint turns about z through 601
// LINEAR keys over 10 s. Written as skinned.gltf and skinned.bin in `dir`.
void writeSkinnedTube(const fs::path& dir, int rings, int segments, int joints) {
    const float length = 8.0f, radius = 0.3f;
    std::vector<float> positions, normals, weights, ibm;
    std::vector<std::uint8_t> jointIds;
    std::vector<std::uint32_t> indices;
    for (int r = 0; r <= rings; ++r) {
        const float y = length * float(r) / float(rings);
        // The two joints whose span holds y, and how far along it.
        const float along = y / length * float(joints - 1);
        const int j0 = std::min(int(along), joints - 2);
        const float t = along - float(j0);
        for (int k = 0; k < segments; ++k) {
            const float a = 6.2831853f * float(k) / float(segments);
            positions.insert(positions.end(), {radius * std::cos(a), y, radius * std::sin(a)});
            normals.insert(normals.end(), {std::cos(a), 0.0f, std::sin(a)});
            jointIds.insert(jointIds.end(), {std::uint8_t(j0), std::uint8_t(j0 + 1), 0, 0});
            weights.insert(weights.end(), {1.0f - t, t, 0.0f, 0.0f});
        }
    }
    for (int r = 0; r < rings; ++r)
        for (int k = 0; k < segments; ++k) {
            const auto at = [&](int rr, int kk) { return std::uint32_t(rr * segments + (kk % segments)); };
            indices.insert(indices.end(), {at(r, k), at(r + 1, k), at(r, k + 1), at(r, k + 1), at(r + 1, k), at(r + 1, k + 1)});
        }
    const float spacing = length / float(joints - 1);
    for (int j = 0; j < joints; ++j) {  // each joint's inverse bind: a translation by -j * spacing in y
        const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -spacing * float(j), 0, 1};
        ibm.insert(ibm.end(), m, m + 16);
    }
    constexpr int kKeys = 601;
    std::vector<float> times, rotations;
    for (int k = 0; k < kKeys; ++k) times.push_back(10.0f * float(k) / float(kKeys - 1));

    std::string bin;
    struct View { std::size_t offset, bytes; };
    std::vector<View> views;
    const auto add = [&](const auto& values) {
        views.push_back({append(bin, values), values.size() * sizeof(values[0])});
        return views.size() - 1;
    };
    const std::size_t vPos = add(positions), vNormal = add(normals), vJoints = add(jointIds), vWeights = add(weights),
                      vIndices = add(indices), vIbm = add(ibm), vTimes = add(times);
    std::vector<std::size_t> vRotations;
    for (int j = 0; j < joints; ++j) {
        rotations.clear();
        for (int k = 0; k < kKeys; ++k) {
            const float half = 0.5f * (0.3f + 0.02f * float(j)) * std::sin(6.2831853f * float(k) / float(kKeys - 1));
            rotations.insert(rotations.end(), {0.0f, 0.0f, std::sin(half), std::cos(half)});
        }
        vRotations.push_back(add(rotations));
    }
    const std::size_t vertices = positions.size() / 3;

    std::string json = "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0," + std::to_string(joints) + "]}],";
    json += "\"buffers\":[{\"uri\":\"skinned.bin\",\"byteLength\":" + std::to_string(bin.size()) + "}],\"bufferViews\":[";
    for (std::size_t i = 0; i < views.size(); ++i)
        json += std::string(i ? "," : "") + "{\"buffer\":0,\"byteOffset\":" + std::to_string(views[i].offset) +
                ",\"byteLength\":" + std::to_string(views[i].bytes) + "}";
    const auto accessor = [](std::size_t view, int component, std::size_t count, const char* type, const std::string& extra = "") {
        return "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" + std::to_string(component) +
               ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}";
    };
    json += "],\"accessors\":[" + accessor(vPos, 5126, vertices, "VEC3", ",\"min\":[-0.3,0,-0.3],\"max\":[0.3,8,0.3]") + "," +
            accessor(vNormal, 5126, vertices, "VEC3") + "," + accessor(vJoints, 5121, vertices, "VEC4") + "," +
            accessor(vWeights, 5126, vertices, "VEC4") + "," + accessor(vIndices, 5125, indices.size(), "SCALAR") + "," +
            accessor(vIbm, 5126, std::size_t(joints), "MAT4") + "," +
            accessor(vTimes, 5126, kKeys, "SCALAR", ",\"min\":[0],\"max\":[10]");
    for (const std::size_t v : vRotations) json += "," + accessor(v, 5126, kKeys, "VEC4");
    json += "],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1,\"JOINTS_0\":2,\"WEIGHTS_0\":3},\"indices\":4}]}],";
    json += "\"nodes\":[";
    for (int j = 0; j < joints; ++j)  // joint j: child j + 1, spacing above it
        json += std::string(j ? "," : "") + "{\"name\":\"joint" + std::to_string(j) + "\",\"translation\":[0," +
                std::to_string(j ? spacing : 0.0f) + ",0]" +
                (j + 1 < joints ? ",\"children\":[" + std::to_string(j + 1) + "]" : std::string()) + "}";
    json += ",{\"name\":\"tube\",\"mesh\":0,\"skin\":0}],\"skins\":[{\"joints\":[";
    for (int j = 0; j < joints; ++j) json += std::string(j ? "," : "") + std::to_string(j);
    json += "],\"inverseBindMatrices\":5}],\"animations\":[{\"samplers\":[";
    for (int j = 0; j < joints; ++j)
        json += std::string(j ? "," : "") + "{\"input\":6,\"output\":" + std::to_string(7 + j) + ",\"interpolation\":\"LINEAR\"}";
    json += "],\"channels\":[";
    for (int j = 0; j < joints; ++j)
        json += std::string(j ? "," : "") + "{\"sampler\":" + std::to_string(j) + ",\"target\":{\"node\":" + std::to_string(j) +
                ",\"path\":\"rotation\"}}";
    json += "]}]}";
    std::ofstream(dir / "skinned.gltf", std::ios::binary) << json;
    std::ofstream(dir / "skinned.bin", std::ios::binary) << bin;
}

struct Figures {
    double read = 1e9, import = 1e9, sample = 1e9;
    std::size_t triangles = 0, objects = 0;
    std::int64_t frames = 0;
};

// Best of `runs`: reading `files` (the asset and its buffers), importing
// `file`, and sampling every frame; false when the asset does not load.
bool measure(const fs::path& file, const std::vector<fs::path>& files, int runs, Figures& out) {
    for (int run = 0; run < runs; ++run) {
        auto t0 = Clock::now();
        for (const fs::path& f : files)
            if (!versor::base::readWholeFile(f, versor::base::kMaxAssetFileBytes)) return false;
        out.read = std::min(out.read, seconds(t0));
        t0 = Clock::now();
        const auto loaded = versor::io::loadSceneFile(file.string());
        out.import = std::min(out.import, seconds(t0));
        if (!loaded.scene) {
            loaded.diagnostics.print(std::cerr);
            return false;
        }
        const versor::scene::Scene& s = *loaded.scene;
        out.objects = s.objects.size();
        out.frames = s.output.frameCount;
        out.triangles = 0;
        for (const auto& o : s.objects) out.triangles += o.mesh ? o.mesh->triangleCount() : 0;
        std::vector<versor::scene::ObjectState> states;
        t0 = Clock::now();
        for (std::int64_t f = 0; f < out.frames; ++f) versor::scene::evaluateScene(s, s.output.timeOfFrame(f), states);
        out.sample = std::min(out.sample, seconds(t0));
    }
    return true;
}

void print(const char* what, double fileMiB, const Figures& f, int runs) {
    std::printf("%s: %.1f MiB, %zu nodes, %zu triangles, %lld frames (best of %d)\n", what, fileMiB, f.objects, f.triangles,
                static_cast<long long>(f.frames), runs);
    std::printf("  read the file      %8.2f ms\n", f.read * 1e3);
    std::printf("  import as a scene  %8.2f ms (%.1fx the read)\n", f.import * 1e3, f.import / f.read);
    std::printf("  sample every frame %8.2f ms (%.2f us a frame, %.0f ns a node)\n", f.sample * 1e3, f.sample * 1e6 / double(f.frames),
                f.sample * 1e9 / double(f.frames) / double(f.objects));
}
}  // namespace

int main() {
    const fs::path dir = fs::temp_directory_path() / "versor-gltf-bench";
    fs::create_directories(dir);
    const auto source = versor::io::loadSceneText(chainScene(), "chain.toml", dir.string());
    if (!source.scene) {
        std::fprintf(stderr, "gltf_bench: the benchmark scene did not load\n");
        return 1;
    }
    std::string bytes;
    if (const auto problem = versor::io::exportGltf(*source.scene, true, bytes)) {
        std::fprintf(stderr, "gltf_bench: %s\n", problem->c_str());
        return 1;
    }
    const fs::path file = dir / "chain.glb";
    std::ofstream(file, std::ios::binary) << bytes;

    constexpr int kRuns = 5;
    Figures chain;
    if (!measure(file, {file}, kRuns, chain)) return 1;
    print("glTF import, a 24-node animated hierarchy (GLB)", double(bytes.size()) / (1 << 20), chain, kRuns);

    writeSkinnedTube(dir, 250, 200, 32);
    Figures skinned;
    if (!measure(dir / "skinned.gltf", {dir / "skinned.gltf", dir / "skinned.bin"}, kRuns, skinned)) return 1;
    print("glTF import, a skinned tube of 32 joints (.gltf + .bin)",
          double(fs::file_size(dir / "skinned.gltf") + fs::file_size(dir / "skinned.bin")) / (1 << 20), skinned, kRuns);
    std::printf("  peak memory        %8.1f MiB (both assets)\n", peakMiB());
    fs::remove_all(dir);
    return 0;
}
