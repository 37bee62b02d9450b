// versor scenes written as glTF and read back as scenes: at every frame's
// time the asset's world matrices are the scene's, to float32 rounding.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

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

TEST_CASE("export: a camera that follows an object is refused, a camera that stays is written") {
    const std::string objects = "[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                                "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 1, axis = [0, 1, 0], angle = 90 }]\n";
    for (const char* camera : {"[camera]\nparent = \"o\"\nposition = [0, 1, 5]\n",
                               "[camera]\nparent = \"o\"\nfollow = \"position\"\nposition = [0, 1, 5]\n",
                               "[camera]\nposition = [0, 1, 5]\ntarget = \"o\"\n"}) {
        CAPTURE(camera);
        const scene::Scene s = test::loadValid(std::string(camera) + objects);
        REQUIRE(s.camera);
        REQUIRE(s.camera->follows());
        const auto refusal = io::exportRefusal(s);
        REQUIRE(refusal);
        CHECK_CONTAINS(*refusal, "the camera follows an object");
    }
    const scene::Scene still = test::loadValid("[camera]\nposition = [0, 1, 5]\n" + objects);
    CHECK_FALSE(io::exportRefusal(still));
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

namespace {
// A folder of this process's own for a test's files.
fs::path exportScratch(const std::string& name) {
    const fs::path dir = fs::path(VERSOR_TEST_SCRATCH_DIR) / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// The scene at `dir`/scene.toml exported with `keys`, and read back: the asset's scene.
scene::Scene exportedAndRead(const scene::Scene& s, io::ExportKeys keys, const fs::path& dir) {
    std::string bytes;
    REQUIRE_FALSE(io::exportRefusal(s, keys));
    const auto problem = io::exportGltf(s, false, bytes, keys);
    REQUIRE_MESSAGE(!problem, problem.value_or(""));
    const fs::path file = dir / "exported.gltf";
    std::ofstream(file, std::ios::binary) << bytes;
    auto r = io::loadSceneFile(file.string());
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

// Uneven sample times (seconds), as a log has them; a turn about y and a walk along x.
const std::vector<double> kLogTimes = {0, 0.13, 0.5, 0.51, 1.1, 1.7, 2};

std::string writeLog(const fs::path& dir, const std::string& objectExtra = "", const std::string& keysExtra = "") {
    std::ostringstream csv;
    csv.precision(17);
    csv << "t,w,x,y,z,px,py,pz\n";
    for (const double t : kLogTimes)
        csv << t << "," << std::cos(0.4 * t) << ",0," << std::sin(0.4 * t) << ",0," << t << ",0,0\n";
    std::ofstream(dir / "log.csv", std::ios::binary) << csv.str();
    return "[output]\nfps = 10\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n" + objectExtra +
           "keys = { file = \"log.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], position = [\"px\", \"py\", \"pz\"]" + keysExtra + " }\n";
}

scene::Scene loadIn(const fs::path& dir, const std::string& text, std::optional<double> fps = std::nullopt) {
    std::ofstream(dir / "scene.toml", std::ios::binary) << text;
    io::LoadOptions options;
    options.fps = fps;
    auto r = io::loadSceneFile((dir / "scene.toml").string(), options);
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

std::vector<double> asFloats(const std::vector<double>& times) {
    std::vector<double> out;
    for (const double t : times) out.push_back(double(float(t)));
    return out;
}
}  // namespace

TEST_CASE("export --keys source: the sampler inputs are the log's own sample times, and the poses there the log's") {
    const fs::path dir = exportScratch("export-source");
    const scene::Scene s = loadIn(dir, writeLog(dir));
    const scene::Scene back = exportedAndRead(s, io::ExportKeys::Source, dir);
    REQUIRE(back.objects.size() == 1);
    const scene::Object& o = back.objects[0];
    REQUIRE(o.track.curve);
    REQUIRE(o.translationCurve);
    // float32 seconds, as glTF holds them.
    CHECK(o.track.curve->times == asFloats(kLogTimes));
    CHECK(o.translationCurve->times == asFloats(kLogTimes));
    CHECK(o.track.curve->interp == scene::CurveInterpolation::Linear);
    for (std::size_t k = 0; k < kLogTimes.size(); ++k) {
        const double t = kLogTimes[k];
        const Quatd expected = Quatd::fromWxyz(std::cos(0.4 * t), 0, std::sin(0.4 * t), 0);
        CHECK(std::abs(dot(scene::keyRotation(*o.track.curve, k), expected)) == doctest::Approx(1).epsilon(1e-6));
        CHECK(o.translationCurve->value(k).x == doctest::Approx(t).epsilon(1e-6));
    }
    // The frames' keys instead: k / fps.
    const scene::Scene frames = exportedAndRead(s, io::ExportKeys::Frames, dir);
    std::vector<double> expected;
    for (int k = 0; k <= 20; ++k) expected.push_back(double(k) / 10);
    CHECK(frames.objects[0].track.curve->times == asFloats(expected));
}

TEST_CASE("export --fps N keys every frame at k / N") {
    const fs::path dir = exportScratch("export-fps");
    for (const double fps : {7.0, 24.0}) {
        const scene::Scene s = loadIn(dir, writeLog(dir), fps);
        const scene::Scene back = exportedAndRead(s, io::ExportKeys::Frames, dir);
        // The last key time 2 s at N fps: ceil(2N) + 1 frames, the last clamped to 2 s.
        const auto n = std::int64_t(std::ceil(2 * fps - 1e-6)) + 1;
        std::vector<double> expected;
        for (std::int64_t k = 0; k < n; ++k) expected.push_back(std::min(double(k) / fps, 2.0));
        CHECK(back.objects[0].track.curve->times == asFloats(expected));
    }
}

TEST_CASE("export --keys source: samples outside the render are left out, and its ends are keyed") {
    const fs::path dir = exportScratch("export-source-ends");
    // Scene time = log time - 0.3; 11 frames at 10 fps: 0 to 1 s.
    std::string text = writeLog(dir, "", ", time_offset = -0.3");
    text.replace(text.find("fps = 10\n"), 9, "fps = 10\nframes = 11\n");
    const scene::Scene s = loadIn(dir, text);
    const scene::Scene back = exportedAndRead(s, io::ExportKeys::Source, dir);
    const scene::QuatCurve& curve = *back.objects[0].track.curve;
    std::vector<double> expected = {0};
    for (const double t : kLogTimes)
        if (t - 0.3 >= 0 && t - 0.3 <= 1) expected.push_back(t - 0.3);
    expected.push_back(1);
    CHECK(curve.times == asFloats(expected));
    // The ends hold the poses the render starts and ends with.
    for (const std::size_t k : {std::size_t(0), curve.keyCount() - 1}) {
        const Quatd drawn = scene::evaluateRotation(s.objects[0].track, expected[k]);
        CHECK(std::abs(dot(scene::keyRotation(curve, k), drawn)) == doctest::Approx(1).epsilon(1e-6));
    }
}

TEST_CASE("export --keys source refuses what glTF would play differently between samples") {
    const fs::path dir = exportScratch("export-source-refusals");
    const auto refusal = [&](const std::string& objectExtra, const std::string& keysExtra) {
        const scene::Scene s = loadIn(dir, writeLog(dir, objectExtra, keysExtra));
        CHECK_FALSE(io::exportRefusal(s, io::ExportKeys::Frames));
        return io::exportRefusal(s, io::ExportKeys::Source).value_or("");
    };
    CHECK_CONTAINS(refusal("", ", interp = \"cubic\""), "\"o\" interpolates its samples cubically");
    CHECK_CONTAINS(refusal("pivot = [0, 1, 0]\n", ""), "\"o\" turns about a pivot");
    CHECK_CONTAINS(refusal("", ", position_interp = \"cubic\""), "moves along a cubic path");
    CHECK_CONTAINS(refusal("", ", position_interp = \"step\""), "moves along a path keyed at other times or interpolated otherwise");
    // Steps on both: glTF's STEP keys play them.
    CHECK(refusal("", ", interp = \"step\", position_interp = \"step\"") == "");
}
