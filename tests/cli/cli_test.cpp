// The command line: exit statuses, validate's summary, sample's output.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

using versor::test::runVersor;

TEST_CASE("--version and --help exit 0") {
    const auto v = runVersor("--version");
    CHECK(v.status == 0);
    CHECK(v.out.find("versor 0.") == 0);
    const auto h = runVersor("--help");
    CHECK(h.status == 0);
    CHECK(h.out.find("validate") != std::string::npos);
    CHECK(h.out.find("sample") != std::string::npos);
    CHECK(h.out.find("render") != std::string::npos);
}

TEST_CASE("an unknown option is bad input, exit 2") {
    CHECK(runVersor("validate --no-such-option x.toml").status == 2);
}

TEST_CASE("validate: exit 0 and a summary for a good scene") {
    const auto r = runVersor(std::string("validate ") + VERSOR_SCENES_DIR + "/two-turns.toml");
    CHECK(r.status == 0);
    CHECK(r.out.find("73 frames") != std::string::npos);
    CHECK(r.out.find("720° about (0, 1, 0), 2 whole turns") != std::string::npos);
}

TEST_CASE("validate: says when the last frame is clamped to the last key, and counts one frame in the singular") {
    const auto dir = versor::test::scratchDirectory("validate-clamped");
    versor::test::writeFile(dir / "end.toml",
                            "[output]\nfps = 30\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                            "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 1.016, axis = [0, 1, 0], angle = 90 }]\n");
    const auto r = runVersor("validate " + (dir / "end.toml").string());
    CHECK(r.status == 0);
    CHECK(r.out.find("32 frames (0 to 31, t = 0 to 1.016 s; frame 31, due at 1.03333 s, is clamped to the end of the animation)") !=
          std::string::npos);
    versor::test::writeFile(dir / "still.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto one = runVersor("validate " + (dir / "still.toml").string());
    CHECK(one.status == 0);
    CHECK(one.out.find("1 frame (0, t = 0 s)") != std::string::npos);
    CHECK(one.out.find("1 frames") == std::string::npos);
}

TEST_CASE("--fps F: every command that takes a scene takes it, and it changes the frame rate, not the seconds") {
    for (const char* command : {"render", "sample", "check", "validate", "export", "plot", "sheet", "verify"}) {
        CAPTURE(command);
        CHECK(runVersor(std::string(command) + " --help").out.find("--fps") != std::string::npos);
    }
    const auto dir = versor::test::scratchDirectory("fps-option");
    versor::test::writeFile(dir / "two.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n"
                                              "keys = [{ time = 0, axis = [0, 1, 0], angle = 0 }, { time = 2, axis = [0, 1, 0], angle = 90 }]\n");
    const auto r = runVersor("validate " + (dir / "two.toml").string() + " --fps 60");
    CHECK(r.status == 0);
    CHECK(r.out.find("60 fps, 121 frames (0 to 120, t = 0 to 2 s)") != std::string::npos);  // 2 s · 60 + 1
    // Frame 45 at 60 fps is t = 0.75 s: 33.75° about y, w = cos(16.875°).
    const auto s = runVersor("sample " + (dir / "two.toml").string() + " --fps 60 --frames 45");
    CHECK(s.status == 0);
    CHECK(s.out.find("\"time\":0.75,") != std::string::npos);
    const auto zero = runVersor("validate " + (dir / "two.toml").string() + " --fps 0");
    CHECK(zero.status == 2);
    CHECK(zero.err.find("--fps expects frames a second above 0") != std::string::npos);
}

TEST_CASE("--animation and --camera on a TOML scene are bad input naming the option, not ignored") {
    const auto dir = versor::test::scratchDirectory("toml-asset-options");
    versor::test::writeFile(dir / "s.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto a = runVersor("validate " + (dir / "s.toml").string() + " --animation walk");
    CHECK(a.status == 2);
    CHECK(a.err.find("--animation applies to a glTF asset given as the scene") != std::string::npos);
    CHECK(a.out.empty());
    const auto c = runVersor("render " + (dir / "s.toml").string() + " --camera 0 -o " + (dir / "out").string());
    CHECK(c.status == 2);
    CHECK(c.err.find("--camera applies to a glTF asset given as the scene") != std::string::npos);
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
    CHECK(r.err.find("bad.toml:2:7: error: output.fps") != std::string::npos);
    CHECK(r.err.find("bad.toml:5:8: error: object[0].mesh") != std::string::npos);
    CHECK(r.err.find("2 errors") != std::string::npos);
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
        CHECK(line.find("\"wxyz\":[") != std::string::npos);
    }
    CHECK(count == 4);  // two frames, two objects
    CHECK(r.out.find("{\"frame\":60,\"time\":2,\"object\":\"cube\",\"wxyz\":[0.5,0.49999999999999983,0.5,-0.49999999999999994],") !=
          std::string::npos);
}

TEST_CASE("sample: CSV with a header") {
    const auto r = runVersor(std::string("sample ") + VERSOR_SCENES_DIR + "/turntable.toml --frames 0 --format csv");
    CHECK(r.status == 0);
    CHECK(r.out.find("frame,time,object,w,x,y,z,m00,m10,m20,m30,m01") == 0);
    CHECK(r.out.find("\n0,0,\"torus\",1,0,0,0,") != std::string::npos);
}

TEST_CASE("sample: a bad frame range is bad input") {
    const auto r = runVersor(std::string("sample ") + VERSOR_SCENES_DIR + "/turntable.toml --frames 9-2");
    CHECK(r.status == 2);
    CHECK(r.err.find("ends before it starts") != std::string::npos);
}
