// Bad input: every error names file:line:column, the key path, what was
// found and what was expected.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scene_test_support.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_parsing.hpp"
#include "text_checks.hpp"

using versor::test::loadText;
using versor::test::messages;

namespace {
// The one error a text produces, formatted.
std::string onlyError(const std::string& text) {
    const auto r = loadText(text);
    CHECK_FALSE(r.scene);
    CHECK(r.diagnostics.errorCount() == 1);
    return messages(r);
}
const char* kCube = "[[object]]\nname = \"cube\"\nmesh = \"cube\"\n";
}  // namespace

TEST_CASE("a TOML syntax error gives its line and column") {
    const std::string m = onlyError("[output]\nsize = [640, 480\nfps = 30\n");
    CHECK(m.find("test.toml:3:") == 0);
    CHECK_CONTAINS(m, "error: not valid TOML");
}

TEST_CASE("an unknown key is reported at the key with a suggestion") {
    CHECK(onlyError("[output]\nsize = [64, 64]\nsampels = 4\n") ==
          "test.toml:3:1: error: output.sampels: unknown key \"sampels\"; did you mean \"samples\"?\n");
    CHECK(onlyError("[camara]\nfov = 30\n") == "test.toml:1:2: error: camara: unknown key \"camara\"; did you mean \"camera\"?\n");
    const std::string far = onlyError("[output]\nzzzzzzzz = 1\n");
    CHECK_CONTAINS(far, "expected one of \"size\", \"fps\"");
}

TEST_CASE("a wrong type names what was found and what was expected") {
    CHECK(onlyError("[output]\nfps = \"thirty\"\n") ==
          "test.toml:2:7: error: output.fps: expected a number, found the string \"thirty\"\n");
    CHECK(onlyError("[output]\nsize = [640]\n") ==
          "test.toml:2:8: error: output.size: expected an array of 2 numbers, found an array of 1 value\n");
    CHECK(onlyError("[output]\nframes = 2.5\n") ==
          "test.toml:2:10: error: output.frames: expected a whole number, found the number 2.5\n");
}

TEST_CASE("paths index objects and keys from 0") {
    const auto r = loadText(std::string(kCube) + "[[object]]\nname = \"b\"\nmesh = \"cube\"\n"
                            "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n"
                            "[[object.keys]]\ntime = 1\naxis = [0, 1, 0]\nangle = \"ninety\"\n");
    CHECK(messages(r) == "test.toml:14:9: error: object[1].keys[1].angle: expected a number, found the string \"ninety\"\n");
}

TEST_CASE("a number one ulp past its bound is refused with its own digits, never the bound's") {
    const double above = std::nextafter(1.0, 2.0);
    char written[32];
    std::snprintf(written, sizeof written, "%.17g", above);  // 17 digits name every double
    const std::string m = onlyError(std::string("[camera]\nfit = ") + written + "\n");
    CHECK_CONTAINS(m, "test.toml:2:7: error: camera.fit: expected a number above 0 up to 1, found the number ");
    const std::string found = m.substr(m.find("found the number ") + 17, m.find('\n') - m.find("found the number ") - 17);
    CAPTURE(found);
    CHECK(found != "1");
    CHECK(versor::base::parseDouble(found) == above);
    // The same far from 1: a coordinate a hair past the bound of 1e9.
    const double far = std::nextafter(1e9, 2e9);
    std::snprintf(written, sizeof written, "%.17g", far);
    const std::string c = onlyError(std::string(kCube) + "position = [" + written + ", 0, 0]\n");
    CHECK_CONTAINS(c, "coordinates lie within ±1e+09, found ");
    const std::string coordinate = c.substr(c.find(", found ") + 8, c.find('\n') - c.find(", found ") - 8);
    CAPTURE(coordinate);
    CHECK(versor::base::parseDouble(coordinate) == far);
}

TEST_CASE("all errors in a file are reported together, in file order") {
    const auto r = loadText("[output]\nfps = -1\nsamples = 3\n[camera]\nfov = 200\n[[object]]\nname = \"x\"\nmesh = \"cube\"\ncolour = [1, 0, 0]\n");
    CHECK(r.diagnostics.errorCount() == 4);
    const std::string m = messages(r);
    CHECK_CONTAINS(m, "test.toml:2:7: error: output.fps: expected a number above 0 up to 1000, found the integer -1");
    CHECK_CONTAINS(m, "test.toml:3:11: error: output.samples: expected 1, 2, 4, 8 or 16 samples, found 3");
    CHECK_CONTAINS(m, "test.toml:5:7: error: camera.fov:");
    CHECK_CONTAINS(m, "test.toml:9:1: error: object[0].colour: unknown key \"colour\"; did you mean \"color\"?");
    CHECK(m.find("fps") < m.find("samples"));
}

