// The command line: exit statuses, validate's summary, sample's output.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "text_checks.hpp"

using versor::test::runVersor;

TEST_CASE("--version and --help exit 0") {
    const auto v = runVersor("--version");
    CHECK(v.status == 0);
    CHECK(v.out.find("versor 0.") == 0);
    const auto h = runVersor("--help");
    CHECK(h.status == 0);
    CHECK_CONTAINS(h.out, "validate");
    CHECK_CONTAINS(h.out, "sample");
    CHECK_CONTAINS(h.out, "render");
}

TEST_CASE("an unknown option is bad input, exit 2") {
    CHECK(runVersor("validate --no-such-option x.toml").status == 2);
}

TEST_CASE("validate: exit 0 and a summary for a good scene") {
    const auto r = runVersor(std::string("validate ") + VERSOR_SCENES_DIR + "/two-turns.toml");
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "73 frames");
    CHECK_CONTAINS(r.out, "720° about (0, 1, 0), 2 whole turns");
}

TEST_CASE("validate: says when the last frame is clamped to the last key, and counts one frame in the singular") {
    const auto dir = versor::test::scratchDirectory("validate-clamped");
    versor::test::writeFile(dir / "end.toml",
                            "[output]\nfps = 30\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                            "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 1.016, axis = [0, 1, 0], angle = 90 }]\n");
    const auto r = runVersor("validate " + (dir / "end.toml").string());
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out,
                   "32 frames (0 to 31, t = 0 to 1.016 s; frame 31, due at 1.03333 s, is clamped to the end of the animation)");
    versor::test::writeFile(dir / "still.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto one = runVersor("validate " + (dir / "still.toml").string());
    CHECK(one.status == 0);
    CHECK_CONTAINS(one.out, "1 frame (0, t = 0 s)");
    CHECK_NOT_CONTAINS(one.out, "1 frames");
}

TEST_CASE("--fps F: every command that takes a scene takes it, and it changes the frame rate, not the seconds") {
    for (const char* command : {"render", "sample", "check", "validate", "export", "plot", "sheet", "verify"}) {
        CAPTURE(command);
        CHECK_CONTAINS(runVersor(std::string(command) + " --help").out, "--fps");
    }
    const auto dir = versor::test::scratchDirectory("fps-option");
    versor::test::writeFile(dir / "two.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                                              "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 2, axis = [0, 1, 0], angle = 90 }]\n");
    const auto r = runVersor("validate " + (dir / "two.toml").string() + " --fps 60");
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "60 fps, 121 frames (0 to 120, t = 0 to 2 s)");  // 2 s · 60 + 1
    // Frame 45 at 60 fps is t = 0.75 s: 33.75° about y, w = cos(16.875°).
    const auto s = runVersor("sample " + (dir / "two.toml").string() + " --fps 60 --frames 45");
    CHECK(s.status == 0);
    CHECK_CONTAINS(s.out, "\"time\":0.75,");
    const auto zero = runVersor("validate " + (dir / "two.toml").string() + " --fps 0");
    CHECK(zero.status == 2);
    CHECK_CONTAINS(zero.err, "--fps expects frames a second above 0");
}

TEST_CASE("--animation and --camera on a TOML scene are bad input naming the option, not ignored") {
    const auto dir = versor::test::scratchDirectory("toml-asset-options");
    versor::test::writeFile(dir / "s.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto a = runVersor("validate " + (dir / "s.toml").string() + " --animation walk");
    CHECK(a.status == 2);
    CHECK_CONTAINS(a.err, "--animation applies to a glTF asset given as the scene");
    CHECK(a.out.empty());
    const auto c = runVersor("render " + (dir / "s.toml").string() + " --camera 0 -o " + (dir / "out").string());
    CHECK(c.status == 2);
    CHECK_CONTAINS(c.err, "--camera applies to a glTF asset given as the scene");
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "frame_0000.png"));
}

TEST_CASE("the README's commands name files the repository ships") {
    const std::filesystem::path root = std::filesystem::path(VERSOR_SCENES_DIR).parent_path();
    std::ifstream readme(root / "README.md");
    REQUIRE(readme);
    std::string line;
    int named = 0;
    while (std::getline(readme, line)) {
        if (line.rfind("build/bin/versor ", 0) != 0) continue;
        std::istringstream words(line.substr(0, line.find('#')));
        std::string word, previous;
        while (words >> word) {
            const bool input = word.ends_with(".toml") || word.ends_with(".gltf") || word.ends_with(".glb");
            if (input && previous != "-o") {  // what -o names is written, not read
                CAPTURE(line);
                CHECK(std::filesystem::exists(root / word));
                ++named;
            }
            previous = word;
        }
    }
    CHECK(named > 10);
}

