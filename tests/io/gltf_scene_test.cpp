// A glTF asset as the scene: its nodes become objects and one animation's
// channels play exactly as glTF 2.0 says. Every expected value is a closed
// form written here.
#include <doctest/doctest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "gltf_fixture.hpp"
#include "scene_test_support.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/io/scene_loader.hpp"
#include "text_checks.hpp"

using namespace versor;

namespace {
std::string withCameras(const std::string& json, const std::string& cameras) {
    // The fixture writes no cameras; they go in before the closing brace.
    return json.substr(0, json.size() - 1) + ",\"cameras\":[" + cameras + "]}";
}
}  // namespace
using versor::Quatd;
using scene::Vec3;
namespace fs = std::filesystem;

namespace {
constexpr double kPi = std::numbers::pi;

// A folder of this process's own: CTest runs each test case as its own
// process, side by side, and they all write asset.gltf.
fs::path assetFolder() {
    const fs::path dir = fs::path(VERSOR_TEST_SCRATCH_DIR) / ("gltf-scene-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

io::LoadResult loadAsset(const std::string& name, const std::string& json, const std::string& animation = "") {
    const fs::path file = assetFolder() / name;
    std::ofstream(file, std::ios::binary) << json;
    io::LoadOptions options;
    options.animation = animation;
    return io::loadSceneFile(file.string(), options);
}

scene::Scene sceneOf(const std::string& json, const std::string& animation = "") {
    auto r = loadAsset("asset.gltf", json, animation);
    INFO(test::messages(r));
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

std::string errorOf(const std::string& json) {
    auto r = loadAsset("bad.gltf", json);
    CHECK_FALSE(r.scene);
    return test::messages(r);
}

/// q for `degrees` about the unit `axis`, in closed form.
Quatd about(Vec3 axis, double degrees) {
    const double h = degrees * kPi / 360;
    return Quatd::fromWxyz(std::cos(h), std::sin(h) * axis.x, std::sin(h) * axis.y, std::sin(h) * axis.z);
}

void checkNear(const Quatd& got, const Quatd& want, double tolerance = 1e-7) {
    INFO("got (" << got.w() << ", " << got.x() << ", " << got.y() << ", " << got.z() << "), want (" << want.w() << ", " << want.x()
                 << ", " << want.y() << ", " << want.z() << ")");
    CHECK(std::abs(got.w() - want.w()) <= tolerance);
    CHECK(std::abs(got.x() - want.x()) <= tolerance);
    CHECK(std::abs(got.y() - want.y()) <= tolerance);
    CHECK(std::abs(got.z() - want.z()) <= tolerance);
}

void checkNear(const Vec3& got, const Vec3& want, double tolerance = 1e-6) {
    INFO("got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", " << want.y << ", " << want.z << ")");
    CHECK(glm::length(got - want) <= tolerance);
}

/// xyzw floats of a quaternion, as glTF stores them.
std::vector<float> xyzw(std::initializer_list<Quatd> qs) {
    std::vector<float> out;
    for (const Quatd& q : qs) out.insert(out.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
    return out;
}

std::string sampler(int input, int output, const std::string& interpolation) {
    return "{\"input\":" + std::to_string(input) + ",\"output\":" + std::to_string(output) + ",\"interpolation\":\"" +
           interpolation + "\"}";
}
std::string channel(int sampler, int node, const std::string& path) {
    return "{\"sampler\":" + std::to_string(sampler) + ",\"target\":{\"node\":" + std::to_string(node) + ",\"path\":\"" + path + "\"}}";
}
}  // namespace

TEST_CASE("glTF: nodes become objects, and a LINEAR rotation channel is the slerp along the shorter arc") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1, 2}, "SCALAR");
    // 0°, 90° about y, then 180°+ stored negated: the shorter arc from 90° is
    // towards 180° whatever the sign, and at t = 1.5 is 135°.
    const Quatd k2 = about({0, 1, 0}, 180);
    const int rotations = f.floats(xyzw({about({0, 1, 0}, 0), about({0, 1, 0}, 90), -k2}), "VEC4");
    const std::string json = f.json("{\"name\":\"arm\",\"mesh\":" + std::to_string(mesh) + ",\"translation\":[1,2,3]}",
                                    "{\"samplers\":[" + sampler(times, rotations, "LINEAR") + "],\"channels\":[" +
                                        channel(0, 0, "rotation") + "]}");
    const scene::Scene s = sceneOf(json);
    REQUIRE(s.objects.size() == 1);
    const scene::Object& arm = s.objects[0];
    CHECK(arm.name == "arm");
    REQUIRE(arm.mesh);
    CHECK(arm.mesh->triangleCount() == 1);
    CHECK(arm.position == Vec3{1, 2, 3});
    CHECK(s.output.frameCount == 61);  // 2 s at 30 fps, both ends drawn
    checkNear(scene::evaluateRotation(arm.track, 0.5), about({0, 1, 0}, 45));
    // Exactly at a key time, that key (float-rounded as stored).
    checkNear(scene::evaluateRotation(arm.track, 1.0), about({0, 1, 0}, 90), 1e-7);
    checkNear(scene::evaluateRotation(arm.track, 1.5), about({0, 1, 0}, 135));
    // Before the first key the first value, after the last the last.
    checkNear(scene::evaluateRotation(arm.track, -1), Quatd::fromWxyz(1, 0, 0, 0));
    checkNear(scene::evaluateRotation(arm.track, 9), -k2);
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, 0.5, states);
    const glm::dvec3 tip = glm::dvec3(states[0].world * glm::dvec4(1, 0, 0, 1));
    checkNear(Vec3{tip.x, tip.y, tip.z}, Vec3{1 + std::cos(kPi / 4), 2, 3 - std::sin(kPi / 4)});
}

