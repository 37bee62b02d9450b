// The automatic camera: the animation's bounding sphere spans `fit` of the
// frame's shorter side, measured on the rendered silhouette, and no frame of
// an animation is clipped.
#include <algorithm>
#include <array>
#include <cmath>

#include <fstream>

#include "gltf_fixture.hpp"
#include "render_test_support.hpp"
#include "test_files.hpp"
#include "versor/render/camera_rig.hpp"

using namespace versor::test;
using versor::image::Image;

namespace {
struct Box {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  ///< inclusive pixel columns and rows from the top
    bool empty() const { return x1 < x0; }
    int width() const { return x1 - x0 + 1; }
    int height() const { return y1 - y0 + 1; }
};

// The pixels that are not the background's colour.
Box silhouette(const Image& image, Rgba background) {
    Box b;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (isObject(image, x, y, background)) {
                b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
                b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
            }
    return b;
}

std::string header(int width, int height, const std::string& camera = "") {
    return "[output]\nsize = [" + std::to_string(width) + ", " + std::to_string(height) +
           "]\nsamples = 1\nbackground = [0, 0, 0]\nfps = 12\nframes = 13\n" + camera;
}
const Rgba kBlack{0, 0, 0, 255};
}  // namespace

TEST_CASE("the automatic camera makes the bounding sphere span fit of the shorter side, in both projections") {
    // An icosphere's vertices lie on its bounding sphere, so its outline is the sphere's (to 0.1%).
    const std::string sphere = "[[object]]\nname = \"s\"\nmesh = { shape = \"icosphere\", subdivisions = 4 }\n"
                               "color = [1, 1, 1]\nposition = [3, -2, 1]\nscale = 1.7\n";
    struct Case {
        int width, height;
        std::string camera;
        double fit;
    };
    const Case cases[] = {
        {96, 64, "", 0.9},  // no [camera]: the default fit
        {64, 96, "", 0.9},  // a tall frame: the width is the shorter side
        {96, 64, "[camera]\nfit = 0.5\n", 0.5},
        {96, 64, "[camera]\nfit = 0.9\nfov = 70\n", 0.9},
        {96, 64, "[camera]\nfit = 0.9\nprojection = \"orthographic\"\n", 0.9},
        {64, 96, "[camera]\nfit = 0.75\nprojection = \"orthographic\"\n", 0.75},
    };
    for (const Case& c : cases) {
        CAPTURE(c.width);
        CAPTURE(c.height);
        CAPTURE(c.camera);
        const Image image = renderText(header(c.width, c.height, c.camera) + sphere);
        const Box b = silhouette(image, kBlack);
        REQUIRE_FALSE(b.empty());
        const double expected = c.fit * std::min(c.width, c.height);
        CHECK(std::abs(b.width() - expected) <= 1.5);
        CHECK(std::abs(b.height() - expected) <= 1.5);
        // Centred in the frame.
        CHECK(std::abs((b.x0 + b.x1 + 1) / 2.0 - c.width / 2.0) <= 1.0);
        CHECK(std::abs((b.y0 + b.y1 + 1) / 2.0 - c.height / 2.0) <= 1.0);
    }
}

