// What rendered pictures must show, on small frames with an exact camera.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "render_test_support.hpp"
#include "versor/base/errors.hpp"

using namespace versor::test;
using versor::image::Image;

namespace {
double worldX(int x) { return (x + 0.5 - 32) / 16; }
double worldY(int y) { return (32 - y - 0.5) / 16; }
std::string rotatedCube(double degrees, const std::string& extra = "") {
    return std::string(kOrthographicFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.9, 0.9, 0.9]\n" + extra +
           "rotation = { axis = [0, 0, 1], angle = " + std::to_string(degrees) + " }\n";
}
}  // namespace

TEST_CASE("the background colour fills the corners") {
    const Image image = renderText(std::string(kOrthographicFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.5\n");
    CHECK_FALSE(image.alpha);
    for (auto [x, y] : {std::pair{0, 0}, {63, 0}, {0, 63}, {63, 63}}) CHECK(pixel(image, x, y) == kBackground);
    CHECK(isObject(image, 32, 32, kBackground));
}

TEST_CASE("an opaque frame is read back as RGB, three bytes a pixel, and a transparent one as RGBA") {
    const Image opaque = renderText(rotatedCube(0));
    CHECK_FALSE(opaque.alpha);
    CHECK(opaque.channels == 3);
    CHECK(opaque.pixels.size() == std::size_t(64 * 64 * 3));
    // The corners' three bytes are the background's sRGB bytes, [0.2, 0.4, 0.6] x 255.
    for (std::size_t corner : {std::size_t(0), std::size_t(63 * 3), std::size_t(63 * 64 * 3), std::size_t((64 * 64 - 1) * 3)}) {
        CAPTURE(corner);
        CHECK(int(opaque.pixels[corner]) == 51);
        CHECK(int(opaque.pixels[corner + 1]) == 102);
        CHECK(int(opaque.pixels[corner + 2]) == 153);
    }
    std::string text = rotatedCube(0);
    text.replace(text.find("background = [0.2, 0.4, 0.6]"), 28, "background = [0.2, 0.4, 0.6, 0.0]");
    const Image transparent = renderText(text);
    CHECK(transparent.channels == 4);
    CHECK(transparent.pixels.size() == std::size_t(64 * 64 * 4));
    // The object's pixels are the same colours either way: only the background's alpha differs.
    for (auto [x, y] : {std::pair{32, 32}, {20, 40}, {40, 20}}) {
        CAPTURE(x);
        CAPTURE(y);
        const Rgba a = pixel(opaque, x, y), b = pixel(transparent, x, y);
        CHECK(a == Rgba{b.r, b.g, b.b, 255});
    }
}

TEST_CASE("a cube rotated about the view axis has the outline of the rotated square") {
    for (double degrees : {0.0, 20.0, 45.0, 73.0}) {
        CAPTURE(degrees);
        const Image image = renderText(rotatedCube(degrees));
        const double theta = degrees * std::numbers::pi / 180;
        int checked = 0, wrong = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                // The pixel centre in the cube's own frame.
                const double wx = worldX(x), wy = worldY(y);
                const double u = std::cos(theta) * wx + std::sin(theta) * wy, v = -std::sin(theta) * wx + std::cos(theta) * wy;
                const double inside = 1 - std::max(std::abs(u), std::abs(v));  // > 0 inside, distance to the edge
                if (std::abs(inside) < 1.5 / 16) continue;                      // within 1.5 px of the edge: skip
                ++checked;
                if (isObject(image, x, y, kBackground) != (inside > 0)) ++wrong;
            }
        CHECK(checked > 3500);
        CHECK(wrong == 0);
    }
}

TEST_CASE("an arrow along +X points right, and rotated +90 degrees about +Z it points up the image") {
    const std::string arrow = std::string(kOrthographicFront) +
                              "[[object]]\nname = \"a\"\nmesh = \"arrow\"\nscale = [1.8, 3, 3]\ncolor = [1, 1, 1]\n";
    const Image right = renderText(arrow);
    // Tip region at world (1.5, 0): pixel (56, 31/32). Opposite side (-1.5, 0) empty.
    CHECK(isObject(right, 56, 32, kBackground));
    CHECK_FALSE(isObject(right, 8, 32, kBackground));
    CHECK_FALSE(isObject(right, 32, 8, kBackground));
    CHECK_FALSE(isObject(right, 32, 56, kBackground));
    const Image up = renderText(arrow + "rotation = { axis = [0, 0, 1], angle = 90 }\n");
    // Up the image is y from the top small: world (0, 1.5) is pixel (32, 8).
    CHECK(isObject(up, 32, 8, kBackground));
    CHECK_FALSE(isObject(up, 32, 56, kBackground));  // not upside down
    CHECK_FALSE(isObject(up, 56, 32, kBackground));
    CHECK_FALSE(isObject(up, 8, 32, kBackground));   // and not mirrored into -X
}

TEST_CASE("image orientation: +Y is up and +X is right in the picture") {
    // Two small cubes: red at +X, green at +Y.
    const Image image = renderText(std::string(kOrthographicFront) +
                                   "[[object]]\nname = \"r\"\nmesh = \"cube\"\nscale = 0.25\nposition = [1.4, 0, 0]\ncolor = [1, 0, 0]\n"
                                   "[[object]]\nname = \"g\"\nmesh = \"cube\"\nscale = 0.25\nposition = [0, 1.4, 0]\ncolor = [0, 1, 0]\n");
    const Rgba red = pixel(image, 32 + 22, 32), green = pixel(image, 32, 32 - 23);
    CHECK(red.r > 150);
    CHECK(red.g < 60);
    CHECK(green.g > 150);
    CHECK(green.r < 60);
    CHECK(pixel(image, 32 - 22, 32) == kBackground);
    CHECK(pixel(image, 32, 32 + 22) == kBackground);
}

TEST_CASE("anti-aliasing changes edge pixels and leaves flat interiors alone") {
    const auto s = parseScene(rotatedCube(30));
    const Image one = renderImage(s, 0, 1), four = renderImage(s, 0, 4);
    int interiorDifferent = 0, edgeDifferent = 0, blended = 0;
    const double theta = 30 * std::numbers::pi / 180;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const double wx = worldX(x), wy = worldY(y);
            const double u = std::cos(theta) * wx + std::sin(theta) * wy, v = -std::sin(theta) * wx + std::cos(theta) * wy;
            const double inside = 1 - std::max(std::abs(u), std::abs(v));
            const bool differs = !(pixel(one, x, y) == pixel(four, x, y));
            if (std::abs(inside) > 1.5 / 16) interiorDifferent += differs ? 1 : 0;
            else edgeDifferent += differs ? 1 : 0;
            const Rgba p = pixel(four, x, y);
            if (std::abs(inside) < 1.0 / 16 && p.r > kBackground.r + 10 && p.r < pixel(four, 32, 32).r - 10) ++blended;
        }
    CHECK(interiorDifferent == 0);
    CHECK(edgeDifferent > 40);
    CHECK(blended > 40);  // 4x MSAA gives edge pixels between object and background
}