TEST_CASE("glTF: the last key is drawn when it falls between frames (ceil(D·fps) + 1 frames, the last clamped)") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    // BoxAnimated's last key, 3.708 s: at 30 fps, 111.24 frames, so frames 0..112.
    const float end = 3.708f;
    const int times = f.floats({0, end}, "SCALAR");
    const int rotations = f.floats(xyzw({about({0, 1, 0}, 0), about({0, 1, 0}, 90)}), "VEC4");
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, rotations, "LINEAR") + "],\"channels\":[" +
                                        channel(0, 0, "rotation") + "]}");
    const scene::Scene s = sceneOf(json);
    const std::int64_t frames = std::int64_t(std::ceil(double(end) * 30)) + 1;
    CHECK(frames == 113);
    CHECK(s.output.frameCount == frames);
    CHECK(s.output.timeOfFrame(frames - 1) == double(end));
    checkNear(scene::evaluateRotation(s.objects[0].track, s.output.timeOfFrame(frames - 1)), about({0, 1, 0}, 90));
}

TEST_CASE("glTF: --fps samples the asset's animation at another rate, its seconds unchanged") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 2}, "SCALAR");
    const int rotations = f.floats(xyzw({about({0, 1, 0}, 0), about({0, 1, 0}, 90)}), "VEC4");
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, rotations, "LINEAR") + "],\"channels\":[" +
                                        channel(0, 0, "rotation") + "]}");
    const fs::path file = assetFolder() / "fps.gltf";
    std::ofstream(file, std::ios::binary) << json;
    io::LoadOptions options;
    options.fps = 24;
    const auto r = io::loadSceneFile(file.string(), options);
    INFO(test::messages(r));
    REQUIRE(r.scene);
    CHECK(r.scene->output.fps == 24);
    CHECK(r.scene->output.frameCount == 2 * 24 + 1);
    // Frame 12 is t = 0.5 s: a quarter of the way, 22.5° about y.
    checkNear(scene::evaluateRotation(r.scene->objects[0].track, r.scene->output.timeOfFrame(12)), about({0, 1, 0}, 22.5));
}

TEST_CASE("glTF: STEP holds each key until the next, and translation and scale channels move the node") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    const int moves = f.floats({0, 0, 0, 1, 2, 3}, "VEC3");
    const int sizes = f.floats({1, 1, 1, 3, 3, 3}, "VEC3");
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, moves, "STEP") + "," + sampler(times, sizes, "LINEAR") +
                                        "],\"channels\":[" + channel(0, 0, "translation") + "," + channel(1, 0, "scale") + "]}");
    const scene::Scene s = sceneOf(json);
    const scene::Object& o = s.objects[0];
    CHECK(o.name == "node_0");
    REQUIRE(o.translationCurve);
    REQUIRE(o.scaleCurve);
    checkNear(scene::evaluateCurve(*o.translationCurve, 0.999), Vec3{0, 0, 0});
    checkNear(scene::evaluateCurve(*o.translationCurve, 1.0), Vec3{1, 2, 3});
    checkNear(scene::evaluateCurve(*o.scaleCurve, 0.25), Vec3{1.5, 1.5, 1.5});
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, 0.5, states);
    const glm::dvec3 p = glm::dvec3(states[0].world * glm::dvec4(1, 1, 0, 1));
    checkNear(Vec3{p.x, p.y, p.z}, Vec3{2, 2, 0});  // scaled by 2, not yet moved
}

