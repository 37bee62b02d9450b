// The command line: exit statuses, validate's summary, sample's output.
#include <doctest/doctest.h>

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