TEST_CASE("key times must strictly increase, and the error names both keys") {
    const std::string keys = std::string(kCube) +
                             "[[object.keys]]\ntime = 1.0\nwxyz = [1, 0, 0, 0]\n"
                             "[[object.keys]]\ntime = 1.0\nwxyz = [0, 1, 0, 0]\n";
    CHECK(onlyError(keys) == "test.toml:8:8: error: object[0].keys[1]: time 1 s is not after the time 1 s "
                             "of object[0].keys[0]; key times must strictly increase\n");
    const std::string decreasing = std::string(kCube) +
                                   "[[object.keys]]\ntime = 2.0\nwxyz = [1, 0, 0, 0]\n"
                                   "[[object.keys]]\nframe = 30\nwxyz = [0, 1, 0, 0]\n";
    CHECK_CONTAINS(onlyError(decreasing), "object[0].keys[1]: time 1 s is not after the time 2 s of object[0].keys[0]");
    // Two times 1e-10 s apart print apart, each as the text that reads back as it.
    const std::string close = std::string(kCube) +
                              "[[object.keys]]\ntime = 1.0000000001\nwxyz = [1, 0, 0, 0]\n"
                              "[[object.keys]]\ntime = 1.0\nwxyz = [0, 1, 0, 0]\n";
    CHECK_CONTAINS(onlyError(close), "object[0].keys[1]: time 1 s is not after the time 1.0000000001 s of object[0].keys[0]");
}

TEST_CASE("quaternion keys: zero or non-finite is an error, off unit length a warning") {
    CHECK(onlyError(std::string(kCube) + "rotation = { wxyz = [0, 0, 0, 1e-10] }\n").find(
              "test.toml:4:21: error: object[0].rotation.wxyz: a rotation quaternion needs a norm of at least 1e-9") == 0);
    // The norm found is printed so that it reads back as itself: 2^-32, exact
    // in every step of the norm, not "0.000000".
    const std::string tiny = onlyError(std::string(kCube) + "rotation = { wxyz = [0, 0, 0, 2.3283064365386962890625e-10] }\n");
    const std::size_t found = tiny.find("found ");
    REQUIRE(found != std::string::npos);
    const std::string number = tiny.substr(found + 6, tiny.find_first_of("\n;", found) - found - 6);
    CHECK(versor::base::parseDouble(number) == std::ldexp(1.0, -32));
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { xyzw = [nan, 0, 0, 1] }\n"),
                   "object[0].rotation.xyzw[0]: expected a finite number, found the number nan");
    const auto r = loadText(std::string(kCube) + "rotation = { wxyz = [2, 0, 0, 0] }\n");
    REQUIRE(r.scene);
    CHECK(messages(r) == "test.toml:4:21: warning: object[0].rotation.wxyz: quaternion has norm 2, not 1; versor normalizes it\n");
    CHECK(r.scene->objects[0].track.rotation == versor::Quatd());
    const auto slightly = loadText(std::string(kCube) + "rotation = { wxyz = [1.0005, 0, 0, 0] }\n");
    CHECK(slightly.diagnostics.all().empty());
}

TEST_CASE("rotation forms: exactly one, complete") {
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { wxyz = [1, 0, 0, 0], euler = [0, 0, 0], order = \"XYZ\" }\n"),
                   "object[0].rotation.euler: give one rotation form; found both wxyz and euler");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { euler = [10, 20, 30] }\n"),
                   "object[0].rotation.order: missing; expected the Euler sequence");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { euler = [10, 20, 30], order = \"XYX\", convention = \"fixed\" }\n"),
                   "expected \"intrinsic\" or \"extrinsic\", found the string \"fixed\"");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { euler = [10, 20, 30], order = \"XXY\" }\n"),
                   "expected one of the 12 Euler sequences");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { angle = 30 }\n"),
                   "object[0].rotation.axis: missing; expected the rotation axis");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { axis = [0, 0, 0], angle = 30 }\n"),
                   "object[0].rotation.axis: a rotation axis must not be zero");
    CHECK(onlyError(std::string(kCube) + "[[object.keys]]\ntime = 0\n").find(
              "test.toml:4:1: error: object[0].keys[0]: missing a rotation; expected one of wxyz") == 0);
}