TEST_CASE("glTF: a CUBICSPLINE channel is the Hermite spline with tangents scaled by the key interval") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 2}, "SCALAR");
    // Per key: in-tangent, value, out-tangent. x goes 0 -> 1 over 2 s leaving
    // key 0 at slope 1 and arriving at slope 0.
    const int values = f.floats({0, 0, 0, 0, 0, 0, 1, 0, 0, /**/ 0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, values, "CUBICSPLINE") + "],\"channels\":[" +
                                        channel(0, 0, "translation") + "]}");
    const scene::Scene s = sceneOf(json);
    const auto& curve = *s.objects[0].translationCurve;
    for (const double t : {0.0, 0.3, 1.0, 1.7, 2.0}) {
        const double u = t / 2;
        // p(s) = (-2s³ + 3s²)·1 + (s³ - 2s² + s)·dt·1, dt = 2
        const double x = (-2 * u * u * u + 3 * u * u) + (u * u * u - 2 * u * u + u) * 2;
        checkNear(scene::evaluateCurve(curve, t), Vec3{x, 0, 0}, 1e-12);
    }
}

TEST_CASE("glTF: normalized SHORT and BYTE rotation keys decode as the spec says, -32768 and -128 included") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    // xyzw: identity, then 180° about x written as x = -32768 (decodes to -1, not -1.00003).
    const int shortKeys = f.shorts({0, 0, 0, 32767, -32768, 0, 0, 0}, "VEC4");
    const int byteKeys = f.bytes({0, 0, 0, 127, -128, 0, 0, 0}, "VEC4");
    const std::string json = f.json(
        "{\"mesh\":" + std::to_string(mesh) + "},{\"mesh\":" + std::to_string(mesh) + "}",
        "{\"samplers\":[" + sampler(times, shortKeys, "STEP") + "," + sampler(times, byteKeys, "LINEAR") + "],\"channels\":[" +
            channel(0, 0, "rotation") + "," + channel(1, 1, "rotation") + "]}");
    const scene::Scene s = sceneOf(json);
    for (const scene::Object& o : s.objects) {
        REQUIRE(o.track.curve);
        CHECK(o.track.curve->values[0] == Quatd::fromWxyz(1, 0, 0, 0));
        CHECK(o.track.curve->values[1] == Quatd::fromWxyz(0, -1, 0, 0));
    }
    // The LINEAR one at t = 0.5: identity to 180° about x (the sign of x does
    // not change the rotation; the arc is 90° about -x).
    checkNear(scene::evaluateRotation(s.objects[1].track, 0.5), about({-1, 0, 0}, 90));
}

TEST_CASE("glTF: CUBICSPLINE with normalized BYTE and SHORT keys: values and tangents decoded, only the result normalized") {
    // Per key xyzw: in-tangent, value, out-tangent. The values sit off the
    // unit sphere as quantized keys do; the spec (Appendix C) takes the
    // Hermite spline of the decoded numbers and normalizes its result.
    const std::vector<int> ints = {0, 0, 0, 0, /**/ 0, 0, 0, 1, /**/ 0, 40, 0, -30,
                                   0, 30, 0, -50, /**/ 0, 90, 0, 90, /**/ 0, 0, 0, 0};
    const double dt = 1.5;
    for (const bool shortKeys : {false, true}) {
        CAPTURE(shortKeys);
        test::GltfFixture f;
        const int mesh = f.triangleMesh();
        const int times = f.floats({0, float(dt)}, "SCALAR");
        // BYTE keys as written; SHORT keys scaled by 256 (the same directions, their own rounding).
        std::vector<std::int8_t> b;
        std::vector<std::int16_t> sh;
        for (const int v : ints) b.push_back(std::int8_t(v == 1 ? 127 : v)), sh.push_back(std::int16_t(v == 1 ? 32767 : v * 256));
        const int values = shortKeys ? f.shorts(sh, "VEC4") : f.bytes(b, "VEC4");
        const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                        "{\"samplers\":[" + sampler(times, values, "CUBICSPLINE") + "],\"channels\":[" +
                                            channel(0, 0, "rotation") + "]}");
        const scene::Scene s = sceneOf(json);
        // The spec's decoding: max(c / 127, -1) or max(c / 32767, -1).
        const auto decoded = [&](std::size_t slot) {
            std::array<double, 4> xyzw{};
            for (std::size_t c = 0; c < 4; ++c)
                xyzw[c] = shortKeys ? std::max(sh[4 * slot + c] / 32767.0, -1.0) : std::max(b[4 * slot + c] / 127.0, -1.0);
            return xyzw;
        };
        const auto v0 = decoded(1), b0 = decoded(2), a1 = decoded(3), v1 = decoded(4);
        for (const double t : {0.2, 0.75, 1.3}) {
            const double u = t / dt, u2 = u * u, u3 = u2 * u;
            std::array<double, 4> q{};
            for (std::size_t c = 0; c < 4; ++c)
                q[c] = (2 * u3 - 3 * u2 + 1) * v0[c] + (u3 - 2 * u2 + u) * dt * b0[c] + (-2 * u3 + 3 * u2) * v1[c] + (u3 - u2) * dt * a1[c];
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            checkNear(scene::evaluateRotation(s.objects[0].track, t), Quatd::fromXyzw(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm), 1e-14);
        }
        // At a key: that key's value, normalized.
        const double n1 = std::sqrt(v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2] + v1[3] * v1[3]);
        checkNear(scene::evaluateRotation(s.objects[0].track, dt), Quatd::fromXyzw(v1[0] / n1, v1[1] / n1, v1[2] / n1, v1[3] / n1), 1e-15);
    }
}

