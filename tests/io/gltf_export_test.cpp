// versor scenes written as glTF and read back as scenes: at every frame's
// time the asset's world matrices are the scene's, to float32 rounding.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scene_test_support.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/io/gltf_export.hpp"
#include "versor/io/scene_loader.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
scene::Scene loadExample(const std::string& name) {
    auto r = io::loadSceneFile(std::string(VERSOR_SCENES_DIR) + "/" + name + ".toml");
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

scene::Scene roundTrip(const scene::Scene& s, bool binary) {
    std::string bytes;
    const auto problem = io::exportGltf(s, binary, bytes);
    REQUIRE_MESSAGE(!problem, problem.value_or(""));
    // A folder of this process's own: CTest runs the cases side by side.
    const fs::path dir = fs::path(VERSOR_TEST_SCRATCH_DIR) / ("gltf-export-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / (s.name + (binary ? ".glb" : ".gltf"));
    std::ofstream(file, std::ios::binary) << bytes;
    auto r = io::loadSceneFile(file.string());
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

/// The largest difference between two matrices' entries, relative to the larger's size (at least 1).
double difference(const glm::dmat4& a, const glm::dmat4& b) {
    double most = 0, size = 1;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            most = std::max(most, std::abs(a[c][r] - b[c][r]));
            size = std::max(size, std::abs(a[c][r]));
        }
    return most / size;
}
}  // namespace

TEST_CASE("export: every example scene read back from glTF has the scene's world matrices at every frame") {
    for (const char* name : {"demo", "essay-rotation", "hierarchy", "turntable", "two-turns"}) {
        CAPTURE(name);
        const scene::Scene original = loadExample(name);
        for (const bool binary : {true, false}) {
            CAPTURE(binary);
            const scene::Scene back = roundTrip(original, binary);
            CHECK(back.output.frameCount == original.output.frameCount);
            // The objects in order, by name (a camera node comes after them).
            REQUIRE(back.objects.size() >= original.objects.size());
            for (std::size_t i = 0; i < original.objects.size(); ++i) {
                CHECK(back.objects[i].name == original.objects[i].name);
                CHECK(back.objects[i].parent == original.objects[i].parent);
                CHECK(bool(back.objects[i].mesh) == bool(original.objects[i].mesh));
                if (original.objects[i].mesh)
                    CHECK(back.objects[i].mesh->triangleCount() == original.objects[i].mesh->triangleCount());
                for (int c = 0; c < 3; ++c) CHECK(back.objects[i].color[c] == doctest::Approx(original.objects[i].color[c]).epsilon(1e-6));
            }
            std::vector<scene::ObjectState> a, b;
            double worst = 0;
            for (std::int64_t f = 0; f < original.output.frameCount; ++f) {
                const double t = original.output.timeOfFrame(f);
                scene::evaluateScene(original, t, a);
                scene::evaluateScene(back, t, b);
                for (std::size_t i = 0; i < original.objects.size(); ++i) worst = std::max(worst, difference(a[i].world, b[i].world));
            }
            CHECK(worst < 4e-6);  // float32 keys: a few units in the 7th digit
            CHECK(bool(back.camera) == bool(original.camera));
            if (original.camera) {
                CHECK(glm::length(back.camera->position - original.camera->position) < 1e-5);
                const auto direction = [](const scene::Camera& c) { return glm::normalize(c.target - c.position); };
                CHECK(glm::length(direction(*back.camera) - direction(*original.camera)) < 1e-6);
                CHECK(back.camera->fovDegrees == doctest::Approx(original.camera->fovDegrees));
            }
        }
    }
}

TEST_CASE("export: a looping scene's clip closes with its seam key, and channels that never change are left out") {
    // A spin of 90°/s renders one turn: 4 s at 30 fps, 120 frames (0 to 3.967 s).
    const scene::Scene spin = test::loadValid("[[object]]\nname = \"wheel\"\nmesh = \"cube\"\nspin = { axis = [0, 1, 0], speed = 90 }\n");
    REQUIRE(spin.output.frameCount == 120);
    CHECK(io::loops(spin));
    const scene::Scene back = roundTrip(spin, true);
    const auto& wheel = back.objects[0];
    REQUIRE(wheel.track.curve);
    // 121 keys: the last at 120 / 30 = 4 s, where the turn closes (360° about y).
    CHECK(wheel.track.curve->keyCount() == 121);
    CHECK(wheel.track.curve->times.back() == 4.0);
    const Quatd closing = scene::evaluateRotation(wheel.track, 4.0);
    CHECK(test::sameRotation(closing, fromAxisAngle<double>({0, 1, 0}, Radians<double>(2 * 3.141592653589793)), 1e-6));
    // Read back, it renders the loop's 120 frames, not 121.
    CHECK(back.output.frameCount == 120);
    // The wheel never moves nor scales: no translation or scale channel.
    CHECK_FALSE(wheel.translationCurve);
    CHECK_FALSE(wheel.scaleCurve);
    // A clip that holds has no seam key: its last key is the last frame's.
    const scene::Scene once = test::loadValid("[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                                              "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 1, axis = [0, 1, 0], angle = 90 }]\n");
    CHECK_FALSE(io::loops(once));
    const scene::Scene onceBack = roundTrip(once, false);
    CHECK(onceBack.objects[0].track.curve->keyCount() == 31);
    CHECK(onceBack.output.frameCount == 31);
}

TEST_CASE("export: one key limit for the writer and versor's reader") {
    const std::string keys = "[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                             "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 1, axis = [0, 1, 0], angle = 90 }]\n";
    // An hour at 30 fps is 108,001 frames: more keys a channel than the reader takes.
    const scene::Scene hour = test::loadValid("[output]\nduration = 3600\n" + keys);
    REQUIRE(hour.output.frameCount == 108001);
    const auto refusal = io::exportRefusal(hour);
    REQUIRE(refusal);
    CHECK_CONTAINS(*refusal, "at most " + std::to_string(base::Limits::maxKeysPerObject) + " keys a channel");
    // At the limit it is written and read back.
    const scene::Scene most = test::loadValid("[output]\nframes = " + std::to_string(base::Limits::maxKeysPerObject) + "\n" + keys);
    CHECK_FALSE(io::exportRefusal(most));
}

TEST_CASE("export: a pivot and an orient become one glTF TRS, and a still scene has no animation") {
    const scene::Scene s = test::loadValid(
        "[[object]]\nname = \"lever\"\nmesh = \"cube\"\nposition = [1, 2, 3]\npivot = [0, -1, 0]\nscale = [0.5, 2, 0.5]\n"
        "orient = { axis = [1, 0, 0], angle = 30 }\nrotation = { axis = [0, 0, 1], angle = 40 }\n");
    const scene::Scene back = roundTrip(s, true);
    std::vector<scene::ObjectState> a, b;
    scene::evaluateScene(s, 0, a);
    scene::evaluateScene(back, 0, b);
    CHECK(difference(a[0].world, b[0].world) < 4e-6);
    CHECK(back.output.frameCount == 1);
    CHECK_FALSE(back.objects[0].track.curve);
}