TEST_CASE("a transparent background gives RGBA with alpha 0 outside and 255 inside") {
    std::string text = rotatedCube(0);
    text.replace(text.find("background = [0.2, 0.4, 0.6]"), 28, "background = [0.2, 0.4, 0.6, 0.0]");
    const Image image = renderText(text);
    REQUIRE(image.alpha);
    CHECK(pixel(image, 0, 0).a == 0);
    CHECK(pixel(image, 63, 63).a == 0);
    CHECK(pixel(image, 32, 32).a == 255);
    // A half-transparent background keeps its colour, straight (not premultiplied).
    std::string half = rotatedCube(0);
    half.replace(half.find("background = [0.2, 0.4, 0.6]"), 28, "background = [0.2, 0.4, 0.6, 0.5]");
    const Rgba corner = pixel(renderText(half), 0, 0);
    CHECK(corner.a == 128);
    // 8-bit premultiplied storage rounds to 1/255 of alpha: at alpha ½ the
    // straight colour can be off by up to 2 levels.
    CHECK(std::abs(corner.r - 51) <= 2);
    CHECK(std::abs(corner.b - 153) <= 2);
}

TEST_CASE("a mirrored object is not drawn inside out") {
    const Image plain = renderText(rotatedCube(10));
    const Image mirrored = renderText(rotatedCube(10, "scale = [-1, 1, 1]\n"));
    // The front face (normal +Z) is the same face either way: same shade.
    CHECK(pixel(mirrored, 32, 32) == pixel(plain, 32, 32));
    CHECK(isObject(mirrored, 32, 32, kBackground));
}

