// [output] label: the grammar's faults at their file:line:column, and each
// field's text against a closed form computed here (Rodrigues' matrix, the
// ZYX angles read from it, the angle of a linear segment).
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "scene_test_support.hpp"
#include "text_checks.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/frame_label.hpp"

using versor::test::loadText;
using versor::test::loadValid;
using versor::test::messages;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A box turning about Z from 0° at t = 0 to 90° at t = 2 (45°/s), and a
// fixed cube turned 70° about (1, 2, 3).
std::string sceneWith(const std::string& outputLines) {
    return "[output]\nfps = 10\n" + outputLines +
           "\n[[object]]\nname = \"box\"\nmesh = \"cube\"\n"
           "[[object.keys]]\ntime = 0\naxis = [0, 0, 1]\nangle = 0\n"
           "[[object.keys]]\ntime = 2\naxis = [0, 0, 1]\nangle = 90\n"
           "[[object]]\nname = \"tilted\"\nmesh = \"cube\"\nrotation = { axis = [1, 2, 3], angle = 70 }\n";
}

std::string textAt(const versor::scene::Scene& scene, std::int64_t frame) {
    std::vector<versor::scene::ObjectState> states;
    const double t = scene.output.timeOfFrame(frame);
    versor::scene::evaluateScene(scene, t, states);
    return versor::scene::labelText(*scene.output.label, scene, frame, t, states);
}

std::string fixed(double value, int precision, bool plus = false) {
    std::ostringstream s;
    if (plus) s << std::showpos;
    s << std::fixed << std::setprecision(precision) << value;
    return s.str();
}

// Rodrigues: the matrix of a turn by `degrees` about the unit `axis`.
std::array<std::array<double, 3>, 3> rodrigues(std::array<double, 3> axis, double degrees) {
    const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n, a = degrees * kPi / 180;
    const double c = std::cos(a), s = std::sin(a), C = 1 - c;
    return {{{c + x * x * C, x * y * C - z * s, x * z * C + y * s},
             {y * x * C + z * s, c + y * y * C, y * z * C - x * s},
             {z * x * C - y * s, z * y * C + x * s, c + z * z * C}}};
}

std::string onlyError(const std::string& outputLines) {
    const auto r = loadText(sceneWith(outputLines));
    CHECK_FALSE(r.scene);
    CHECK(r.diagnostics.errorCount() == 1);
    return messages(r);
}

}  // namespace

TEST_CASE("a label's time, frame, angle and speed are those of the frame") {
    const auto scene = loadValid(sceneWith("label = \"{time:.2f} s  frame {frame}  {box.angle:.1f} deg  {box.speed:.3f} deg/s\""));
    REQUIRE(scene.output.label);
    CHECK(scene.output.label->corner == versor::scene::LabelCorner::TopLeft);
    for (const std::int64_t f : {0, 3, 7, 10, 15}) {
        const double t = double(f) / 10;
        // The segment turns 45°/s about one axis; the speed's central
        // difference straddles t = 0, where the first key holds before.
        const double speed = f == 0 ? 22.5 : 45.0;
        const std::string expected =
            fixed(t, 2) + " s  frame " + std::to_string(f) + "  " + fixed(45 * t, 1) + " deg  " + fixed(speed, 3) + " deg/s";
        CHECK(textAt(scene, f) == expected);
    }
}

TEST_CASE("a label's Euler angles are those of the rotation's matrix") {
    const auto scene = loadValid(sceneWith(
        "label = \"{tilted.angle:.4f} {tilted.euler.ZYX[0]:+.4f} {tilted.euler.ZYX[1]:+.4f} {tilted.euler.ZYX[2]:+.4f} "
        "{tilted.euler.XYZ.extrinsic[0]:.4f}|{box.euler.ZYX[0]:08.3f}|{{literal}}\"\nlabel_corner = \"bottom-right\""));
    CHECK(scene.output.label->corner == versor::scene::LabelCorner::BottomRight);
    const auto R = rodrigues({1, 2, 3}, 70);
    // Intrinsic Z-Y'-X'' is R = Rz(a) Ry(b) Rx(c); extrinsic XYZ is the same
    // rotation with the angles (c, b, a).
    const double a = std::atan2(R[1][0], R[0][0]) * 180 / kPi;
    const double b = -std::asin(R[2][0]) * 180 / kPi;
    const double c = std::atan2(R[2][1], R[2][2]) * 180 / kPi;
    const std::string expected = fixed(70, 4) + " " + fixed(a, 4, true) + " " + fixed(b, 4, true) + " " + fixed(c, 4, true) + " " +
                                 fixed(c, 4) + "|" + "0022.500" + "|{literal}";
    CHECK(textAt(scene, 5) == expected);
}

