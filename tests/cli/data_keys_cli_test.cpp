// Attitude logs through the command line: validate's compact summary and
// sample at the log's own times.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "run_command.hpp"
#include "text_checks.hpp"

namespace fs = std::filesystem;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;

namespace {
// A quarter turn about Y a second, at 10 Hz for 100 s, every other sample negated.
fs::path writeLogScene(const fs::path& dir) {
    std::string csv = "time,w,x,y,z\n";
    char line[160];
    for (int i = 0; i <= 1000; ++i) {
        const double t = i / 10.0, half = t * M_PI / 4, sign = i % 2 ? -1 : 1;
        std::snprintf(line, sizeof line, "%.17g,%.17g,0,%.17g,0\n", t, sign * std::cos(half), sign * std::sin(half));
        csv += line;
    }
    writeFile(dir / "imu.csv", csv);
    writeFile(dir / "log.toml", "[output]\nfps = 10\n[[object]]\nname = \"imu\"\nmesh = \"arrow\"\n"
                                "keys = { file = \"imu.csv\", time = \"time\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }\n"
                                "[[object]]\nname = \"rig\"\n");
    return dir / "log.toml";
}
}  // namespace

TEST_CASE("validate summarizes a long log in a few lines, and --verbose lists every segment") {
    const auto dir = scratchDirectory("data-keys-validate");
    const fs::path scene = writeLogScene(dir);
    const auto r = runVersor("validate " + scene.string());
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "1001 samples from imu.csv, 0 s to 100 s, linear, loop hold");
    CHECK_CONTAINS(r.out, "largest step 9°");
    CHECK_CONTAINS(r.out, "fastest 90°/s");
    CHECK_CONTAINS(r.out, "500 hemisphere flips corrected");
    CHECK_CONTAINS(r.out, "object \"rig\": group (no mesh)");
    CHECK(std::count(r.out.begin(), r.out.end(), '\n') < 12);
    const auto verbose = runVersor("validate --verbose " + scene.string());
    CHECK(verbose.status == 0);
    CHECK(std::count(verbose.out.begin(), verbose.out.end(), '\n') > 1000);
    CHECK_CONTAINS(verbose.out, "segment 999: ");
    // Written keys: the first and last three segments and the count between.
    std::string keys = "[[object]]\nname = \"k\"\nmesh = \"cube\"\n";
    for (int i = 0; i < 50; ++i)
        keys += "[[object.keys]]\ntime = " + std::to_string(i) + "\naxis = [0, 0, 1]\nangle = " + std::to_string(i * 10) + "\n";
    writeFile(dir / "keys.toml", keys);
    const auto written = runVersor("validate " + (dir / "keys.toml").string());
    CHECK_CONTAINS(written.out, "segment 2: ");
    CHECK_NOT_CONTAINS(written.out, "segment 3: ");
    CHECK_CONTAINS(written.out, "... 43 more segments (--verbose lists them) ...");
    CHECK_CONTAINS(written.out, "segment 48: ");
    CHECK_CONTAINS(written.out, "largest step 10° (segment ");
    CHECK_CONTAINS(written.out, "fastest 10°/s (segment ");
}

TEST_CASE("sample at the log's own times gives the log's rotations, normalized and sign-corrected") {
    const auto dir = scratchDirectory("data-keys-sample");
    const fs::path scene = writeLogScene(dir);
    const auto r = runVersor("sample " + scene.string() + " --format csv --frames 0-1000");
    REQUIRE(r.status == 0);
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);  // the header
    int checked = 0;
    while (std::getline(lines, line)) {
        int frame = 0;
        double time = 0, w = 0, x = 0, y = 0, z = 0;
        char object[16] = {};
        if (std::sscanf(line.c_str(), "%d,%lf,%15[^,],%lf,%lf,%lf,%lf", &frame, &time, object, &w, &x, &y, &z) != 7) continue;
        if (std::string(object) != "\"imu\"") continue;
        const double half = frame / 10.0 * M_PI / 4;
        // On the hemisphere of the first sample, which is +1.
        CHECK(std::abs(w - std::cos(half)) < 1e-12);
        CHECK(std::abs(y - std::sin(half)) < 1e-12);
        CHECK(x == 0);
        CHECK(z == 0);
        ++checked;
    }
    CHECK(checked == 1001);
}

TEST_CASE("validate summarizes a path from a log: its extent, largest step and fastest speed") {
    const auto dir = scratchDirectory("data-keys-path");
    // Along x at 1 unit a second for 2 s, then 3 units up y in the next 0.5 s (6 a second), in millimetres.
    writeFile(dir / "path.csv", "t,w,x,y,z,px,py,pz\n0,1,0,0,0,0,0,0\n1,1,0,0,0,1000,0,0\n2,1,0,0,0,2000,0,0\n2.5,1,0,0,0,2000,3000,0\n");
    writeFile(dir / "s.toml", "[[object]]\nname = \"uav\"\nmesh = \"arrow\"\n"
                              "keys = { file = \"path.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"], "
                              "position = [\"px\", \"py\", \"pz\"], position_scale = 0.001, position_interp = \"cubic\" }\n");
    const auto r = runVersor("validate " + (dir / "s.toml").string());
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "4 samples from path.csv, 0 s to 2.5 s, linear, loop hold");
    CHECK_CONTAINS(r.out, "path: cubic, extent 2 x 3 x 0, largest step 3 (segment 2), fastest 6 a second (segment 2)");
}

TEST_CASE("validate summarizes a path on keys beside the keys, not as a glTF channel") {
    const auto dir = scratchDirectory("keys-path-validate");
    writeFile(dir / "s.toml", "[[object]]\nname = \"b\"\nmesh = \"cube\"\n"
                              "[[object.keys]]\ntime = 0\naxis = [0, 1, 0]\nangle = 0\nposition = [0, 0, 0]\n"
                              "[[object.keys]]\ntime = 2\naxis = [0, 1, 0]\nangle = 90\nposition = [0, 4, 3]\n");
    const auto r = runVersor("validate " + (dir / "s.toml").string());
    INFO(r.err);
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "2 keys, loop hold");
    CHECK_CONTAINS(r.out, "path: linear, extent 0 x 4 x 3, largest step 5 (segment 0), fastest 2.5 a second (segment 0)");
    CHECK(r.out.find("glTF channels") == std::string::npos);
}