TEST_CASE("glTF: sparse accessors substitute their values, over a bufferView or over zeros") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1, 2}, "SCALAR");
    const Quatd id = about({0, 1, 0}, 0);
    const int dense = f.floats(xyzw({id, id, id}), "VEC4");
    const Quatd turned = about({0, 1, 0}, 90);
    const int rotations = f.sparseFloats(3, "VEC4", dense, {1}, xyzw({turned}));
    const int moves = f.sparseFloats(3, "VEC3", -1, {0, 2}, {1, 0, 0, 0, 0, 7});
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, rotations, "LINEAR") + "," + sampler(times, moves, "LINEAR") +
                                        "],\"channels\":[" + channel(0, 0, "rotation") + "," + channel(1, 0, "translation") + "]}");
    const scene::Scene s = sceneOf(json);
    const scene::Object& o = s.objects[0];
    checkNear(o.track.curve->values[0], id);
    checkNear(o.track.curve->values[1], turned, 1e-7);
    checkNear(o.track.curve->values[2], id);
    checkNear(o.translationCurve->values[0], Vec3{1, 0, 0});
    checkNear(o.translationCurve->values[1], Vec3{0, 0, 0});  // not substituted: zero
    checkNear(o.translationCurve->values[2], Vec3{0, 0, 7});

    // Indices that do not increase, or point past the accessor, are errors at the channel's sampler.
    test::GltfFixture g;
    const int m = g.triangleMesh();
    const int t = g.floats({0, 1, 2}, "SCALAR");
    const int unordered = g.sparseFloats(3, "VEC3", -1, {2, 1}, {1, 0, 0, 0, 1, 0});
    const int past = g.sparseFloats(3, "VEC3", -1, {3}, {1, 0, 0});
    const auto bad = [&](int accessor) {
        return errorOf(g.json("{\"mesh\":" + std::to_string(m) + "}",
                              "{\"samplers\":[" + sampler(t, accessor, "LINEAR") + "],\"channels\":[" + channel(0, 0, "translation") + "]}"));
    };
    CHECK_CONTAINS(bad(unordered),
                   "animations[0].samplers[0].output: (accessor " + std::to_string(unordered) + "): its sparse indices must increase strictly; index 1 does not");
    CHECK_CONTAINS(bad(past), "its sparse index 0 is past the accessor's 3 elements");
}