TEST_CASE("object names the first object, and the default formats are 2 decimals and whole frames") {
    const auto scene = loadValid(sceneWith("label = \"{object.angle} {frame} {frame:4d} {frame:.1f} {time}\""));
    CHECK(textAt(scene, 12) == fixed(54, 2) + " 12   12 12.0 " + fixed(1.2, 2));
}

TEST_CASE("a label's faults are reported at their column, naming the field or the spec") {
    // label = "..." starts at column 9; its text at column 10.
    CHECK(onlyError("label = \"t {tim}\"") ==
          "test.toml:3:13: error: output.label: unknown field \"tim\"; expected time, frame, or OBJECT.angle, OBJECT.speed, "
          "OBJECT.euler.ORDER[i] (ORDER as in `order`, such as ZYX; OBJECT.euler.ORDER.extrinsic[i] for the extrinsic "
          "sequence; i 0, 1 or 2)\n");
    CHECK_CONTAINS(onlyError("label = \"{time:.2x}\""), "test.toml:3:16: error: output.label: format spec \".2x\": expected");
    CHECK_CONTAINS(onlyError("label = \"{time:d}\""), "'d' prints whole numbers, for frame only");
    CHECK_CONTAINS(onlyError("label = \"{time:99.1f}\""), "a width of at most 40");
    CHECK_CONTAINS(onlyError("label = \"{time:.13f}\""), "a precision of at most 12");
    CHECK_CONTAINS(onlyError("label = \"{boxx.angle}\""),
                   "3:11: error: output.label: field \"boxx.angle\": no object is named \"boxx\"; the objects are \"box\", \"tilted\"");
    CHECK_CONTAINS(onlyError("label = \"{box.euler.zyx[0]}\""), "\"zyx\" is no Euler sequence; expected one of XYZ");
    CHECK_CONTAINS(onlyError("label = \"{box.euler.zyx[0]}\""), "(upper case, as `order` is)");
    CHECK_CONTAINS(onlyError("label = \"{box.euler.ZYX[3]}\""), "expected the angle's index after the sequence, [0], [1] or [2]");
    CHECK_CONTAINS(onlyError("label = \"{box.euler.ZYX}\""), "expected the angle's index");
    CHECK_CONTAINS(onlyError("label = \"a } b\""), "3:12: error: output.label: a '}' that closes no field; write '}}' for a brace");
    CHECK_CONTAINS(onlyError("label = \"{time\""), "3:10: error: output.label: a '{' whose field is not closed by '}'");
    CHECK_CONTAINS(onlyError("label_corner = \"middle\"\nlabel = \"x\""), "label_corner");
    CHECK_CONTAINS(onlyError("label = \"" + std::string(257, 'x') + "\""), "a label of at most 256 bytes, found 257");
    std::string many;
    for (int i = 0; i < 17; ++i) many += "{frame}";
    CHECK_CONTAINS(onlyError("label = \"" + many + "\""), "at most 16 fields in a label");
    // With an escape the text's columns are not the file's: the string's start is named.
    CHECK_CONTAINS(onlyError("label = \"\\u00b0 {tim}\""), "test.toml:3:9: error: output.label: unknown field \"tim\"");
}

TEST_CASE("every fault of a label is reported in one pass") {
    const auto r = loadText(sceneWith("label = \"{tim} {box.angle:q} {nobody.speed}\""));
    CHECK_FALSE(r.scene);
    CHECK(r.diagnostics.errorCount() == 3);
}

TEST_CASE("a frame's text is bounded, cut on a character") {
    // 16 fields of 40 characters after 42 bytes of text would be 682 bytes.
    std::string label = std::string(40, 'a') + "\\u00b0";
    for (int i = 0; i < 16; ++i) label += "{time:40.1f}";
    const auto scene = loadValid(sceneWith("label = \"" + label + "\""));
    const std::string text = textAt(scene, 1);
    CHECK(text.size() <= versor::scene::kMaxLabelTextBytes);
    CHECK(text.substr(text.size() - 3) == "...");
    CHECK(text.substr(0, 42) == std::string(40, 'a') + "\xC2\xB0");
}

TEST_CASE("label_corner without a label is a warning") {
    const auto r = loadText(sceneWith("label_corner = \"top-right\""));
    REQUIRE(r.scene);
    CHECK_CONTAINS(messages(r), "output.label_corner: has no label to place");
}