TEST_CASE("choices suggest the nearest valid word") {
    CHECK(onlyError(std::string(kCube) + "interp = \"linaer\"\n[[object.keys]]\ntime = 0\nwxyz = [1,0,0,0]\n") ==
          "test.toml:4:10: error: object[0].interp: expected \"step\", \"linear\" or \"cubic\", found the string \"linaer\"; did you mean \"linear\"?\n");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "loop = \"pingpnog\"\n[[object.keys]]\ntime = 0\nwxyz = [1,0,0,0]\n"),
                   "did you mean \"pingpong\"?");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "ease = \"cubic-bezier(1.5, 0, 0.5, 1)\"\n[[object.keys]]\ntime = 0\nwxyz = [1,0,0,0]\n"),
                   "x1 and x2 must lie in [0, 1]");
}

TEST_CASE("parents: a missing parent and a cycle are errors") {
    CHECK(onlyError(std::string(kCube) + "parent = \"bsae\"\n[[object]]\nname = \"base\"\nmesh = \"cube\"\n") ==
          "test.toml:4:10: error: object[0].parent: no object is named \"bsae\"; did you mean \"base\"?\n");
    const auto r = loadText("[[object]]\nname = \"a\"\nmesh = \"cube\"\nparent = \"b\"\n"
                            "[[object]]\nname = \"b\"\nmesh = \"cube\"\nparent = \"a\"\n");
    CHECK_FALSE(r.scene);
    CHECK_CONTAINS(messages(r), "parents form a cycle: \"a\" -> \"b\" -> \"a\"");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "parent = \"cube\"\n"), "parents form a cycle: \"cube\" -> \"cube\"");
    CHECK_CONTAINS(onlyError(std::string(kCube) + kCube), "object[1].name: \"cube\" is already the name of object[0]");
}

TEST_CASE("mesh files that are missing, empty or not finite are scene errors at the mesh line") {
    const std::string dir = VERSOR_TEST_DATA_DIR;
    const auto meshError = [&](const std::string& file) {
        const auto r = versor::io::loadSceneText("[[object]]\nname = \"m\"\nmesh = \"" + file + "\"\n", "test.toml", dir);
        CHECK_FALSE(r.scene);
        return messages(r);
    };
    CHECK(meshError("missing.obj").find("test.toml:3:8: error: object[0].mesh: no built-in mesh named \"missing.obj\", and as a mesh file: cannot open") == 0);
    CHECK(meshError("empty.obj").find("test.toml:3:8: error: object[0].mesh: cannot use the mesh file: ") == 0);
    CHECK_CONTAINS(meshError("nonfinite.obj"), "object[0].mesh: cannot use the mesh file: ");
    CHECK_CONTAINS(meshError("cueb"), "did you mean \"cube\"?");
    const auto ok = versor::io::loadSceneText("[[object]]\nname = \"m\"\nmesh = \"tetrahedron.obj\"\n", "test.toml", dir);
    INFO(messages(ok));
    REQUIRE(ok.scene);
    CHECK(ok.scene->objects[0].mesh->triangleCount() == 4);
    for (const auto& v : ok.scene->objects[0].mesh->vertices) CHECK(glm::length(v.normal) == doctest::Approx(1.0));
}

TEST_CASE("STL, PLY and glTF mesh files load through the narrow readers, with normals computed when missing") {
    const std::string dir = VERSOR_TEST_DATA_DIR;
    for (const auto& [file, triangles] : {std::pair{"triangle.stl", 1}, {"square.ply", 2}, {"triangle.gltf", 1}}) {
        CAPTURE(file);
        const auto r = versor::io::loadSceneText(std::string("[[object]]\nname = \"m\"\nmesh = \"") + file + "\"\n",
                                                    "test.toml", dir);
        INFO(messages(r));
        REQUIRE(r.scene);
        const auto& mesh = *r.scene->objects[0].mesh;
        CHECK(mesh.triangleCount() == std::size_t(triangles));
        CHECK(mesh.bounds.max.x == doctest::Approx(1.0));
        for (const auto& v : mesh.vertices) CHECK(std::abs(v.normal.z) == doctest::Approx(1.0));  // all lie in z = 0
    }
}