TEST_CASE("validate: exit 2 with every error for a bad scene") {
    const auto dir = versor::test::scratchDirectory("validate-bad");
    versor::test::writeFile(dir / "bad.toml", "[output]\nfps = 0\n[[object]]\nname = \"x\"\nmesh = \"cubee\"\n");
    const auto r = runVersor("validate " + (dir / "bad.toml").string());
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "bad.toml:2:7: error: output.fps");
    CHECK_CONTAINS(r.err, "bad.toml:5:8: error: object[0].mesh");
    CHECK_CONTAINS(r.err, "2 errors");
    CHECK(r.out.empty());
}

TEST_CASE("sample: one JSON line per frame and object, full precision") {
    const auto r = runVersor(std::string("sample ") + VERSOR_SCENES_DIR + "/essay-rotation.toml --frames 59-60");
    CHECK(r.status == 0);
    std::istringstream lines(r.out);
    std::string line;
    int count = 0;
    while (std::getline(lines, line)) {
        ++count;
        CHECK(line.front() == '{');
        CHECK_CONTAINS(line, "\"wxyz\":[");
    }
    CHECK(count == 4);  // two frames, two objects
    CHECK_CONTAINS(r.out,
                   "{\"frame\":60,\"time\":2,\"object\":\"cube\",\"wxyz\":[0.5,0.49999999999999983,0.5,-0.49999999999999994],");
}

TEST_CASE("sample: CSV with a header") {
    const auto r = runVersor(std::string("sample ") + VERSOR_SCENES_DIR + "/turntable.toml --frames 0 --format csv");
    CHECK(r.status == 0);
    CHECK(r.out.find("frame,time,object,w,x,y,z,m00,m10,m20,m30,m01") == 0);
    CHECK_CONTAINS(r.out, "\n0,0,\"torus\",1,0,0,0,");
}

TEST_CASE("sample --frames takes the lists and steps of render --frames") {
    const auto dir = versor::test::scratchDirectory("sample-frame-lists");
    versor::test::writeFile(dir / "one.toml", "[output]\nfps = 10\nframes = 20\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    struct Case {
        const char* list;
        std::vector<std::int64_t> frames;  // written out by hand from the grammar's definition
    } cases[] = {
        {"0,3,7-9", {0, 3, 7, 8, 9}},
        {"1-19:6", {1, 7, 13, 19}},  // 1, 1+6, 1+12, 1+18
        {"12,2-8:3,3", {2, 3, 5, 8, 12}},
    };
    for (const Case& c : cases) {
        INFO(c.list);
        const auto r = runVersor("sample " + (dir / "one.toml").string() + " --format csv --frames " + c.list);
        REQUIRE(r.status == 0);
        std::istringstream lines(r.out);
        std::string line;
        std::getline(lines, line);  // the header
        std::vector<std::int64_t> frames;
        std::vector<double> times;
        while (std::getline(lines, line)) {
            frames.push_back(std::stoll(line.substr(0, line.find(','))));
            times.push_back(std::stod(line.substr(line.find(',') + 1)));
        }
        CHECK(frames == c.frames);
        for (std::size_t i = 0; i < frames.size() && i < times.size(); ++i) CHECK(times[i] == doctest::Approx(double(frames[i]) / 10));
    }
    for (const char* bad : {"0,,3", "0-9:0", "3:2", "0,25"}) {
        INFO(bad);
        const auto r = runVersor("sample " + (dir / "one.toml").string() + " --frames " + bad);
        CHECK(r.status == 2);
        CHECK_CONTAINS(r.err, "versor sample: --frames: ");
        CHECK(r.out.empty());
    }
}

TEST_CASE("a check.region's frames in the grammar of render --frames: a list is valid, a bad one exit 2 at its line") {
    const auto dir = versor::test::scratchDirectory("region-frame-lists");
    const std::string scene = "[output]\nframes = 20\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n[[check.region]]\nfail = 0.5\nframes = ";
    versor::test::writeFile(dir / "good.toml", scene + "\"0,3,7-9,10-19:3\"\n");
    const auto good = runVersor("validate " + (dir / "good.toml").string());
    CHECK(good.status == 0);
    CHECK(good.err.empty());
    versor::test::writeFile(dir / "bad.toml", scene + "\"0,3:2\"\n");
    const auto bad = runVersor("validate " + (dir / "bad.toml").string());
    CHECK(bad.status == 2);
    CHECK_CONTAINS(bad.err, "bad.toml:8:10: error: check.region[0].frames: a step needs a range A-B before it");
}

TEST_CASE("sample: a bad frame range is bad input") {
    const auto r = runVersor(std::string("sample ") + VERSOR_SCENES_DIR + "/turntable.toml --frames 9-2");
    CHECK(r.status == 2);
    CHECK_CONTAINS(r.err, "ends before it starts");
}