TEST_CASE("glTF: a hierarchy's world matrices compose parent and child, and --animation picks one of several") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    const int spin = f.floats(xyzw({about({0, 0, 1}, 0), about({0, 0, 1}, 90)}), "VEC4");
    const int lift = f.floats({0, 0, 0, 0, 5, 0}, "VEC3");
    const std::string nodes = "{\"name\":\"base\",\"children\":[1],\"translation\":[10,0,0]},"
                              "{\"name\":\"tip\",\"mesh\":" + std::to_string(mesh) + ",\"translation\":[1,0,0]}";
    const std::string animations = "{\"name\":\"spin\",\"samplers\":[" + sampler(times, spin, "LINEAR") + "],\"channels\":[" +
                                   channel(0, 0, "rotation") + "]},{\"name\":\"lift\",\"samplers\":[" +
                                   sampler(times, lift, "LINEAR") + "],\"channels\":[" + channel(0, 1, "translation") + "]}";
    const std::string json = f.json(nodes, animations, "{\"nodes\":[0]}");
    std::vector<scene::ObjectState> states;

    const scene::Scene spinning = sceneOf(json);
    REQUIRE(spinning.objects.size() == 2);
    CHECK(spinning.objects[1].parent == std::size_t(0));
    scene::evaluateScene(spinning, 1, states);
    glm::dvec3 p = glm::dvec3(states[1].world * glm::dvec4(0, 0, 0, 1));
    checkNear(Vec3{p.x, p.y, p.z}, Vec3{10, 1, 0});  // the tip's offset turned 90° about z

    for (const std::string pick : {"lift", "1"}) {
        const scene::Scene lifting = sceneOf(json, pick);
        scene::evaluateScene(lifting, 0.5, states);
        p = glm::dvec3(states[1].world * glm::dvec4(0, 0, 0, 1));
        checkNear(Vec3{p.x, p.y, p.z}, Vec3{10, 2.5, 0});  // the channel replaces the node's translation
    }
    CHECK_CONTAINS(test::messages(loadAsset("a.gltf", json, "jump")),
                   "no animation named or numbered jump; the file has 0 (\"spin\"), 1 (\"lift\")");
}

TEST_CASE("glTF: a malformed animation is an error naming the JSON path of the fault") {
    const auto build = [](std::vector<float> timeValues, std::vector<float> rotationValues, const std::string& interpolation,
                          const std::string& extraNodes = "", const std::string& node0 = "") {
        test::GltfFixture f;
        const int mesh = f.triangleMesh();
        const int times = f.floats(timeValues, "SCALAR");
        const int rotations = f.floats(rotationValues, "VEC4");
        return f.json((node0.empty() ? "{\"mesh\":" + std::to_string(mesh) + "}" : node0) + extraNodes,
                      "{\"samplers\":[" + sampler(times, rotations, interpolation) + "],\"channels\":[" +
                          channel(0, 0, "rotation") + "]}");
    };
    const std::vector<float> two = {0, 0, 0, 1, 0, 0, 0, 1};
    CHECK_CONTAINS(errorOf(build({0, 0}, two, "LINEAR")),
                   "error: animations[0].samplers[0].input: key times must increase strictly; time 1 does not");
    CHECK_CONTAINS(errorOf(build({0, NAN}, two, "LINEAR")),
                   "animations[0].samplers[0].input: key time 1 is not a finite number");
    CHECK_CONTAINS(errorOf(build({0, 1, 2}, two, "LINEAR")),
                   "animations[0].samplers[0].output: holds 2 values for 3 key times; LINEAR needs 3");
    CHECK_CONTAINS(errorOf(build({0, 1}, two, "CUBICSPLINE")), "CUBICSPLINE needs 6");
    CHECK_CONTAINS(errorOf(build({0, 1}, {0, 0, 0, 1, 0, 0, 0, 0}, "LINEAR")),
                   "animations[0].samplers[0].output: key 1 is the zero quaternion");
    CHECK_CONTAINS(errorOf(build({0, 1}, {0, 0, 0, 1, 0, INFINITY, 0, 1}, "LINEAR")), "value 1 is not finite");
    CHECK_CONTAINS(errorOf(build({0, 1}, two, "SMOOTH")),
                   "animations[0].samplers[0].interpolation: expected \"STEP\", \"LINEAR\" or \"CUBICSPLINE\"");
    CHECK_CONTAINS(errorOf(build({0, 1}, two, "LINEAR", "", "{\"matrix\":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1]}")),
                   "animations[0].channels[0]: animates node 0, which has a matrix");
    // A node with two parents, and a cycle.
    CHECK_CONTAINS(errorOf(build({0, 1}, two, "LINEAR", ",{\"children\":[2]},{}", "{\"children\":[2]}")),
                   "nodes[2]: reached twice");
    CHECK_CONTAINS(errorOf(build({0, 1}, two, "LINEAR", ",{\"children\":[0]}", "{\"children\":[1]}")),
                   "nodes: every node is another's child");
}