TEST_CASE("limits guard the machine") {
    CHECK_CONTAINS(onlyError("[output]\nsize = [100000, 10]\n"), "from 1 to 16384");
    CHECK_CONTAINS(onlyError("[output]\nsize = [16384, 16384]\n"), "at most 67108864 pixels");
    CHECK_CONTAINS(onlyError("[output]\nframes = 2000000\n"), "expected a whole number from 1 to 1000000");
    CHECK_CONTAINS(onlyError("[output]\nduration = 100000\nfps = 1000\n"), "test.toml:2:12: error: output.duration: [output] duration makes the animation 100000001 frames long at 1000 fps; at most 1000000");
    CHECK_CONTAINS(onlyError("[output]\nsamples = 32\n"), "expected a whole number from 1 to 16");
    std::string many;
    for (int i = 0; i <= 10000; ++i) many += "[[object]]\nname = \"o" + std::to_string(i) + "\"\nmesh = \"cube\"\n";
    CHECK_CONTAINS(onlyError(many), "at most 10000 objects in a scene, found 10001");
    CHECK_CONTAINS(onlyError("[[object]]\nname = \"s\"\nmesh = { shape = \"icosphere\", subdivisions = 9 }\n"),
                   "object[0].mesh.subdivisions: expected a whole number from 0 to 8, found the integer 9");
}

TEST_CASE("a segment of exactly 180 degrees is ambiguous: a warning naming the key") {
    const auto r = loadText(std::string(kCube) + "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                            "[[object.keys]]\ntime = 1\nwxyz = [0, 0, 1, 0]\n");
    REQUIRE(r.scene);
    CHECK(r.diagnostics.errorCount() == 0);
    CHECK(messages(r).find("test.toml:4:1: warning: object[0].keys[0]: the rotation from this key to object[0].keys[1] is exactly 180°") == 0);
}

TEST_CASE("cubic segments cannot carry turns") {
    CHECK_CONTAINS(onlyError(std::string(kCube) + "interp = \"cubic\"\n[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\n" "[[object.keys]]\ntime = 1\naxis = [0, 1, 0]\nangle = 400\n"),
                   "object[0].keys[0].interp: cubic interpolation follows the shortest path, but the segment to " "object[0].keys[1] turns 400°");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\nturns = 2\n" "[[object.keys]]\ntime = 1\nwxyz = [1, 0, 0, 0]\n"),
                   "turns between two equal orientations have no axis");
}

TEST_CASE("cannot open a missing scene file: an error naming it") {
    const auto r = versor::io::loadSceneFile("no/such/scene.toml");
    CHECK_FALSE(r.scene);
    CHECK(messages(r).find("no/such/scene.toml: error: cannot open the scene file") == 0);
}

TEST_CASE("a lower-case or mixed-case Euler order is refused with both correct spellings") {
    for (const char* written : {"zyx", "Zyx", "zYX"}) {
        CAPTURE(written);
        const std::string message =
            onlyError(std::string(kCube) + "rotation = { euler = [10, 20, 30], order = \"" + written + "\" }\n");
        CHECK_CONTAINS(message,
                       "object[0].rotation.order: the sequence \"" + std::string(written) + "\" is not upper case");
        CHECK_CONTAINS(message, "order = \"ZYX\" with convention = \"intrinsic\"");
        CHECK_CONTAINS(message, "convention = \"extrinsic\"");
    }
    CHECK_CONTAINS(onlyError(std::string(kCube) + "rotation = { euler = [10, 20, 30], order = \"zyz\", convention = \"extrinsic\" }\n"),
                   "order = \"ZYZ\"");
}

TEST_CASE("TOML nested deeper than the limit is refused before parsing, at the place it goes too deep") {
    const auto deepKey = [](std::size_t parts) {
        std::string key = "a";
        for (std::size_t i = 1; i < parts; ++i) key += ".a";
        return key;
    };
    // Forty thousand levels overflowed the parser's stack; now a located error.
    const std::string dotted = onlyError(deepKey(40000) + " = 1\n");
    CHECK(dotted.find("test.toml:1:") == 0);
    CHECK_CONTAINS(dotted, "nest more than 32 levels deep");
    CHECK(onlyError("[" + deepKey(40000) + "]\n").find("test.toml:1:") == 0);
    CHECK_CONTAINS(onlyError("x = " + std::string(40000, '[') + "\n"), "nest more than 32 levels deep");
    std::string inlineTables = "x = ";
    for (int i = 0; i < 5000; ++i) inlineTables += "{ a = ";
    CHECK_CONTAINS(onlyError(inlineTables + "\n"), "nest more than 32 levels deep");
    // The limit counts a header's parts, dotted keys and brackets together.
    CHECK(onlyError("[" + deepKey(20) + "]\n" + deepKey(13) + " = 1\n").find("test.toml:2:") == 0);
    // Dots, brackets and '=' inside strings and comments are not structure.
    const auto r = versor::io::loadSceneText(
        "# " + deepKey(100) + " = [[[[\n[output]\nbackground = \"" + deepKey(100) + "\"\n", "test.toml", ".");
    CHECK_NOT_CONTAINS(messages(r), "nest more than");
    const auto multiLine = versor::io::loadSceneText(
        "[output]\nbackground = '''\n" + deepKey(100) + " = {{{{\n'''\n", "test.toml", ".");
    CHECK_NOT_CONTAINS(messages(multiLine), "nest more than");
}

