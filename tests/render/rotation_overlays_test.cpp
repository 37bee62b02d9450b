// show = ["axis", "trail", "ghosts"]: each overlay found where the geometry
// puts it, in a 128x128 orthographic front view (32 pixels a unit, world
// (x, y) at pixel (64 + 32x - 0.5, 64 - 32y - 0.5)), and absent without
// `show`; bad input at its place.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <functional>
#include <numbers>

#include "render_test_support.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor::test;
using versor::image::Image;
using versor::Quatd;
namespace fs = std::filesystem;

namespace {
// Black, so no colour of the overlays is the background's.
const char* kFront =
    "[output]\nsize = [128, 128]\nsamples = 4\nfps = 10\nduration = 4\nbackground = [0, 0, 0]\n"
    "[camera]\nprojection = \"orthographic\"\nheight = 4\nposition = [0, 0, 10]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\n";

bool yellow(Rgba p) { return p.r > 90 && p.g > 0.7 * p.r && p.b < 0.45 * p.g; }
bool orange(Rgba p) { return p.r > 90 && p.g < 0.65 * p.r && p.g > 0.2 * p.r && p.b < 0.25 * p.r; }
bool magenta(Rgba p) { return p.r > 60 && p.b > 0.6 * p.r && p.g < 0.5 * p.r; }  // lit from the side, a thin stroke is dim
bool cyan(Rgba p) { return p.b > 90 && p.g > 0.6 * p.b && p.r < 0.4 * p.b; }
bool lit(Rgba p) { return p.r + p.g + p.b > 30; }

int pixelX(double x) { return int(std::lround(64 + 32 * x - 0.5)); }
int pixelY(double y) { return int(std::lround(64 - 32 * y - 0.5)); }

int near(const Image& image, double x, double y, int r, const std::function<bool(Rgba)>& test) {
    int n = 0;
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            const int px = pixelX(x) + dx, py = pixelY(y) + dy;
            if (px >= 0 && px < 128 && py >= 0 && py < 128) n += test(pixel(image, px, py)) ? 1 : 0;
        }
    return n;
}
int everywhere(const Image& image, const std::function<bool(Rgba)>& test) { return near(image, 0, 0, 64, test); }

// A grey cube 1 unit across (the built-in cube is 2, scale 0.5) at the origin.
std::string cube(const std::string& show, const std::string& motion) {
    return std::string(kFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.5\ncolor = [0.6, 0.6, 0.6]\n" + show + motion;
}
// Whether segment `segment` of cell `place` of the axis overlay's label on
// cube()'s cube is lit: a (top), b (upper right), f (upper left) or g
// (middle). The camera looks down -Z with Y up, so the label stands in the
// XY plane: its cells are 0.22 reach (√0.75) wide, the first 2.2 cells left
// of the pivot, 1.75 reach above it; each digit 0.72 cell wide and twice as
// tall. Present: within `r` pixels of the segment's middle (strokes are a
// pixel wide); absent (r = 0): not at the middle.
bool labelSegment(const Image& image, int place, char segment, int r = 1) {
    const double reach = std::sqrt(0.75), cell = 0.22 * reach, width = 0.72 * cell;
    const double left = -2.2 * cell, bottom = 1.75 * reach;
    const double x0 = left + place * cell;
    const double x = segment == 'a' || segment == 'g' ? x0 + width / 2 : segment == 'b' ? x0 + width : x0;
    const double y = segment == 'a' ? bottom + 2 * width : segment == 'g' ? bottom + width : bottom + 1.5 * width;
    return near(image, x, y, r, magenta) > 0;
}
}  // namespace

TEST_CASE("the trail follows the cube's corner about the spin axis, with the marker where it is now") {
    // 90° a second about Z: the default point, the corner (1, 1, 1) of the mesh, is at (0.5, 0.5, 0.5)
    // and goes round a circle of radius √0.5 in the plane z = 0.5, in front of the cube's face.
    const std::string spin = "spin = { axis = [0, 0, 1], speed = 90 }\n";
    const auto s = parseScene(cube("show = [\"trail\"]\n", spin));
    const Image image = renderImage(s, 1.0);  // the corner has turned 90°: at (-0.5, 0.5)
    const double r = std::sqrt(0.5);
    for (const double degrees : {0.0, 100.0, 200.0, 300.0}) {  // the path is there all round
        CAPTURE(degrees);
        const double a = (45 + degrees) * std::numbers::pi / 180;
        CHECK(near(image, r * std::cos(a), r * std::sin(a), 1, yellow) > 0);
    }
    CHECK(near(image, -0.5, 0.5, 1, orange) > 3);  // the marker, on the corner now
    CHECK(near(image, 0.5, 0.5, 1, orange) == 0);   // and not where it started
    CHECK(near(image, 0, 0, 3, yellow) == 0);        // the middle of the face has no path
    const Image plain = renderImage(parseScene(cube("", spin)), 1.0);
    CHECK(everywhere(plain, yellow) == 0);
    CHECK(everywhere(plain, orange) == 0);
}

