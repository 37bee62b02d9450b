// versor render from the command line: output, determinism across runs and
// --jobs, and the errors a user meets.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>

#include "run_command.hpp"
#include "text_checks.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = VERSOR_SCENES_DIR;
}  // namespace

TEST_CASE("render writes the frames and a summary, exit 0") {
    const auto dir = scratchDirectory("render-basic");
    const auto r = runVersor("render " + kScenes + "/essay-rotation.toml -o " + dir.string() + " --frames 0-3 --size 64x48");
    CHECK(r.status == 0);
    CHECK(r.out.find("versor render: 4 frames in") == 0);
    CHECK_CONTAINS(r.out, dir.string());
    for (const char* n : {"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}) CHECK(fs::exists(dir / n));
    CHECK_FALSE(fs::exists(dir / "frame_0004.png"));
}

TEST_CASE("the same frames in two runs and with different --jobs are identical byte for byte") {
    const auto a = scratchDirectory("render-jobs1"), b = scratchDirectory("render-jobs2");
    const std::string common = " --frames 10-15 --size 96x72 -q";
    REQUIRE(runVersor("render --demo -o " + a.string() + " --jobs 1" + common).status == 0);
    REQUIRE(runVersor("render --demo -o " + b.string() + " --jobs 2" + common).status == 0);
    for (int f = 10; f <= 15; ++f) {
        const std::string name = "frame_00" + std::to_string(f) + ".png";
        CHECK(bytesOf(a / name).size() > 100);
        CHECK(bytesOf(a / name) == bytesOf(b / name));
    }
}

TEST_CASE("an output folder that cannot be made is a failure of the system, exit 3") {
    const auto dir = scratchDirectory("render-unwritable");
    versor::test::writeFile(dir / "a-file", "not a folder");
    const auto r = runVersor("render --demo --frame 0 -o " + (dir / "a-file" / "frames").string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "versor render: error: cannot create the output folder");
}

TEST_CASE("an impossible size is bad input, exit 2") {
    for (const char* size : {"0x10", "100000x10", "64", "64x48x2"}) {
        const auto r = runVersor(std::string("render --demo --frame 0 -o ") + scratchDirectory("render-size").string() + " --size " + size);
        CAPTURE(size);
        CHECK(r.status == 2);
        CHECK_CONTAINS(r.err, "--size: expected WIDTHxHEIGHT");
    }
}

TEST_CASE("more samples than llvmpipe offers is bad input, exit 2, and says so") {
    const auto r = runVersor("render --demo --frame 0 --samples 16 -o " + scratchDirectory("render-samples").string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "16 samples asked for, but this OpenGL");
    CHECK_CONTAINS(r.err, "offers at most");
}

TEST_CASE("frames outside the scene and scene errors are bad input, exit 2") {
    const auto dir = scratchDirectory("render-bad");
    CHECK(runVersor("render --demo --frames 100-200 -o " + dir.string()).status == 2);
    versor::test::writeFile(dir / "bad.toml", "[output]\nsize = [0, 0]\n");
    const auto r = runVersor("render " + (dir / "bad.toml").string() + " -o " + dir.string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "bad.toml:2:8: error: output.size");
    CHECK(runVersor("render -o " + dir.string()).status == 2);  // neither a scene nor --demo
    CHECK(runVersor("render --demo --pattern frame.png -o " + dir.string()).status == 2);
}

TEST_CASE("transparent backgrounds and other formats by the pattern's extension") {
    const auto dir = scratchDirectory("render-formats");
    versor::test::writeFile(dir / "clear.toml",
                            "[output]\nsize = [32, 32]\nbackground = [0, 0, 0, 0]\n[[object]]\nname = \"c\"\nmesh = \"cube\"\n");
    CHECK(runVersor("render " + (dir / "clear.toml").string() + " -q -o " + dir.string()).status == 0);
    CHECK(fs::exists(dir / "frame_0000.png"));
    CHECK(runVersor("render " + (dir / "clear.toml").string() + " -q --pattern f_#.tif -o " + dir.string()).status == 0);
    CHECK(fs::exists(dir / "f_0.tif"));
}

TEST_CASE("every example scene renders, and not to a blank picture") {
    for (const auto& entry : fs::directory_iterator(kScenes)) {
        if (entry.path().extension() != ".toml") continue;
        const auto dir = scratchDirectory("render-example-" + entry.path().stem().string());
        CAPTURE(entry.path().string());
        const auto r = runVersor("render " + entry.path().string() + " --frame 1 --size 64x48 -q -o " + dir.string());
        CHECK(r.status == 0);
        auto in = OIIO::ImageInput::open((dir / "frame_0001.png").string());
        REQUIRE(in);
        const int channels = in->spec().nchannels;
        std::vector<unsigned char> pixels(std::size_t(64 * 48 * channels));
        REQUIRE(in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, pixels.data()));
        // At least a hundredth of the picture differs from its top-left corner.
        int differing = 0;
        for (std::size_t p = 0; p < pixels.size(); p += std::size_t(channels))
            for (int c = 0; c < channels; ++c)
                if (std::abs(int(pixels[p + std::size_t(c)]) - int(pixels[std::size_t(c)])) > 8) {
                    ++differing;
                    break;
                }
        CHECK(differing > 64 * 48 / 100);
    }
}

TEST_CASE("diff: exit 0 for a match, 1 for a difference, 2 for a missing file") {
    const auto dir = scratchDirectory("diff-cli");
    REQUIRE(runVersor("render --demo --frames 0-1 --size 64x48 -q -o " + dir.string()).status == 0);
    const std::string a = (dir / "frame_0000.png").string(), b = (dir / "frame_0001.png").string();
    const auto same = runVersor("diff " + a + " " + a);
    CHECK(same.status == 0);
    CHECK_CONTAINS(same.out, ": exact");
    const auto different = runVersor("diff " + a + " " + b + " -o " + (dir / "d.png").string());
    CHECK(different.status == 1);
    CHECK_CONTAINS(different.out, "FAIL: ");
    CHECK_CONTAINS(different.out, "max error ");
    CHECK(fs::exists(dir / "d.png"));
    CHECK(runVersor("diff " + a + " " + b + " --fail-percent 100 --hard-fail 1 --mean-fail 1").status == 0);
    const auto missing = runVersor("diff " + a + " " + (dir / "nope.png").string());
    CHECK(missing.status == 2);
    CHECK_CONTAINS(missing.err, "no such file");
}

TEST_CASE("diff: tolerances that are not finite numbers in range are bad input, for check too") {
    const auto dir = scratchDirectory("diff-nan");
    REQUIRE(runVersor("render --demo --frames 0-1 --size 64x48 -q -o " + dir.string()).status == 0);
    const std::string pair = (dir / "frame_0000.png").string() + " " + (dir / "frame_0001.png").string();
    for (const char* option : {"--fail", "--fail-percent", "--hard-fail", "--mean-fail"})
        for (const char* value : {"nan", "NaN", "inf", "-1", "1e999"}) {
            CAPTURE(option);
            CAPTURE(value);
            const auto r = runVersor("diff " + pair + " " + option + " " + value);
            CHECK(r.status == 2);
            CHECK(r.err.find(std::string(option) + ": expected a number from 0 to ") == 0);
        }
    const auto check = runVersor("check " + kScenes + "/essay-rotation.toml --golden " + dir.string() + " --fail nan");
    CHECK(check.status == 2);
    CHECK(check.err.find("--fail: expected a number from 0 to 1, found \"nan\"") == 0);
}

TEST_CASE("diff -o: a format nobody writes or a folder that does not exist is bad input before comparing") {
    const auto dir = scratchDirectory("diff-output");
    REQUIRE(runVersor("render --demo --frames 0-1 --size 64x48 -q -o " + dir.string()).status == 0);
    const std::string pair = (dir / "frame_0000.png").string() + " " + (dir / "frame_0001.png").string();
    const auto xyz = runVersor("diff " + pair + " -o " + (dir / "d.xyz").string());
    CHECK(xyz.status == 2);
    CHECK(xyz.err == "versor diff: -o " + (dir / "d.xyz").string() + ": no image writer for \".xyz\" files\n");
    CHECK(xyz.out.empty());  // refused before any comparison
    const auto folder = runVersor("diff " + pair + " -o " + (dir / "no-such" / "d.png").string());
    CHECK(folder.status == 2);
    CHECK_CONTAINS(folder.err, "the folder " + (dir / "no-such").string() + " does not exist");
    const auto bare = runVersor("diff " + pair + " -o " + (dir / "d").string());
    CHECK(bare.status == 2);
    CHECK_CONTAINS(bare.err, "has no file extension");
    // A symlink at -o is replaced by the difference image; what it points to is left alone.
    versor::test::writeFile(dir / "victim", "not versor's to write");
    fs::create_symlink(dir / "victim", dir / "d.png");
    CHECK(runVersor("diff " + pair + " -o " + (dir / "d.png").string()).status == 1);
    CHECK(bytesOf(dir / "victim") == "not versor's to write");
    CHECK(fs::is_regular_file(fs::symlink_status(dir / "d.png")));
    CHECK_FALSE(fs::exists(dir / "d.xyz"));
}

TEST_CASE("check: makes goldens, passes against them, fails with a report when the scene moves") {
    const auto dir = scratchDirectory("check-cli");
    const std::string scene = kScenes + "/essay-rotation.toml";
    const auto made = runVersor("check " + scene + " --golden " + (dir / "golden").string() + " --update missing");
    CHECK(made.status == 0);
    CHECK_CONTAINS(made.out, "wrote ");
    CHECK(runVersor("check " + scene + " --golden " + (dir / "golden").string()).status == 0);
    std::ifstream in(scene);
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    text.replace(text.find("euler = [45, 90, -45]"), 21, "euler = [46, 90, -45]");
    versor::test::writeFile(dir / "moved.toml", text);
    const auto moved = runVersor("check " + (dir / "moved.toml").string() + " --golden " + (dir / "golden").string() +
                                 " --report " + (dir / "report").string());
    CHECK(moved.status == 1);
    CHECK_CONTAINS(moved.out, "frame 0: exact");
    CHECK_CONTAINS(moved.out, "frame 60: FAIL");
    CHECK_CONTAINS(moved.out, "note: the goldens were made in this same environment");
    CHECK(fs::exists(dir / "report" / "index.html"));
    CHECK(fs::exists(dir / "report" / "junit.xml"));
    // No golden folder: every frame fails as having no golden (exit 1), never a silent pass.
    const auto none = runVersor("check " + scene + " --golden " + (dir / "no-such").string());
    CHECK(none.status == 1);
    CHECK_CONTAINS(none.out, "frame 0: no golden");
}

TEST_CASE("--timings prints the time of each stage and of the first frame") {
    const auto dir = scratchDirectory("render-timings");
    const auto r = runVersor("render --demo --frames 0-2 --size 64x48 -q --timings -o " + dir.string());
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "stage timings, milliseconds a frame");
    CHECK_CONTAINS(r.out, "encode and write ");
    CHECK_CONTAINS(r.out, "first frame on disk ");
}