TEST_CASE("an animation too long names the key that sets its length, with one rule for every spin speed") {
    const std::string spin = std::string(kCube) + "spin = { axis = [0, 1, 0], speed = ";
    // A spin of 1e-300 degrees a second once overflowed the frame count into one frame.
    for (const char* speed : {"1e-3", "1e-300", "-1e-300"}) {
        CAPTURE(speed);
        const std::string message = onlyError(spin + speed + " }\n");
        CHECK(message.find("test.toml:4:") == 0);
        CHECK_CONTAINS(message, "object[0].spin.speed: one turn of the slowest spin makes the animation ");
        CHECK_CONTAINS(message, "at most 1000000 are allowed");
    }
    // A length given in [output] renders part of the turn.
    CHECK(versor::io::loadSceneText(spin + "1e-300 }\n[output]\nframes = 10\n", "test.toml", ".").scene);
    const std::string key = onlyError(std::string(kCube) + "[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n"
                                      "[[object.keys]]\ntime = 1e8\nwxyz = [0, 1, 0, 0]\n");
    CHECK_CONTAINS(key, "object[0].keys[1]: the last key's time makes the animation 3000000001 frames long");
}

TEST_CASE("huge finite vectors are normalized without overflow or refused at load, never infinite at render time") {
    // Directions of any finite length are fine: they are scaled before normalizing.
    const auto ok = versor::io::loadSceneText(
        std::string(kCube) + "spin = { axis = [1e200, 1e200, 0], speed = 90 }\n[[object]]\nname = \"k\"\nmesh = \"cube\"\n"
        "rotation = { axis = [1e300, 0, 1e300], angle = 90 }\n[[object]]\nname = \"q\"\nmesh = \"cube\"\n"
        "rotation = { wxyz = [1e200, 1e200, 0, 0] }\n[[light]]\ndirection = [1e300, -1e300, 0]\n"
        "[camera]\nup = [0, 1e308, 0]\n",
        "test.toml", ".");
    INFO(messages(ok));
    REQUIRE(ok.scene);
    const auto& objects = ok.scene->objects;
    CHECK(objects[0].track.spin->axis.x == doctest::Approx(std::sqrt(0.5)));
    CHECK(objects[1].track.rotation.w() == doctest::Approx(std::sqrt(0.5)));
    CHECK(objects[2].track.rotation.w() == doctest::Approx(std::sqrt(0.5)));
    CHECK(objects[2].track.rotation.x() == doctest::Approx(std::sqrt(0.5)));
    CHECK(ok.scene->lights[0].direction.y == doctest::Approx(-std::sqrt(0.5)));
    CHECK(ok.scene->camera->up.y == 1.0);
    // Positions and scales are bounded, each at its own line.
    CHECK(onlyError(std::string(kCube) + "position = [1e200, 0, 0]\n").find("test.toml:4:12: error: object[0].position: coordinates lie within ±1e+09, found 1e+200") == 0);
    CHECK_CONTAINS(onlyError(std::string(kCube) + "pivot = [0, 1e10, 0]\n"), "object[0].pivot: coordinates lie within");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "scale = 1e300\n"), "object[0].scale: scale factors lie within 1e-06 to 1e+06");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "scale = [1, 1e-300, 1]\n"), "object[0].scale: scale factors lie within");
    CHECK_CONTAINS(onlyError("[camera]\nposition = [0, 0, 1e300]\n"), "camera.position: coordinates lie within");
    // Within bounds one by one, a chain of parents can still reach too far: the object where it does is named.
    std::string chain = "[[object]]\nname = \"o0\"\nmesh = \"cube\"\nscale = 1e6\n";
    for (int i = 1; i < 4; ++i)
        chain += "[[object]]\nname = \"o" + std::to_string(i) + "\"\nmesh = \"cube\"\nscale = 1e6\nparent = \"o" +
                 std::to_string(i - 1) + "\"\n";
    CHECK(onlyError(chain).find("test.toml:5:1: error: object[1]: with its parents' scales and positions, \"o1\" reaches 1.73e+12 units") == 0);
}