TEST_CASE("the trail point can be chosen, in the mesh's coordinates") {
    // The centre of the +X face, (1, 0, 0) in the mesh, at (0.5, 0) in the world: at t = 1 it is at (0, 0.5).
    const auto s = parseScene(cube("show = [\"trail\"]\ntrail = { point = [1, 0, 0] }\n", "spin = { axis = [0, 0, 1], speed = 90 }\n"));
    const Image image = renderImage(s, 1.0);
    CHECK(near(image, 0, 0.52, 1, orange) > 1);  // half of it above the top face, seen edge on
    CHECK(near(image, -0.5, 0.5, 1, orange) == 0);  // not the corner
}

TEST_CASE("the axis overlay lies along the segment's axis, and the arc grows with the angle swept") {
    // 0° to 90° about X in one second. The axis runs left to right through the pivot; the arc, 1.25
    // times the cube's reach (√0.75) from the pivot, turns in the YZ plane, so it is seen edge on as a
    // vertical line at x = 0, from y = ρ cos 45° down as the angle grows, in front of the cube.
    const std::string keys = "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                             "[[object.keys]]\ntime = 1\naxis = [1, 0, 0]\nangle = 90\n";
    const auto s = parseScene(cube("show = [\"axis\"]\n", keys));
    const Image half = renderImage(s, 0.5), end = renderImage(s, 1.0);
    const double reach = std::sqrt(0.75), rho = 1.25 * reach;
    CHECK(near(half, 0.8, 0, 1, magenta) > 2);   // the axis out to the right of the cube
    CHECK(near(half, -0.8, 0, 1, magenta) > 2);  // and to the left
    CHECK(near(half, 0, 0.8, 2, magenta) == 0);  // not up
    // Swept 45°: the arc from 45° to 90° past the start direction (0, 1, 1): y from ρ cos 45° to 0.
    CHECK(near(half, 0, rho * std::cos(std::numbers::pi / 4) - 0.1, 1, cyan) > 0);
    CHECK(near(half, 0, 0.25, 1, cyan) > 0);
    CHECK(near(half, 0, -0.4, 1, cyan) == 0);  // not yet
    // Swept 90°: down to y = −ρ cos 45°.
    CHECK(near(end, 0, -0.4, 1, cyan) > 0);
    CHECK(near(end, 0, 0.25, 1, cyan) > 0);
    const Image plain = renderImage(parseScene(cube("", keys)), 0.5);
    CHECK(everywhere(plain, magenta) == 0);
    CHECK(everywhere(plain, cyan) == 0);
}

TEST_CASE("the axis overlay's label shows the angle swept, in seven-segment digits facing the camera") {
    // The label (labelSegment says where its cells are): "45" fills the second and third cells, "90" too.
    const std::string keys = "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                             "[[object.keys]]\ntime = 1\naxis = [1, 0, 0]\nangle = 90\n";
    const auto s = parseScene(cube("show = [\"axis\"]\n", keys));
    const Image half = renderImage(s, 0.5), end = renderImage(s, 1.0);
    // 45: a "4" (no top, an upper left) and a "5" (a top, no upper right).
    CHECK_FALSE(labelSegment(half, 1, 'a', 0));
    CHECK(labelSegment(half, 1, 'f'));
    CHECK(labelSegment(half, 2, 'a'));
    CHECK_FALSE(labelSegment(half, 2, 'b', 0));
    // 90: a "9" (a top and a middle) and a "0" (a top, no middle).
    CHECK(labelSegment(end, 1, 'a'));
    CHECK(labelSegment(end, 1, 'g'));
    CHECK(labelSegment(end, 2, 'a'));
    CHECK_FALSE(labelSegment(end, 2, 'g', 0));
    CHECK_FALSE(labelSegment(end, 0, 'a', 0));  // no hundreds
}

