// show = ["axes"]: red, green and blue arrows where the object's rotation
// q(t) carries its X, Y and Z, hidden where the mesh is in front of them.
#include <functional>

#include "render_test_support.hpp"

using namespace versor::test;
using versor::image::Image;

namespace {
bool reddish(Rgba p) { return p.r > 90 && p.r > 2 * p.g && p.r > 2 * p.b; }
bool greenish(Rgba p) { return p.g > 90 && p.g > 1.6 * p.r && p.g > 1.6 * p.b; }
// The background (51, 102, 153) is blue too, but half as saturated: blue over twice green is the arrow's.
bool bluish(Rgba p) { return p.b > 90 && p.b > 2.5 * p.r && p.b > 2 * p.g; }

// How many pixels of the square of half-width `r` about (x, y) pass `test`.
int count(const Image& image, int x, int y, int r, const std::function<bool(Rgba)>& test) {
    int n = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) n += test(pixel(image, x + dx, y + dy)) ? 1 : 0;
    return n;
}

int countAll(const Image& image, const std::function<bool(Rgba)>& test) { return count(image, 32, 32, 31, test); }

// A grey cube half a unit across at the origin, in the 64x64 front view (16 pixels a unit).
// Its axes are 1.5·√3·0.5 ≈ 1.3 units long: their heads span 0.94 to 1.3 units, 15 to 21 pixels out.
std::string cube(const std::string& motion, bool show = true) {
    return std::string(kOrthographicFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.5\ncolor = [0.6, 0.6, 0.6]\n" +
           (show ? "show = [\"axes\"]\n" : "") + motion;
}
}  // namespace

TEST_CASE("the axes overlay points where the rotation takes X, Y and Z") {
    // 90° about Z: X goes up the picture, Y to the left, Z stays toward the viewer.
    const Image image = renderText(cube("rotation = { axis = [0, 0, 1], angle = 90 }\n"));
    CHECK(count(image, 32, 14, 2, reddish) > 4);   // X's head above the cube
    CHECK(count(image, 14, 32, 2, greenish) > 4);  // Y's head left of it
    CHECK(count(image, 32, 32, 1, bluish) > 4);    // Z comes out of the face at the centre, toward the viewer
    // Nowhere else: not below, not to the right (the mirror images of a wrong sign).
    CHECK(count(image, 32, 50, 3, reddish) == 0);
    CHECK(count(image, 50, 32, 3, reddish) == 0);
    CHECK(count(image, 50, 32, 3, greenish) == 0);
    CHECK(count(image, 32, 50, 3, greenish) == 0);
    CHECK(countAll(image, reddish) < 80);  // one arrow, not a smear
    // Without `show` the same cube has no colour at all.
    const Image plain = renderText(cube("rotation = { axis = [0, 0, 1], angle = 90 }\n", false));
    CHECK(countAll(plain, reddish) == 0);
    CHECK(countAll(plain, greenish) == 0);
    CHECK(countAll(plain, bluish) == 0);
}

TEST_CASE("the axes overlay follows q of t, ignores orient, and is hidden inside the mesh") {
    const std::string scene = cube("orient = { axis = [1, 0, 0], angle = 90 }\n"
                                   "[[object.keys]]\ntime = 0\naxis = [0, 0, 1]\nangle = 0\n"
                                   "[[object.keys]]\ntime = 1\naxis = [0, 0, 1]\nangle = 180\n");
    const auto s = parseScene(scene);
    const Image start = renderImage(s, 0.0), middle = renderImage(s, 0.5), end = renderImage(s, 1.0);
    // t = 0: X to the right, Y up, whatever the mesh's orient.
    CHECK(count(start, 50, 32, 2, reddish) > 4);
    CHECK(count(start, 32, 14, 2, greenish) > 4);
    // The shaft of X runs inside the cube to 0.5 units (8 pixels): the cube's face covers it there,
    // and outside, from 9 pixels on, it shows.
    CHECK(count(start, 36, 32, 1, reddish) == 0);
    CHECK(count(start, 44, 32, 1, reddish) > 0);
    // t = 0.5: 90° about Z, X up.
    CHECK(count(middle, 32, 14, 2, reddish) > 4);
    CHECK(count(middle, 50, 32, 3, reddish) == 0);
    // t = 1: 180°, X to the left and Y down.
    CHECK(count(end, 14, 32, 2, reddish) > 4);
    CHECK(count(end, 32, 50, 2, greenish) > 4);
    CHECK(count(end, 50, 32, 3, reddish) == 0);
}

TEST_CASE("show takes overlay names: an unknown one and a non-list are errors at their place" * doctest::test_suite("without-gl")) {
    const auto errorOf = [](const std::string& show) {
        auto r = versor::io::loadSceneText("[[object]]\nname = \"c\"\nmesh = \"cube\"\nshow = " + show + "\n", "o.toml", ".");
        CHECK_FALSE(r.scene);
        REQUIRE(r.diagnostics.errorCount() == 1);
        return versor::base::format(r.diagnostics.all()[0]);
    };
    CHECK(errorOf("[\"axes\", \"trails\"]").find("o.toml:4:17: error: object[0].show[1]: unknown overlay \"trails\"; "
                                            "expected \"axes\", \"axis\", \"trail\" or \"ghosts\"") == 0);
    CHECK(errorOf("\"axes\"").find("o.toml:4:8: error: object[0].show: expected a list of overlay names") == 0);
    CHECK(errorOf("[3]").find("o.toml:4:9: error: object[0].show[0]: expected the name of an overlay") == 0);
    auto good = versor::io::loadSceneText("[[object]]\nname = \"c\"\nmesh = \"cube\"\nshow = [\"axes\"]\n", "o.toml", ".");
    REQUIRE(good.scene);
    REQUIRE(good.scene->objects.size() == 2);  // the cube and its overlay
    CHECK_FALSE(good.scene->objects[0].overlayOf);
    CHECK(good.scene->objects[1].overlayOf == std::optional<std::size_t>(0));
    CHECK(good.scene->evaluationOrder.size() == 2);
}