TEST_CASE("suggestions are bounded work, and a file's messages are bounded in number") {
    // Two 100k-character names once took 22 s of edit distance.
    const std::string longName(100000, 'a');
    const auto r = versor::io::loadSceneText("[[object]]\nname = \"" + longName + "\"\nmesh = \"cube\"\n[[object]]\nname = \"b\"\n"
                                                "mesh = \"cube\"\nparent = \"" + longName + "b\"\n",
                                                "test.toml", ".");
    CHECK_FALSE(r.scene);
    CHECK_CONTAINS(messages(r), "no object is named");
    CHECK_NOT_CONTAINS(messages(r), "did you mean");
    // Short typos are still suggested.
    CHECK_CONTAINS(onlyError(std::string(kCube) + "[[object]]\nname = \"b\"\nmesh = \"cube\"\nparent = \"cueb\"\n"),
                   "did you mean \"cube\"?");
    std::string many;
    for (int i = 0; i < 3000; ++i) many += "unknown" + std::to_string(i) + " = 1\n";
    const auto flood = versor::io::loadSceneText(many, "test.toml", ".");
    CHECK(flood.diagnostics.errorCount() == 3000);
    CHECK(flood.diagnostics.all().size() == versor::base::Diagnostics::kMaxKept);
    std::ostringstream printed;
    flood.diagnostics.print(printed);
    CHECK_CONTAINS(printed.str(), "test.toml: 2000 more errors and warnings not shown");
}

TEST_CASE("printable shows only visible UTF-8: controls, C1 escapes, stray bytes and noncharacters become hex") {
    using versor::base::printable;
    CHECK(printable("plain text, é and ✓") == "plain text, é and ✓");
    CHECK(printable("\x1b[31mred\n") == "\\x1b[31mred\\x0a");
    CHECK(printable("\xc2\x85") == "\\xc2\\x85");              // U+0085, a C1 control
    CHECK(printable("\xff\xfe ok") == "\\xff\\xfe ok");        // not UTF-8
    CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");              // an overlong '/'
    CHECK(printable("\xef\xbf\xbe") == "\\xef\\xbf\\xbe");     // U+FFFE
    CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80");     // a surrogate
    CHECK(printable(std::string(300, 'a'), 10) == "aaaaaaaaaa...");
}

TEST_CASE("non-ASCII characters outside strings and comments are refused before the parser sees them") {
    // toml++ 3.3.0 reaches __builtin_unreachable() on "a° = 1": undefined behaviour, not an error.
    CHECK(onlyError("a\xc2\xb0 = 1\n") == "test.toml:1:2: error: not valid TOML: a non-ASCII character outside a string or comment "
                                          "(keys that are not plain ASCII must be quoted)\n");
    CHECK(onlyError("[output]\nfps = \xe2\x80\x83" "30\n").find("test.toml:2:7: ") == 0);
    CHECK(onlyError("[t\xc3\xa9]\n").find("test.toml:1:3: ") == 0);
    // In strings and comments, and as a byte order mark, they are fine.
    const auto ok = versor::io::loadSceneText("\xEF\xBB\xBF# caf\xc3\xa9 \xc2\xb0\n[[object]]\nname = \"w\xc3\xbcrfel \xc2\xb0\"\nmesh = \"cube\"\n"
                                                 "\"\xc3\xa9\" = 1\n",
                                                 "test.toml", ".");
    CHECK_NOT_CONTAINS(messages(ok), "non-ASCII");
}

TEST_CASE("check.ignore takes rectangles of whole pixels, and each bad one is an error at its place") {
    const auto good = loadText(std::string(kCube) + "[check]\nignore = [[1, 2, 3, 4], [0, 0, 640, 16]]\n");
    REQUIRE(good.scene);
    REQUIRE(good.scene->check.ignore.size() == 2);
    CHECK(good.scene->check.ignore[0] == versor::scene::PixelRect{1, 2, 3, 4});
    CHECK(good.scene->check.ignore[1] == versor::scene::PixelRect{0, 0, 640, 16});
    CHECK(loadText(kCube).scene->check.ignore.empty());

    CHECK(onlyError(std::string(kCube) + "[check]\nignore = 3\n") ==
          "test.toml:5:10: error: check.ignore: expected an array of rectangles [[x, y, width, height], ...], found the integer 3\n");
    CHECK(onlyError(std::string(kCube) + "[check]\nignore = [[1, 2, 3]]\n") ==
          "test.toml:5:11: error: check.ignore[0]: expected an array of 4 numbers, found an array of 3 values\n");
    CHECK(onlyError(std::string(kCube) + "[check]\nignore = [[0, 0, 4, 4], [0.5, 0, 1, 1]]\n") ==
          "test.toml:5:25: error: check.ignore[1]: expected whole pixels [x, y, width, height]\n");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "[check]\nignore = [[-1, 0, 1, 1]]\n"), "check.ignore[0]: x and y are pixels");
    CHECK_CONTAINS(onlyError(std::string(kCube) + "[check]\nignore = [[0, 0, 0, 1]]\n"), "check.ignore[0]: width and height must be");
    // Every bad rectangle of the list, in one pass.
    CHECK(loadText(std::string(kCube) + "[check]\nignore = [[0, 0, 0, 1], [1e300, 0, 1, 1], [0, 0, 1, 1]]\n").diagnostics.errorCount() == 2);
}

