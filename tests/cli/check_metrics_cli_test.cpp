// The check metrics on the command line: check's and diff's --help name each
// flag with its range and default, the flags accept the ends of their range
// and nothing past them, and validate lists what a scene's [check] sets.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "run_command.hpp"
#include "text_checks.hpp"
#include "versor/base/number_text.hpp"
#include "versor/scene/check_metrics.hpp"

using namespace versor;
using versor::test::runVersor;

TEST_CASE("check and diff --help give each metric's flag, range and default") {
    for (const char* command : {"check", "diff"}) {
        CAPTURE(command);
        const auto help = runVersor(std::string(command) + " --help");
        REQUIRE(help.status == 0);
        for (const auto& m : scene::kCheckMetrics) {
            CAPTURE(m.key);
            CHECK_CONTAINS(help.out, std::string(m.flag) + " FLOAT:NUMBER in " + m.rangeText());
            CHECK_CONTAINS(help.out, "default " + base::significant(m.defaultValue, 4) + ")");
        }
    }
    const auto check = runVersor("check --help");
    CHECK_CONTAINS(check.out, "--max-ignored FLOAT:NUMBER in 0 to 1");
    CHECK_CONTAINS(check.out, "default 0.5)");
    CHECK_NOT_CONTAINS(runVersor("diff --help").out, "--max-ignored");
}

TEST_CASE("a metric's flag takes either end of its range and refuses just past it") {
    const auto dir = versor::test::scratchDirectory("metric-flags");
    REQUIRE(runVersor("render --demo --frames 0 --size 32x24 -q -o " + dir.string()).status == 0);
    const std::string same = (dir / "frame_0000.png").string() + " " + (dir / "frame_0000.png").string();
    for (const auto& m : scene::kCheckMetrics) {
        CAPTURE(m.key);
        for (const double end : {m.low, m.high})
            CHECK(runVersor("diff " + same + " " + std::string(m.flag) + " " + base::significant(end, 17)).status == 0);
        const auto past = runVersor("diff " + same + " " + std::string(m.flag) + " " +
                                    base::significant(std::nextafter(m.high, 1e9), 17));
        CHECK(past.status == 2);
        CHECK(past.err.find(std::string(m.flag) + ": expected a number from " + m.rangeText()) == 0);
    }
}

TEST_CASE("validate lists the tolerances a scene's check table sets, by their keys, and its regions") {
    const auto dir = versor::test::scratchDirectory("validate-check");
    versor::test::writeFile(dir / "c.toml", "[check]\nfail_percent = 0.5\nmean_fail = 0.01\n[[check.region]]\nrect = [0, 0, 4, 4]\n"
                                            "ignore = true\n[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto r = runVersor("validate " + (dir / "c.toml").string());
    CHECK(r.status == 0);
    CHECK_CONTAINS(r.out, "  check: fail_percent = 0.5, mean_fail = 0.01 (others: versor's defaults), 1 region\n");
    versor::test::writeFile(dir / "plain.toml", "[[object]]\nname = \"o\"\nmesh = \"cube\"\n");
    const auto plain = runVersor("validate " + (dir / "plain.toml").string());
    CHECK(plain.status == 0);
    CHECK_NOT_CONTAINS(plain.out, "check:");
}

TEST_CASE("validate says which object a following camera rides with or looks at") {
    const auto dir = versor::test::scratchDirectory("validate-camera");
    const std::string objects = "[[object]]\nname = \"drone\"\nmesh = \"cube\"\n[[object]]\nname = \"pad\"\nmesh = \"cube\"\n";
    const struct {
        const char* camera;
        const char* line;
    } cases[] = {
        {"[camera]\nparent = \"drone\"\nposition = [0, 1, 5]\n", "  camera: follows: rides with drone\n"},
        {"[camera]\nparent = \"drone\"\nfollow = \"position\"\nposition = [0, 1, 5]\n", "  camera: follows: moves with drone\n"},
        {"[camera]\nposition = [0, 1, 5]\ntarget = \"pad\"\n", "  camera: follows: looks at pad\n"},
        {"[camera]\nparent = \"drone\"\nfollow = \"position\"\nposition = [0, 1, 5]\ntarget = \"pad\"\n",
         "  camera: follows: moves with drone, looks at pad\n"},
        {"[camera]\nposition = [0, 1, 5]\n", "  camera: given\n"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.camera);
        versor::test::writeFile(dir / "s.toml", std::string(c.camera) + objects);
        const auto r = runVersor("validate " + (dir / "s.toml").string());
        CHECK(r.status == 0);
        CHECK_CONTAINS(r.out, c.line);
    }
}