namespace {
// A start-up line of --timings: "  <name>  <length> ms  (<from> to <to>)", in ms.
struct StartupLine {
    double length = -1, from = -1, to = -1;
};

std::optional<StartupLine> startupLine(const std::string& out, const std::string& name) {
    for (std::size_t at = 0; (at = out.find(name, at)) != std::string::npos; at += name.size()) {
        const std::size_t lineStart = out.rfind('\n', at) + 1;
        if (out.find_first_not_of(' ', lineStart) != at) continue;  // a name inside another line
        const std::string line = out.substr(at, out.find('\n', at) - at);
        static const std::regex numbers(R"(\s(-?[0-9.]+) ms  \(\s*(-?[0-9.]+) to\s+(-?[0-9.]+)\)$)");
        std::smatch m;
        if (!std::regex_search(line, m, numbers)) continue;
        return StartupLine{std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
    }
    return std::nullopt;
}
}  // namespace

TEST_CASE("--timings prints every step of the start-up with its length, none beyond the whole run") {
    const auto dir = scratchDirectory("render-startup-timings");
    const auto begin = std::chrono::steady_clock::now();
    const auto r = runVersor("render --demo --frames 0-2 --size 64x48 -q --timings -o " + dir.string());
    // The whole process as the test saw it: an upper bound for every step, which the command times itself.
    const double wallMs = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    REQUIRE(r.status == 0);
    CHECK_CONTAINS(r.out, "start-up, milliseconds from the command's start");
    const std::vector<std::string> path = {
        "scene loaded", "GL context (", "renderer set up", "shaders compiled and linked",
        "pattern's format checked", "first frame drawn (llvmpipe compiles", "first frame read back",
        "first frame encoded and written"};
    double firstFrameEnd = 0;
    for (const std::string& name : path) {
        CAPTURE(name);
        const auto line = startupLine(r.out, name);
        REQUIRE(line);
        CHECK(line->length >= 0);
        CHECK(line->from >= 0);
        CHECK(line->to >= line->from);
        // Each of the three is printed to a microsecond: they agree to two.
        CHECK(std::abs(line->length - (line->to - line->from)) <= 0.0021);
        CHECK(line->to <= wallMs);
        if (name == "first frame encoded and written") firstFrameEnd = line->to;
    }
    // Steps in order on the drawing thread: each ends before the next begins.
    for (std::size_t i = 0; i + 1 < 8; ++i) {
        if (i == 2) continue;  // the shaders are inside the renderer's set-up
        const auto a = startupLine(r.out, path[i]), b = startupLine(r.out, path[i + 1]);
        CAPTURE(path[i]);
        REQUIRE(a);
        REQUIRE(b);
        CHECK(a->to <= b->from + 0.0011);
    }
    const auto inside = startupLine(r.out, "shaders compiled and linked"), outer = startupLine(r.out, "renderer set up");
    REQUIRE(inside);
    REQUIRE(outer);
    CHECK(inside->from >= outer->from - 0.0011);
    CHECK(inside->to <= outer->to + 0.0011);
    // The total: after every step of the first frame, within the whole run.
    const auto total = r.out.find("first frame on disk ", r.out.find("start-up, milliseconds"));
    REQUIRE(total != std::string::npos);
    double onDisk = -1;
    REQUIRE(std::sscanf(r.out.c_str() + total, "first frame on disk %lf ms after the command started", &onDisk) == 1);
    CHECK(onDisk >= firstFrameEnd - 0.0011);
    CHECK(onDisk <= wallMs);
    // PNG frames are versor's own: the image library is never loaded.
    CHECK(r.out.find("image library loaded") == std::string::npos);
}

TEST_CASE("--timings times the image library's load when the frames need it") {
    const auto dir = scratchDirectory("render-startup-timings-tiff");
    const auto begin = std::chrono::steady_clock::now();
    const auto r = runVersor("render --demo --frames 0-1 --size 64x48 -q --timings --pattern frame_####.tif -o " + dir.string());
    const double wallMs = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    REQUIRE(r.status == 0);
    const auto load = startupLine(r.out, "image library loaded");
    REQUIRE(load);
    CHECK(load->length > 0);
    CHECK(load->to <= wallMs);
    CHECK(startupLine(r.out, "pattern's format checked"));
}

TEST_CASE("render: a scene with a label and no font is exit 3 naming the font, before any frame") {
    const fs::path dir = versor::test::scratchDirectory("render-label-font");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/two_vehicles.toml";
    const auto r = versor::test::runVersor("render " + scene + " --frames 0 -q -o " + (dir / "frames").string(),
                                           "VERSOR_FONT=" + (dir / "gone.ttf").string());
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "[output] label");
    CHECK_CONTAINS(r.err, "gone.ttf");
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0000.png"));
}

TEST_CASE("validate: a label's corner and its first frame's text as drawn") {
    const auto r = versor::test::runVersor("validate " + std::string(VERSOR_SCENES_DIR) + "/two_vehicles.toml");
    CHECK(r.status == 0);
    // At 0 s both vehicles are at their first samples, the identity: every angle 0.
    CHECK_CONTAINS(r.out, "  label: top-left, frame 0 reads \"0.0 s  frame 0  v1 yaw +0.0 deg  v2 roll +0.0 deg\"\n");
}