TEST_CASE("check.region tables give parts of the frame their own tolerances, on some frames, and masks are resolved") {
    const std::string dir = VERSOR_TEST_DATA_DIR;
    const auto load = [&](const std::string& check) {
        return versor::io::loadSceneText(std::string(kCube) + "[output]\nframes = 10\n" + check, "test.toml", dir);
    };
    const auto good = load("[check]\nignore_mask = \"square.ply\"\n"
                           "[[check.region]]\nrect = [0, 0, 64, 8]\nfail_percent = 5\nmean_fail = 0.01\n"
                           "[[check.region]]\nmask = \"triangle.stl\"\nframes = \"2-4\"\nhard_fail = 0.5\n"
                           "[[check.region]]\nframes = 7\nignore = true\n");
    INFO(messages(good));
    REQUIRE(good.scene);
    const auto& c = good.scene->check;
    CHECK(c.ignoreMask == std::filesystem::canonical(dir + "/square.ply").string());
    CHECK(c.ignoreMaskSource.path == "check.ignore_mask");
    CHECK(c.ignoreMaskSource.where.line == 7);
    REQUIRE(c.regions.size() == 3);
    CHECK(c.regions[0].rect == versor::scene::PixelRect{0, 0, 64, 8});
    CHECK(c.regions[0].failPercent == 5.0);
    CHECK(c.regions[0].meanFail == 0.01);
    CHECK_FALSE(c.regions[0].fail);
    CHECK(c.regions[0].source.path == "check.region[0]");
    CHECK(c.regions[0].appliesTo(0));
    CHECK(c.regions[0].appliesTo(9));
    CHECK(c.regions[1].mask == std::filesystem::canonical(dir + "/triangle.stl").string());
    CHECK(c.regions[1].maskSource.path == "check.region[1].mask");
    CHECK_FALSE(c.regions[1].appliesTo(1));
    CHECK(c.regions[1].appliesTo(2));
    CHECK(c.regions[1].appliesTo(4));
    CHECK_FALSE(c.regions[1].appliesTo(5));
    CHECK(c.regions[2].ignore);
    CHECK(c.regions[2].appliesTo(7));
    CHECK_FALSE(c.regions[2].appliesTo(6));

    const auto error = [&](const std::string& check) {
        const auto r = load(check);
        CHECK_FALSE(r.scene);
        return messages(r);
    };
    CHECK(error("[check]\nignore_mask = \"absent.png\"\n").find("test.toml:7:15: error: check.ignore_mask: mask image: ") == 0);
    CHECK_CONTAINS(error("[check]\nignore_mask = \"../../CMakeLists.txt\"\n"), "check.ignore_mask: mask image: ");
    CHECK(error("[[check.region]]\nrect = [0, 0, 4, 4]\nmask = \"square.ply\"\n") ==
          "test.toml:8:8: error: check.region[0].mask: give a region a rect or a mask, not both\n");
    CHECK_CONTAINS(error("[[check.region]]\nrect = [0, 0, 0, 4]\n"), "check.region[0].rect: width and height must be");
    CHECK(error("[[check.region]]\nframes = \"4-2\"\n").find("test.toml:7:10: error: check.region[0].frames: ") == 0);
    CHECK_CONTAINS(error("[[check.region]]\nframes = 1.5\n"), "expected a frame number or a frame list such as \"40-47\"");
    // The grammar of render --frames, with its messages, at the key's line and column.
    CHECK(error("[[check.region]]\nframes = \"0,3-\"\n") ==
          "test.toml:7:10: error: check.region[0].frames: expected a frame number N or an inclusive range A-B of frame numbers, found \"3-\"\n");
    CHECK(error("[[check.region]]\nframes = \"0-9:0\"\n") ==
          "test.toml:7:10: error: check.region[0].frames: expected a step of 1 or more after ':' in \"0-9:0\", found \"0\"\n");
    CHECK_CONTAINS(error("[[check.region]]\nframes = \"\"\n"), "check.region[0].frames: expected a frame number N");
    CHECK_CONTAINS(error("[[check.region]]\nfail_percent = 101\n"), "check.region[0].fail_percent: ");
    CHECK_CONTAINS(error("[[check.region]]\nignore = 1\n"), "check.region[0].ignore: expected true or false");
    CHECK_CONTAINS(error("[[check.region]]\nfial = 0.1\n"), "did you mean \"fail\"?");
    // A region for frames the scene does not have is a warning, not silence.
    const auto past = load("[[check.region]]\nframes = \"12-20\"\nfail = 0.1\n");
    REQUIRE(past.scene);
    CHECK(messages(past).find("test.toml:6:1: warning: check.region[0].frames: applies to no frame: the scene has frames 0 to 9") == 0);
    CHECK_CONTAINS(messages(load("[[check.region]]\nignore = true\nfail = 0.1\n")),
                   "warning: check.region[0].fail: has no effect");
}