TEST_CASE("the axis overlay's label counts whole turns: 405 degrees reads 1t+45, not 405 or 999") {
    // One segment from 0 to 405° about X, written as angles (a multi-turn segment): 405° swept by t = 1 (linear, so
    // 202.5° at t = 0.5). The label is the angle modulo 360 in cells 0 to 2 ("45" in cells 1 and 2),
    // and left of them "+" (cell -1), "t" (cell -2: segments d, e, f, g) and the turns ("1", cell -3).
    const std::string keys = "[[object.keys]]\ntime = 0\naxis = [1, 0, 0]\nangle = 0\n"
                             "[[object.keys]]\ntime = 1\naxis = [1, 0, 0]\nangle = 405\n";
    const auto s = parseScene(cube("show = [\"axis\"]\n", keys));
    const Image end = renderImage(s, 1.0);
    CHECK_FALSE(labelSegment(end, 1, 'a', 0));  // "4": no top, an upper left
    CHECK(labelSegment(end, 1, 'f'));
    CHECK(labelSegment(end, 2, 'a'));           // "5": a top, no upper right
    CHECK_FALSE(labelSegment(end, 2, 'b', 0));
    CHECK_FALSE(labelSegment(end, 0, 'f', 0));  // no hundreds: 45, not 405
    CHECK_FALSE(labelSegment(end, 0, 'a', 0));
    CHECK(labelSegment(end, -1, 'g'));          // "+": its bar at the middle, no top
    CHECK_FALSE(labelSegment(end, -1, 'a', 0));
    CHECK(labelSegment(end, -2, 'f'));          // "t": an upper left and a middle, no top
    CHECK(labelSegment(end, -2, 'g'));
    CHECK_FALSE(labelSegment(end, -2, 'a', 0));
    CHECK(labelSegment(end, -3, 'b'));          // "1": an upper right only
    CHECK_FALSE(labelSegment(end, -3, 'a', 0));
    CHECK_FALSE(labelSegment(end, -3, 'f', 0));
    // Before the first whole turn the label is as it always was: 202.5° reads "202" (or "203"), no turns.
    const Image half = renderImage(s, 0.5);
    CHECK(labelSegment(half, 0, 'a'));          // "2": a top
    CHECK_FALSE(labelSegment(half, 0, 'f', 0)); // and no upper left
    CHECK_FALSE(labelSegment(half, -1, 'g', 0));
    CHECK_FALSE(labelSegment(half, -2, 'f', 0));
}

TEST_CASE("the axis overlay shows the current segment's axis only") {
    // 90° about X, then 90° about the world's Y (q2 = R(Y, 90°)·q1).
    const std::string keys = "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                             "[[object.keys]]\ntime = 1\naxis = [1, 0, 0]\nangle = 90\n"
                             "[[object.keys]]\ntime = 2\nwxyz = [0.5, 0.5, 0.5, -0.5]\n";
    const auto s = parseScene(cube("show = [\"axis\"]\n", keys));
    const Image first = renderImage(s, 0.5), second = renderImage(s, 1.5);
    CHECK(near(first, 0.8, 0, 1, magenta) > 2);
    CHECK(near(first, 0, 0.8, 1, magenta) == 0);
    CHECK(near(second, 0, 0.8, 1, magenta) > 2);  // now vertical
    CHECK(near(second, 0.8, 0, 1, magenta) == 0);
}

TEST_CASE("on a long log the axis overlay follows the frames: each frame shows the axis of the motion since the one before") {
    // 300 samples at 10 Hz, one a frame: sample k+1 = R(a_k, 10°) · sample k, turning about the world's
    // X when k is even and its Y when k is odd. Frame f shows the axis of step f-1: X at frame 21, Y at
    // frame 22 (the scene's 4 s). (Keys chosen evenly over the log, 64 segments of about 4.7 steps, give a blend of both.)
    const fs::path dir = scratchDirectory("axis-long-log");
    std::string csv = "qw,qx,qy,qz\n";
    Quatd q = Quatd::fromWxyz(1, 0, 0, 0);
    const double half = 5 * std::numbers::pi / 180;
    for (int k = 0; k < 300; ++k) {
        char row[160];
        std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g,%.17g\n", q.w(), q.x(), q.y(), q.z());
        csv += row;
        const Quatd step = k % 2 == 0 ? Quatd::fromWxyz(std::cos(half), std::sin(half), 0, 0)
                                      : Quatd::fromWxyz(std::cos(half), 0, std::sin(half), 0);
        q = step * q;
    }
    std::ofstream(dir / "log.csv", std::ios::binary) << csv;
    const std::string text = std::string(kFront) +
                             "[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.5\ncolor = [0.6, 0.6, 0.6]\nshow = [\"axis\"]\n"
                             "keys = { file = \"log.csv\", rate = 10, wxyz = [\"qw\", \"qx\", \"qy\", \"qz\"] }\n";
    auto loaded = versor::io::loadSceneText(text, (dir / "s.toml").string(), dir.string());
    loaded.diagnostics.print(std::cerr);
    REQUIRE(loaded.scene);
    const Image x = renderImage(*loaded.scene, 2.1), y = renderImage(*loaded.scene, 2.2);
    CHECK(near(x, 0.8, 0, 1, magenta) > 2);  // along X
    CHECK(near(x, 0, 0.8, 1, magenta) == 0);
    CHECK(near(y, 0, 0.8, 1, magenta) > 2);  // along Y
    CHECK(near(y, 0.8, 0, 1, magenta) == 0);
}