TEST_CASE("glTF: morph target weights play STEP, LINEAR and CUBICSPLINE, default to the mesh's, and an asset without animation is one frame") {
    // A triangle with two morph targets; the weights channel's values are
    // checked against closed forms at times between and on the keys.
    const auto build = [](const std::string& interpolation, const std::vector<float>& values, const std::string& meshWeights) {
        test::GltfFixture f;
        const int position = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
        const int up = f.floats({0, 0, 0, 0, 0, 0, 0, 1, 0}, "VEC3");
        const int right = f.floats({0, 0, 0, 1, 0, 0, 0, 0, 0}, "VEC3");
        f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"targets\":[{\"POSITION\":" +
               std::to_string(up) + "},{\"POSITION\":" + std::to_string(right) + "}]}]" + meshWeights + "}");
        const int times = f.floats({0, 2}, "SCALAR");
        const int weights = f.floats(values, "SCALAR");
        return f.json("{\"mesh\":0}", "{\"samplers\":[" + sampler(times, weights, interpolation) + "],\"channels\":[" +
                                         channel(0, 0, "weights") + "]}");
    };
    std::vector<scene::ObjectState> states;
    const auto weightsAt = [&](const scene::Scene& s, double t) {
        scene::evaluateScene(s, t, states);
        return states[0].morphWeights;
    };
    // Keys: (0, 1) at t = 0 and (1, 0.5) at t = 2.
    const scene::Scene linear = sceneOf(build("LINEAR", {0, 1, 1, 0.5f}, ""));
    CHECK(linear.objects[0].mesh->morphTargets.size() == 2);
    CHECK(weightsAt(linear, 0.5)[0] == doctest::Approx(0.25));
    CHECK(weightsAt(linear, 0.5)[1] == doctest::Approx(0.875));
    CHECK(weightsAt(linear, 3)[1] == doctest::Approx(0.5));
    const scene::Scene step = sceneOf(build("STEP", {0, 1, 1, 0.5f}, ""));
    CHECK(weightsAt(step, 1.99)[0] == 0);
    CHECK(weightsAt(step, 2)[0] == 1);
    // CUBICSPLINE: per key in-tangents, values, out-tangents, two weights each.
    // Weight 0 from 0 to 1 with out-tangent 0.5 and in-tangent 0 (scaled by the
    // 2 s interval): at s = 1/2 the Hermite basis gives 0.5 + (1/8)·2·0.5 = 0.625.
    const scene::Scene cubic = sceneOf(build("CUBICSPLINE", {0, 0, 0, 1, 0.5f, 0, 0, 0, 1, 0.5f, 0, 0}, ""));
    CHECK(weightsAt(cubic, 1)[0] == doctest::Approx(0.625));
    CHECK(weightsAt(cubic, 1)[1] == doctest::Approx(0.75));
    // Without a channel: the mesh's default weights.
    test::GltfFixture f;
    const int position = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const int up = f.floats({0, 0, 0, 0, 0, 0, 0, 1, 0}, "VEC3");
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"targets\":[{\"POSITION\":" +
           std::to_string(up) + "}]}],\"weights\":[0.75]}");
    CHECK(weightsAt(sceneOf(f.json("{\"mesh\":0}", "")), 0) == std::vector<double>{0.75});
    // A weights channel on a mesh without morph targets is an error.
    test::GltfFixture g;
    const int mesh = g.triangleMesh();
    const int times = g.floats({0, 1}, "SCALAR");
    const int weights = g.floats({0, 1}, "SCALAR");
    CHECK_CONTAINS(errorOf(g.json("{\"mesh\":" + std::to_string(mesh) + "}", "{\"samplers\":[" + sampler(times, weights, "LINEAR") + "],\"channels\":[" + channel(0, 0, "weights") + "]}")),
                   "animations[0].channels[0]: animates the weights of node 0, whose mesh has no morph targets");

    test::GltfFixture still;
    const int m = still.triangleMesh();
    const scene::Scene s = sceneOf(still.json("{\"mesh\":" + std::to_string(m) + ",\"rotation\":[0,0,0.7071068,0.7071068]}", ""));
    CHECK(s.output.frameCount == 1);
    checkNear(scene::evaluateRotation(s.objects[0].track, 0), about({0, 0, 1}, 90), 1e-7);
}