TEST_CASE("flat shading of a cube equals smooth shading: its normals are already per face") {
    const std::string tilted = std::string(kOrthographicFront) +
                               "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.8, 0.6, 0.4]\nscale = 0.9\n"
                               "rotation = { euler = [30, 40, 0], order = \"XYZ\" }\n";
    const Image smooth = renderText(tilted), flat = renderText(tilted + "shading = \"flat\"\n");
    int worst = 0, object = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const Rgba a = pixel(smooth, x, y), b = pixel(flat, x, y);
            worst = std::max({worst, std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
            object += isObject(smooth, x, y, kBackground) ? 1 : 0;
        }
    CHECK(object > 500);
    CHECK(worst <= 2);
    // On a sphere flat shading shows facets: it differs from smooth.
    const std::string sphere = std::string(kOrthographicFront) +
                               "[[object]]\nname = \"s\"\nmesh = { shape = \"icosphere\", subdivisions = 1 }\ncolor = [0.8, 0.8, 0.8]\n";
    const Image s1 = renderText(sphere), s2 = renderText(sphere + "shading = \"flat\"\n");
    int differing = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) differing += pixel(s1, x, y) == pixel(s2, x, y) ? 0 : 1;
    CHECK(differing > 300);
}

TEST_CASE("the default camera frames the whole animation") {
    const Image image = renderText("[output]\nsize = [64, 64]\nsamples = 1\nbackground = [0, 0, 0]\n"
                                   "[[object]]\nname = \"a\"\nmesh = \"arrow\"\nscale = 3\nspin = { axis = [0, 1, 0], speed = 90 }\n",
                                   0.5);
    int object = 0;
    bool touchesBorder = false;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            if (isObject(image, x, y, {0, 0, 0, 255})) {
                ++object;
                touchesBorder = touchesBorder || x == 0 || y == 0 || x == 63 || y == 63;
            }
    CHECK(object > 40);
    CHECK_FALSE(touchesBorder);
}

TEST_CASE("more samples than the GL offers is a clear error") {
    const auto s = parseScene(rotatedCube(0));
    const int maxSamples = context().info().maxSamples;
    CHECK(maxSamples >= 1);
    CHECK_THROWS_WITH_AS(renderImage(s, 0, maxSamples * 2),
                         doctest::Contains("samples asked for, but this OpenGL"), versor::base::UnsupportedRequest);
}

TEST_CASE("the same frame rendered twice is identical") {
    const auto s = parseScene(rotatedCube(33));
    CHECK(renderImage(s).pixels == renderImage(s).pixels);
}

TEST_CASE("the tests draw on the backend CTest asked for, a GL 4.5 core context or later") {
    const versor::render::GlContextInfo& info = context().info();
    switch (backend()) {
        case versor::render::Backend::Osmesa: CHECK(info.backend == "osmesa"); break;
        case versor::render::Backend::Egl: CHECK((info.backend == "egl-device" || info.backend == "egl-surfaceless")); break;
        case versor::render::Backend::EglDevice: CHECK(info.backend == "egl-device"); break;
        case versor::render::Backend::Auto:
            CHECK((info.backend == "egl-device" || info.backend == "egl-surfaceless" || info.backend == "osmesa"));
            break;
    }
    if (info.backend != "egl-device") CHECK(info.device.empty());  // only a device has a DRM file to name
    int major = 0, minor = 0;
    REQUIRE(std::sscanf(info.version.c_str(), "%d.%d", &major, &minor) == 2);
    CHECK(major * 10 + minor >= 45);
    CHECK_FALSE(info.renderer.empty());
}