TEST_CASE("over every frame of an animation the silhouette is the projected geometry, inside the fitted circle") {
    // A slab swinging about a pivot at its end, then tumbling: it sweeps far from its own centre.
    const std::string scene = header(96, 72) +
                              "[[object]]\nname = \"slab\"\nmesh = \"cube\"\ncolor = [1, 1, 1]\nscale = [1, 0.5, 0.25]\n"
                              "pivot = [-1, 0, 0]\n"
                              "[[object.keys]]\ntime = 0\naxis = [0, 0, 1]\nangle = 0\n"
                              "[[object.keys]]\ntime = 0.5\naxis = [0, 0, 1]\nangle = 150\n"
                              "[[object.keys]]\ntime = 1\naxis = [1, 1, 0]\nangle = 120\n";
    const auto s = parseScene(scene);
    const auto bounds = versor::render::animationBounds(s);
    const auto view = versor::render::makeView(s, bounds, 96.0 / 72.0);
    const double radius = 0.9 * 72 / 2;  // the fitted circle, in pixels
    double farthest = 0;
    std::vector<versor::scene::ObjectState> states;
    for (std::int64_t frame = 0; frame < s.output.frameCount; ++frame) {
        CAPTURE(frame);
        const double t = s.output.timeOfFrame(frame);
        const Image image = renderImage(s, t);
        const Box b = silhouette(image, kBlack);
        REQUIRE_FALSE(b.empty());
        CHECK(b.x0 > 0);  // never touching the border: nothing clipped
        CHECK(b.y0 > 0);
        CHECK(b.x1 < 95);
        CHECK(b.y1 < 71);
        // The cube's corners, projected, bound its silhouette.
        versor::scene::evaluateScene(s, t, states);
        double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec4 local(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1, 1);
            const glm::dvec4 clip = view.projection * view.view * states[0].world * local;
            const double px = (clip.x / clip.w + 1) / 2 * 96, py = (1 - clip.y / clip.w) / 2 * 72;
            lo[0] = std::min(lo[0], px), hi[0] = std::max(hi[0], px);
            lo[1] = std::min(lo[1], py), hi[1] = std::max(hi[1], py);
            const double fromCentre = std::hypot(px - 48, py - 36);
            CHECK(fromCentre <= radius + 0.01);
            farthest = std::max(farthest, fromCentre);
        }
        // A pixel counts when its centre is covered: the silhouette lies within
        // the projected corners, and a sharp corner may miss up to two pixels' centres.
        CHECK(b.x0 + 0.5 >= lo[0] - 0.5);
        CHECK(b.x0 + 0.5 <= lo[0] + 2.0);
        CHECK(b.x1 + 0.5 <= hi[0] + 0.5);
        CHECK(b.x1 + 0.5 >= hi[0] - 2.0);
        CHECK(b.y0 + 0.5 >= lo[1] - 0.5);
        CHECK(b.y0 + 0.5 <= lo[1] + 2.0);
        CHECK(b.y1 + 0.5 <= hi[1] + 0.5);
        CHECK(b.y1 + 0.5 >= hi[1] - 2.0);
    }
    MESSAGE("farthest corner: " << farthest << " of " << radius << " pixels");
    // The sphere is no looser than the sweep needs: seen from three-quarters, the
    // corners of this swing come within 30% of its outline.
    CHECK(farthest > 0.7 * radius);
}

TEST_CASE("the framing holds every frame's geometry, however the motion's period meets any sampling" * doctest::test_suite("without-gl")) {
    // A hub at 1080°/s (one turn every 10 frames at 30 fps) with a child 15
    // units out, over 5111 frames: frames 0, 10, 20, ... all show the child
    // at one place, so a bound from every tenth frame would miss it elsewhere.
    const auto s = parseScene("[output]\nsize = [64, 48]\nfps = 30\nframes = 5111\n"
                              "[[object]]\nname = \"hub\"\nmesh = \"cube\"\nspin = { axis = [0, 1, 0], speed = 1080 }\n"
                              "[[object]]\nname = \"child\"\nmesh = \"cube\"\nparent = \"hub\"\nposition = [15, 0, 0]\n");
    const auto bounds = versor::render::animationBounds(s);
    std::vector<versor::scene::ObjectState> states;
    for (std::int64_t frame = 0; frame < 40; ++frame) {
        CAPTURE(frame);
        versor::scene::evaluateScene(s, s.output.timeOfFrame(frame), states);
        for (std::size_t o = 0; o < 2; ++o) {
            // Each cube's corners lie sqrt(3) from its centre.
            const glm::dvec3 centre(states[o].world * glm::dvec4(0, 0, 0, 1));
            CHECK(glm::length(centre - bounds.center) + std::sqrt(3.0) <= bounds.radius + 1e-9);
        }
    }
    // And no looser than the sweep: the child's circle of radius 15 plus its corners.
    CHECK(bounds.radius <= 15 + std::sqrt(3.0) + 1e-9);
}