TEST_CASE("glTF: the asset's camera is looked through, and --camera picks one or none") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    // A camera 10 units up +z under a parent turned 90° about y: it sits at
    // (10, 0, 0) looking down -x. Another, orthographic, named "top".
    const Quatd quarter = about({0, 1, 0}, 90);
    const std::string nodes =
        "{\"mesh\":" + std::to_string(mesh) + "},"
        "{\"name\":\"rig\",\"rotation\":[" + std::to_string(quarter.x()) + "," + std::to_string(quarter.y()) + "," +
        std::to_string(quarter.z()) + "," + std::to_string(quarter.w()) + "],\"children\":[2]},"
        "{\"name\":\"eye\",\"camera\":0,\"translation\":[0,0,10]},"
        "{\"name\":\"above\",\"camera\":1,\"translation\":[0,5,0],\"rotation\":[-0.70710678,0,0,0.70710678]}";
    const std::string json = withCameras(f.json(nodes, "", "{\"nodes\":[0,1,3]}"),
                                         "{\"type\":\"perspective\",\"perspective\":{\"yfov\":0.5,\"znear\":0.1}},"
                                         "{\"name\":\"top\",\"type\":\"orthographic\",\"orthographic\":{\"xmag\":2,\"ymag\":1.5,\"znear\":0.1,\"zfar\":100}}");
    const scene::Scene s = sceneOf(json);
    REQUIRE(s.camera);
    checkNear(s.camera->position, Vec3{10, 0, 0}, 1e-5);
    checkNear(s.camera->target, Vec3{9, 0, 0}, 1e-5);
    checkNear(s.camera->up, Vec3{0, 1, 0}, 1e-6);
    CHECK(s.camera->fovDegrees == doctest::Approx(0.5 * 180 / kPi));
    CHECK(s.camera->projection == scene::Projection::Perspective);

    io::LoadOptions pick;
    for (const std::string name : {"top", "above", "1"}) {
        pick.camera = name;
        const fs::path file = assetFolder() / "cameras.gltf";
        std::ofstream(file, std::ios::binary) << json;
        const auto r = io::loadSceneFile(file.string(), pick);
        REQUIRE(r.scene);
        REQUIRE(r.scene->camera);
        CHECK(r.scene->camera->projection == scene::Projection::Orthographic);
        CHECK(r.scene->camera->height == doctest::Approx(3));
        checkNear(r.scene->camera->position, Vec3{0, 5, 0}, 1e-6);
        checkNear(r.scene->camera->target, Vec3{0, 4, 0}, 1e-6);  // turned -90° about x: looking down
        checkNear(r.scene->camera->up, Vec3{0, 0, -1}, 1e-6);
    }
    pick.camera = "auto";
    const fs::path file = assetFolder() / "cameras.gltf";
    CHECK_FALSE(io::loadSceneFile(file.string(), pick).scene->camera);
    pick.camera = "side";
    const auto none = io::loadSceneFile(file.string(), pick);
    CHECK_FALSE(none.scene);
    CHECK_CONTAINS(test::messages(none),
                   "cameras: no camera in the scene's nodes is named or numbered side; the file has 0, 1 (\"top\")");
}

TEST_CASE("glTF: primitives of different materials, and COLOR_0, become vertex colours in sRGB") {
    test::GltfFixture f;
    const int left = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const int right = f.floats({2, 0, 0, 3, 0, 0, 2, 1, 0}, "VEC3", true);
    const int color0 = f.floats({1, 1, 1, 0.5f, 0.5f, 0.5f, 0, 0, 0}, "VEC3");
    f.materials = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0,0,1]}},{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2,0.2,1,1]}}";
    const int mesh = f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(left) + "},\"material\":0},"
                            "{\"attributes\":{\"POSITION\":" + std::to_string(right) + ",\"COLOR_0\":" + std::to_string(color0) +
                            "},\"material\":1}]}");
    const scene::Scene s = sceneOf(f.json("{\"mesh\":" + std::to_string(mesh) + "}", ""));
    const scene::Mesh& m = *s.objects[0].mesh;
    REQUIRE(m.hasVertexColors);
    const auto srgb = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
    const auto colorAt = [&](float x, float y) {
        for (const scene::Vertex& v : m.vertices)
            if (v.position.x == x && v.position.y == y) return Vec3{v.color.x, v.color.y, v.color.z};
        FAIL("no vertex at (" << x << ", " << y << ")");
        return Vec3{};
    };
    checkNear(colorAt(0, 0), Vec3{1, 0, 0});
    checkNear(colorAt(2, 0), Vec3{srgb(0.2), srgb(0.2), 1});             // COLOR_0 white times the factor
    checkNear(colorAt(3, 0), Vec3{srgb(0.1), srgb(0.1), srgb(0.5)});     // COLOR_0 0.5 times the factor
    checkNear(colorAt(2, 1), Vec3{0, 0, 0});

    // One material for the whole mesh: no vertex colours, the object takes its colour.
    test::GltfFixture one;
    const int p = one.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    one.materials = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.5,0.25,1,1]}}";
    const int single = one.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(p) + "},\"material\":0}]}");
    const scene::Scene plain = sceneOf(one.json("{\"mesh\":" + std::to_string(single) + "}", ""));
    CHECK_FALSE(plain.objects[0].mesh->hasVertexColors);
    checkNear(plain.objects[0].color, Vec3{srgb(0.5), srgb(0.25), 1});
}