TEST_CASE("a check.region's frames take every form of render --frames: lists and steps") {
    const std::string dir = VERSOR_TEST_DATA_DIR;
    struct Case {
        const char* list;
        std::vector<std::int64_t> frames;  // written out by hand from the grammar's definition
    } cases[] = {
        {"0,3,7-9", {0, 3, 7, 8, 9}},
        {"1-9:4", {1, 5, 9}},          // 1, 1+4, 1+8
        {"2-8:3,0", {0, 2, 5, 8}},     // a stepped item and a single frame, in any order
        {"6-7,5,7-8", {5, 6, 7, 8}},   // overlapping items name each frame once
    };
    for (const Case& c : cases) {
        INFO(c.list);
        const auto r = versor::io::loadSceneText(std::string(kCube) + "[output]\nframes = 10\n[[check.region]]\nframes = \"" + c.list +
                                                     "\"\nfail = 0.1\n",
                                                 "test.toml", dir);
        INFO(messages(r));
        REQUIRE(r.scene);
        CHECK(messages(r).empty());
        const auto& region = r.scene->check.regions.at(0);
        for (std::int64_t f = 0; f < 10; ++f) {
            INFO("frame " << f);
            CHECK(region.appliesTo(f) == (std::find(c.frames.begin(), c.frames.end(), f) != c.frames.end()));
        }
    }
    // Some frames past the end are no warning while the region applies to one frame the scene has.
    const auto partly = versor::io::loadSceneText(std::string(kCube) + "[output]\nframes = 10\n[[check.region]]\nframes = \"8-20:2\"\nfail = 0.1\n",
                                                  "test.toml", dir);
    REQUIRE(partly.scene);
    CHECK(messages(partly).empty());
    CHECK(partly.scene->check.regions.at(0).appliesTo(8));
    CHECK_FALSE(partly.scene->check.regions.at(0).appliesTo(9));
}

TEST_CASE("a non-ASCII character right after a backslash in a string is refused") {
    // The fuzzers' finds: toml++ 3.3.0 reaches __builtin_unreachable() on these too.
    CHECK(onlyError("s = \"\"\"\\\n\xc2\xa7\"\"\"\n") ==
          "test.toml:2:1: error: a non-ASCII character right after a backslash in a string; "
          "versor's TOML parser cannot read it there (put a plain character first)\n");
    CHECK(onlyError("\"\"\"\\\xc2\xbd").find("test.toml:1:5: error: a non-ASCII character right after a backslash") == 0);
    CHECK(onlyError("s = \"\\ \xc2\xbd\"\n").find("test.toml:1:8: ") == 0);
    CHECK(onlyError("s = \"\"\"\\  \n   \n  \xc3\xa9\"\"\"\n").find("test.toml:3:3: ") == 0);
    // Elsewhere in the string, and after an escaped backslash, it is fine.
    for (const char* text : {"[output]\nbackground = \"\"\"x\\\n a\xc2\xa7\"\"\"\n", "[output]\nbackground = \"\"\"\xc2\xa7 \\\\\"\"\"\n"}) {
        CAPTURE(text);
        CHECK_NOT_CONTAINS(messages(versor::io::loadSceneText(text, "test.toml", ".")), "non-ASCII");
    }
}

TEST_CASE("a quote that cannot open a string does not hide what follows it from the non-ASCII check") {
    // The fuzzers' find: "z=6'é" reaches toml++'s __builtin_unreachable() at the é.
    CHECK(onlyError("z=6'\xc3\xa9").find("test.toml:1:5: error: not valid TOML: a non-ASCII character outside a string") == 0);
    CHECK(onlyError("a'\xc3\xa9' = 1\n").find("test.toml:1:3: ") == 0);
    // Where a token begins, it opens one as before.
    CHECK_NOT_CONTAINS(messages(versor::io::loadSceneText("[output]\nbackground='\xc3\xa9'\n", "test.toml", ".")), "non-ASCII");
}