TEST_CASE("ghosts are faint wireframes of the key poses") {
    // 0° to 45° about Z: at t = 1 the cube is a diamond; the first key's square pokes out at its
    // corners (±0.5, ±0.5), and at t = 0 the second key's diamond pokes out at (±0.707, 0).
    const std::string keys = "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                             "[[object.keys]]\ntime = 1\naxis = [0, 0, 1]\nangle = 45\n";
    const auto s = parseScene(cube("show = [\"ghosts\"]\n", keys));
    const Image end = renderImage(s, 1.0), start = renderImage(s, 0.0);
    CHECK(near(end, 0.45, 0.45, 1, lit) > 0);
    CHECK(near(end, -0.45, -0.45, 1, lit) > 0);
    CHECK(near(start, 0.66, 0, 1, lit) > 0);
    CHECK(near(start, 0, -0.66, 1, lit) > 0);
    // Faint: darker than the cube's own face.
    const Rgba face = pixel(end, 64, 64);
    int brightest = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const Rgba p = pixel(end, pixelX(0.47) + dx, pixelY(0.47) + dy);
            brightest = std::max(brightest, p.r + p.g + p.b);
        }
    CHECK(brightest < face.r + face.g + face.b);
    // Inside a ghost's square, away from its edges, the background stays.
    CHECK(near(start, 0.3, 0.3, 0, lit) == 1);  // the cube itself
    const Image plain = renderImage(parseScene(cube("", keys)), 1.0);
    CHECK(near(plain, 0.45, 0.45, 1, lit) == 0);
    CHECK(near(plain, -0.45, -0.45, 1, lit) == 0);
}

TEST_CASE("ghosts on a group are its descendants as they stand at each of the group's key poses") {
    // A group turning 0° to 90° about Z carries a cube 0.5 across at (1, 0, 0): at t = 0 the cube is
    // there and the second key's ghost is where R(Z, 90°) puts it, (0, 1, 0); at t = 1 the reverse.
    const std::string scene = std::string(kFront) +
                              "[[object]]\nname = \"g\"\nshow = [\"ghosts\"]\n"
                              "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                              "[[object.keys]]\ntime = 1\naxis = [0, 0, 1]\nangle = 90\n"
                              "[[object]]\nname = \"c\"\nmesh = \"cube\"\nscale = 0.25\nparent = \"g\"\nposition = [1, 0, 0]\n"
                              "color = [0.6, 0.6, 0.6]\n";
    const auto s = parseScene(scene);
    const Image start = renderImage(s, 0.0), end = renderImage(s, 1.0);
    // The ghost's square edge, 0.25 from its centre; the live cube covers its own centre.
    CHECK(near(start, 0.25, 1.0, 1, lit) > 0);
    CHECK(near(start, -0.25, 1.0, 1, lit) > 0);
    CHECK(near(start, 0, 1.0, 0, lit) == 0);  // a wireframe: its middle is background
    CHECK(near(end, 1.25, 0, 1, lit) > 0);
    CHECK(near(end, 1.0, 0.25, 1, lit) > 0);
    CHECK(near(end, 1.0, 0, 0, lit) == 0);
    // Without ghosts nothing is drawn where the other key puts the cube.
    auto plain = scene;
    plain.replace(plain.find("show = [\"ghosts\"]\n"), std::string("show = [\"ghosts\"]\n").size(), "");
    CHECK(near(renderImage(parseScene(plain), 0.0), 0, 1.0, 3, lit) == 0);
}

TEST_CASE("a trail point that is not three numbers is an error at its place" * doctest::test_suite("without-gl")) {
    const auto errorOf = [](const std::string& trail) {
        auto r = versor::io::loadSceneText("[[object]]\nname = \"c\"\nmesh = \"cube\"\nshow = [\"trail\"]\ntrail = " + trail + "\n",
                                              "o.toml", ".");
        CHECK_FALSE(r.scene);
        REQUIRE(r.diagnostics.errorCount() >= 1);
        return versor::base::format(r.diagnostics.all()[0]);
    };
    CHECK(errorOf("{ point = [1, 2] }").find("o.toml:5:19: error: object[0].trail.point:") == 0);
    CHECK_CONTAINS(errorOf("{ point = [1, 2] }"), "3 numbers");
    CHECK(errorOf("{ point = \"corner\" }").find("o.toml:5:19: error: object[0].trail.point:") == 0);
    CHECK(errorOf("{ pont = [1, 2, 3] }").find("o.toml:5:11: error: object[0].trail.pont:") == 0);
}