TEST_CASE("glTF: a TOML scene places an asset as an object's children, its animation offset and sped up") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    const int keys = f.floats(xyzw({about({0, 0, 1}, 0), about({0, 0, 1}, 90)}), "VEC4");
    const std::string json = f.json("{\"name\":\"blade\",\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, keys, "LINEAR") + "],\"channels\":[" + channel(0, 0, "rotation") + "]}");
    const fs::path dir = fs::path(VERSOR_TEST_SCRATCH_DIR) / "gltf-placed";
    fs::create_directories(dir);
    std::ofstream(dir / "fan.gltf", std::ios::binary) << json;
    const auto load = [&](const std::string& text) { return io::loadSceneText(text, "scene.toml", dir.string()); };

    const auto placed = load("[[object]]\nname = \"fan\"\nasset = \"fan.gltf\"\nposition = [5, 0, 0]\ntime_offset = 0.5\nspeed = 2\n"
                             "[[object]]\nname = \"tag\"\nmesh = \"cube\"\nparent = \"fan/blade\"\n");
    INFO(test::messages(placed));
    REQUIRE(placed.scene);
    const scene::Scene& s = *placed.scene;
    REQUIRE(s.objects.size() == 3);
    CHECK(s.objects[1].name == "fan/blade");
    CHECK(s.objects[1].parent == std::size_t(0));
    CHECK(s.objects[2].parent == std::size_t(1));  // a TOML object can hang from an asset's node
    // The curve's time 1 is the scene's 0.5 + 1/2: 31 frames at 30 fps.
    CHECK(s.output.frameCount == 31);
    checkNear(scene::evaluateRotation(s.objects[1].track, 0.25), about({0, 0, 1}, 0));   // before its start
    checkNear(scene::evaluateRotation(s.objects[1].track, 0.75), about({0, 0, 1}, 45));  // curve time 0.5
    checkNear(scene::evaluateRotation(s.objects[1].track, 1.0), about({0, 0, 1}, 90), 1e-7);
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, 1.0, states);
    const glm::dvec3 tip = glm::dvec3(states[1].world * glm::dvec4(1, 0, 0, 1));
    checkNear(Vec3{tip.x, tip.y, tip.z}, Vec3{5, 1, 0}, 1e-6);

    const auto errors = [&](const std::string& text) {
        const auto r = load(text);
        CHECK_FALSE(r.scene);
        return test::messages(r);
    };
    CHECK_CONTAINS(errors("[[object]]\nname = \"x\"\nasset = \"fan.gltf\"\nmesh = \"cube\"\n"),
                   "scene.toml:3:9: error: object[0].asset: give an object a mesh or an asset, not both");
    std::ofstream(dir / "box.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK_CONTAINS(errors("[[object]]\nname = \"x\"\nasset = \"box.obj\"\n"), "object[0].asset: expected a glTF asset");
    CHECK_CONTAINS(errors("[[object]]\nname = \"x\"\nasset = \"fan.gltf\"\nanimation = \"spin\"\n"),
                   "scene.toml:3:9: error: object[0].asset: fan.gltf: animations: no animation named or numbered spin");
    CHECK_CONTAINS(errors("[[object]]\nname = \"x\"\nasset = \"fan.gltf\"\nspeed = 0\n"), "object[0].speed: ");
    CHECK_CONTAINS(errors("[[object]]\nname = \"x\"\nasset = \"../outside.gltf\"\n"), "object[0].asset: the glTF asset: ");
}

TEST_CASE("glTF: a LINEAR step of exactly 180 degrees (dot = 0) turns the way the stored keys say, without negation") {
    test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    // Identity, then 180° about +z stored as (0, 0, 1, 0): their dot is exactly 0.
    const int plus = f.floats({0, 0, 0, 1, 0, 0, 1, 0}, "VEC4");
    const int minus = f.floats({0, 0, 0, 1, 0, 0, -1, 0}, "VEC4");
    const scene::Scene s = sceneOf(f.json("{\"mesh\":" + std::to_string(mesh) + "},{\"mesh\":" + std::to_string(mesh) + "}",
                                          "{\"samplers\":[" + sampler(times, plus, "LINEAR") + "," + sampler(times, minus, "LINEAR") +
                                              "],\"channels\":[" + channel(0, 0, "rotation") + "," + channel(1, 1, "rotation") + "]}"));
    checkNear(scene::evaluateRotation(s.objects[0].track, 0.5), about({0, 0, 1}, 90));
    checkNear(scene::evaluateRotation(s.objects[1].track, 0.5), about({0, 0, -1}, 90));
}