TEST_CASE("the framing holds a glTF node moved by a cubic translation, turned and scaled, at every time" * doctest::test_suite("without-gl")) {
    // A triangle whose node travels along a CUBICSPLINE with steep tangents
    // (overshooting its keys' box), turns about z and grows to scale 3 and
    // back; its three corners are checked at 2001 times, not only at frames.
    versor::test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1, 2}, "SCALAR");
    const int moves = f.floats({0, 0, 0, 0, 0, 0, 12, 0, 0, /**/ -9, 4, 0, 5, 2, 0, 9, -4, 0, /**/ 7, 0, 0, 10, 0, 0, 0, 0, 0}, "VEC3");
    const int turns = f.floats({0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1}, "VEC4");
    const int grows = f.floats({1, 1, 1, 3, 3, 3, 1, 1, 1}, "VEC3");
    const auto sampler = [](int input, int output, const char* interpolation) {
        return "{\"input\":" + std::to_string(input) + ",\"output\":" + std::to_string(output) + ",\"interpolation\":\"" + interpolation + "\"}";
    };
    const auto channel = [](int index, const char* path) {
        return "{\"sampler\":" + std::to_string(index) + ",\"target\":{\"node\":0,\"path\":\"" + path + "\"}}";
    };
    const std::string json = f.json("{\"mesh\":" + std::to_string(mesh) + "}",
                                    "{\"samplers\":[" + sampler(times, moves, "CUBICSPLINE") + "," + sampler(times, turns, "LINEAR") + "," +
                                        sampler(times, grows, "LINEAR") + "],\"channels\":[" + channel(0, "translation") + "," +
                                        channel(1, "rotation") + "," + channel(2, "scale") + "]}");
    const auto dir = versor::test::scratchDirectory("framing-gltf-curves");
    { std::ofstream(dir / "moving.gltf") << json; }
    auto r = versor::io::loadSceneFile((dir / "moving.gltf").string());
    REQUIRE(r.scene);
    const auto bounds = versor::render::animationBounds(*r.scene);
    std::vector<versor::scene::ObjectState> states;
    double farthest = 0;
    for (int i = 0; i <= 2000; ++i) {
        versor::scene::evaluateScene(*r.scene, i * 0.001, states);
        for (const glm::dvec4 corner : {glm::dvec4(0, 0, 0, 1), glm::dvec4(1, 0, 0, 1), glm::dvec4(0, 1, 0, 1)}) {
            const double d = glm::length(glm::dvec3(states[0].world * corner) - bounds.center);
            farthest = std::max(farthest, d);
        }
    }
    CAPTURE(farthest);
    CAPTURE(bounds.radius);
    CHECK(farthest <= bounds.radius + 1e-9);
}

TEST_CASE("fit is checked: above 0 and at most 1, and not with a camera placed by hand" * doctest::test_suite("without-gl")) {
    for (const char* bad : {"fit = 0", "fit = 1.5", "fit = -0.2", "fit = \"tight\""}) {
        auto r = versor::io::loadSceneText(std::string("[camera]\n") + bad + "\n", "cam.toml", ".");
        CAPTURE(bad);
        CHECK_FALSE(r.scene);
        REQUIRE(r.diagnostics.errorCount() == 1);
        CHECK(versor::base::format(r.diagnostics.all()[0]).find("cam.toml:2:7: error: camera.fit") == 0);
    }
    auto placed = versor::io::loadSceneText("[camera]\nfit = 0.8\nposition = [1, 2, 3]\n", "cam.toml", ".");
    CHECK_FALSE(placed.scene);
    REQUIRE(placed.diagnostics.errorCount() == 1);
    CHECK(versor::base::format(placed.diagnostics.all()[0]).find("cam.toml:3:12: error: camera.position: position places the camera") == 0);
    auto good = versor::io::loadSceneText("[camera]\nfit = 1\n", "cam.toml", ".");
    REQUIRE(good.scene);
    REQUIRE(good.scene->camera);
    CHECK(good.scene->camera->automatic);
    CHECK(good.scene->camera->fit == 1.0);
}
