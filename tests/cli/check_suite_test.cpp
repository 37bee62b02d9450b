// versor check over a suite of scenes: goldens under a root, scenes that
// fail to load, damaged goldens, sharding, obsolete goldens, quiet output
// and the summaries for CI.
#include <doctest/doctest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <string>
#include <vector>
#include <fstream>
#include <iterator>

#include "run_command.hpp"

using versor::test::bytesOf;
using versor::test::contains;
using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = VERSOR_SCENES_DIR;
const std::string kGoldenRoot = std::string(VERSOR_SCENES_DIR) + "/../tests/golden";




const std::string kBrokenScene = "[output]\nsize = [64, 48]\nframes = 4\n\n[[object]]\nmesh = \"no-such-mesh\"\n";
}  // namespace

TEST_CASE("check: several scenes, a folder or a glob in one run, with the goldens of each under the golden root") {
    const auto dir = scratchDirectory("check-suite");
    const std::string two = kScenes + "/demo.toml " + kScenes + "/hierarchy.toml";
    const auto made = runVersor("check " + two + " --golden-root " + (dir / "root").string() + " --update missing");
    CHECK(made.status == 0);
    CHECK(fs::exists(dir / "root" / "demo" / "frame_0000.png"));
    CHECK(fs::exists(dir / "root" / "hierarchy" / "frame_0000.png"));
    const auto again = runVersor("check " + two + " --golden-root " + (dir / "root").string());
    CHECK(again.status == 0);
    CHECK(contains(again.out, "demo frame 0: exact"));
    CHECK(contains(again.out, "hierarchy frame 60: exact"));
    CHECK(contains(again.out, "versor check: 8 of 8 frames pass, 2 of 2 scenes pass\n"));

    fs::create_directories(dir / "suite");
    fs::copy_file(kScenes + "/demo.toml", dir / "suite" / "demo.toml");
    fs::copy_file(kScenes + "/hierarchy.toml", dir / "suite" / "hierarchy.toml");
    const auto folder = runVersor("check " + (dir / "suite").string() + " --golden-root " + (dir / "root").string());
    CHECK(folder.status == 0);
    CHECK(contains(folder.out, "2 of 2 scenes pass"));
    const auto glob = runVersor("check '" + (dir / "suite").string() + "/*.toml' --golden-root " + (dir / "root").string());
    CHECK(glob.status == 0);
    CHECK(contains(glob.out, "2 of 2 scenes pass"));
    // The folder's scenes in sorted order.
    CHECK(folder.out.find("demo frame 0") < folder.out.find("hierarchy frame 0"));

    const auto golden = runVersor("check " + two + " --golden " + (dir / "root" / "demo").string());
    CHECK(golden.status == 2);
    CHECK(contains(golden.err, "--golden is the folder of one scene, and 2 were given"));
    const auto neither = runVersor("check " + two);
    CHECK(neither.status == 2);
    CHECK(contains(neither.err, "give either --golden DIR"));
    CHECK(runVersor("check " + (dir / "root").string() + " --golden-root " + (dir / "root").string()).status == 2);
}

TEST_CASE("check: a scene that fails to load among good ones is reported with file:line, the others are checked, exit 2") {
    const auto dir = scratchDirectory("check-suite-bad-scene");
    versor::test::writeFile(dir / "broken.toml", kBrokenScene);
    const auto r = runVersor("check " + kScenes + "/demo.toml " + (dir / "broken.toml").string() + " " + kScenes +
                             "/turntable.toml --golden-root " + kGoldenRoot + " --report " + (dir / "report").string());
    CHECK(r.status == 2);
    CHECK(contains(r.out, "demo frame 134: exact"));
    CHECK(contains(r.out, "turntable frame 119: exact"));
    CHECK(contains(r.out, "scene broken: NOT CHECKED: " + (dir / "broken.toml").string() + ":5:1: error: "));
    CHECK(contains(r.out, "8 of 8 frames pass, 2 of 3 scenes pass"));
    const std::string junit = bytesOf(dir / "report" / "junit.xml");
    CHECK(contains(junit, "<testsuite name=\"broken\" tests=\"1\" failures=\"0\" errors=\"1\">"));
    CHECK(contains(junit, "<testsuite name=\"turntable\" tests=\"4\" failures=\"0\">"));
    const std::string html = bytesOf(dir / "report" / "index.html");
    CHECK(contains(html, "not checked: " + (dir / "broken.toml").string() + ":5:1: error: "));
}

TEST_CASE("check: a truncated golden and one that is no image are bad input saying what they are, one of another size fails, the others pass") {
    const auto dir = scratchDirectory("check-suite-damaged");
    fs::copy(kGoldenRoot + "/demo", dir / "demo");
    const std::string truncated = bytesOf(dir / "demo" / "frame_0045.png").substr(0, 300);
    versor::test::writeFile(dir / "demo" / "frame_0045.png", truncated);
    versor::test::writeFile(dir / "demo" / "frame_0090.png", "not an image\n");
    fs::remove(dir / "demo" / "frame_0134.png");
    fs::copy_file(kGoldenRoot + "/hierarchy/frame_0000.png", dir / "demo" / "frame_0134.png");  // 480x360, not 640x480
    const auto r = runVersor("check " + kScenes + "/demo.toml --golden " + (dir / "demo").string() + " --report " +
                             (dir / "report").string());
    CHECK(r.status == 2);
    CHECK(contains(r.out, "frame 0: exact"));
    CHECK(contains(r.out, "frame 45: FAIL: the golden " + (dir / "demo" / "frame_0045.png").string() + " is not an image versor can read"));
    CHECK(contains(r.out, "frame 90: FAIL: the golden " + (dir / "demo" / "frame_0090.png").string() + " is a text file, not an image"));
    CHECK(contains(r.out, "frame 134: FAIL"));
    CHECK(contains(r.out, "480x360"));
    CHECK(contains(r.out, "versor check: 1 of 4 frames pass\n"));
}

TEST_CASE("check: -q prints only the failures and the final line") {
    const auto dir = scratchDirectory("check-suite-quiet");
    fs::create_directories(dir / "root");
    fs::copy(kGoldenRoot + "/demo", dir / "root" / "demo");
    fs::copy(kGoldenRoot + "/hierarchy", dir / "root" / "hierarchy");
    versor::test::writeFile(dir / "root" / "demo" / "frame_0045.png", "not an image\n");
    const auto r = runVersor("check " + kScenes + "/demo.toml " + kScenes + "/hierarchy.toml --golden-root " +
                             (dir / "root").string() + " -q");
    CHECK(r.status == 2);
    CHECK(r.out == "demo frame 45: FAIL: the golden " + (dir / "root" / "demo" / "frame_0045.png").string() +
                       " is a text file, not an image\nversor check: 7 of 8 frames pass, 1 of 2 scenes pass\n");
    const auto passing = runVersor("check " + kScenes + "/hierarchy.toml --golden-root " + kGoldenRoot + " --quiet");
    CHECK(passing.status == 0);
    CHECK(passing.out == "versor check: 4 of 4 frames pass, 1 of 1 scenes pass\n");
}

TEST_CASE("check in GitHub Actions appends a Markdown summary and annotates failing scenes, --summary writes it anywhere") {
    const auto dir = scratchDirectory("check-suite-github");
    fs::create_directories(dir / "root");
    fs::copy(kGoldenRoot + "/demo", dir / "root" / "demo");
    fs::copy(kGoldenRoot + "/hierarchy", dir / "root" / "hierarchy");
    versor::test::writeFile(dir / "root" / "demo" / "frame_0090.png", "not an image\n");
    versor::test::writeFile(dir / "broken.toml", kBrokenScene);
    versor::test::writeFile(dir / "step.md", "earlier step\n");
    const std::string args = "check " + kScenes + "/hierarchy.toml " + kScenes + "/demo.toml " + (dir / "broken.toml").string() +
                             " --golden-root " + (dir / "root").string();
    const auto r = runVersor(args, "GITHUB_ACTIONS=true GITHUB_STEP_SUMMARY=" + (dir / "step.md").string());
    CHECK(r.status == 2);
    CHECK(contains(r.out, "::error file=" + kScenes + "/demo.toml,line=1,title=versor check demo::1 of 4 frames fail; worst, frame 90"));
    CHECK(contains(r.out, "::error file=" + (dir / "broken.toml").string() + ",line=5,title=versor check broken::not checked"));
    CHECK_FALSE(contains(r.out, "file=" + kScenes + "/hierarchy.toml"));
    const std::string step = bytesOf(dir / "step.md");
    CHECK(step.rfind("earlier step\n## versor check: FAIL\n", 0) == 0);
    CHECK(contains(step, "| scene | frames checked | failing | worst max error | worst mean error | most ignored | why it fails |"));
    // Failures first: the scene that did not load, the failing one, then the passing one.
    CHECK(step.find("| ❌ broken |") < step.find("| ❌ demo | 4 | 1 |"));
    CHECK(step.find("| ❌ demo | 4 | 1 |") < step.find("| hierarchy | 4 | 0 |"));
    CHECK(contains(step, "frame 90: FAIL: the golden"));

    // Outside GitHub Actions: no annotations, nothing appended; --summary writes the same Markdown.
    const auto plain = runVersor(args + " --summary " + (dir / "summary.md").string(), "GITHUB_ACTIONS= GITHUB_STEP_SUMMARY=" + (dir / "step.md").string());
    CHECK(plain.status == 2);
    CHECK_FALSE(contains(plain.out, "::error"));
    CHECK(bytesOf(dir / "step.md") == step);
    CHECK(bytesOf(dir / "summary.md") == step.substr(std::string("earlier step\n").size()));
}

TEST_CASE("check --shard K/N checks contiguous chunks of the scenes, and shards that do not exist are bad input") {
    // The example scenes in the order check takes them (sorted by name);
    // shard k of N holds a contiguous chunk, the first n % N chunks one
    // scene larger than the rest.
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(kScenes))
        if (entry.path().extension() == ".toml") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    REQUIRE(names.size() >= 5);
    const auto shard = [](const std::string& s) {
        return runVersor("check " + kScenes + " --golden-root " + kGoldenRoot + " --shard " + s);
    };
    for (const std::size_t count : {std::size_t(2), std::size_t(5)}) {
        std::size_t first = 0;
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t size = names.size() / count + (k < names.size() % count ? 1 : 0);
            const std::string which = std::to_string(k) + "/" + std::to_string(count);
            CAPTURE(which);
            const auto r = shard(which);
            CHECK(r.status == 0);
            CHECK(contains(r.out, "shard " + which + ": " + std::to_string(size) + (size == 1 ? " scene\n" : " scenes\n")));
            for (std::size_t i = 0; i < names.size(); ++i) {
                CAPTURE(names[i]);
                // "NAME frame 0:" starts a line of the scene's first frame.
                const bool held = contains(r.out, "\n" + names[i] + " frame 0:") || r.out.rfind(names[i] + " frame 0:", 0) == 0;
                CHECK(held == (i >= first && i < first + size));
            }
            first += size;
        }
        CHECK(first == names.size());
    }
    for (const char* bad : {"4/4", "1/0", "x", "1", "-1/2", "1/2/3"}) {
        CAPTURE(bad);
        const auto r = shard(bad);
        CHECK(r.status == 2);
        CHECK(contains(r.err, "--shard"));
    }
}

TEST_CASE("check fails on obsolete goldens, --update all or obsolete removes them, --update missing or changed never does") {
    const auto dir = scratchDirectory("check-suite-obsolete");
    fs::copy(kGoldenRoot + "/hierarchy", dir / "hierarchy");
    fs::copy_file(dir / "hierarchy" / "frame_0000.png", dir / "hierarchy" / "frame_9999.png");  // past the scene's last frame
    fs::copy_file(dir / "hierarchy" / "frame_0000.png", dir / "hierarchy" / "old-name.png");
    versor::test::writeFile(dir / "hierarchy" / "README", "not a golden\n");
    const std::string args = "check " + kScenes + "/hierarchy.toml --golden " + (dir / "hierarchy").string();
    const auto listed = runVersor(args + " --report " + (dir / "report").string());
    CHECK(listed.status == 1);
    CHECK(contains(listed.out, "FAIL: obsolete golden (no frame the scene compares uses it; --update obsolete removes it, "
                               "--allow-obsolete lets it be): " + (dir / "hierarchy" / "frame_9999.png").string()));
    CHECK(contains(listed.out, (dir / "hierarchy" / "old-name.png").string()));
    CHECK_FALSE(contains(listed.out, "README"));
    CHECK(contains(bytesOf(dir / "report" / "index.html"), "Obsolete goldens"));
    for (const char* mode : {"missing", "changed"}) {
        CAPTURE(mode);
        CHECK(runVersor(args + " --update " + mode).status == 1);
        CHECK(fs::exists(dir / "hierarchy" / "frame_9999.png"));
        CHECK(fs::exists(dir / "hierarchy" / "old-name.png"));
    }
    const auto all = runVersor(args + " --update all");
    CHECK(all.status == 0);
    CHECK(contains(all.out, "removed obsolete golden " + (dir / "hierarchy" / "frame_9999.png").string()));
    CHECK_FALSE(fs::exists(dir / "hierarchy" / "frame_9999.png"));
    CHECK_FALSE(fs::exists(dir / "hierarchy" / "old-name.png"));
    CHECK(fs::exists(dir / "hierarchy" / "README"));
    CHECK(fs::exists(dir / "hierarchy" / "frame_0060.png"));
    CHECK_FALSE(contains(runVersor(args).out, "obsolete"));
}

TEST_CASE("check: pixels in the scene's check.ignore rectangles are not compared") {
    const auto dir = scratchDirectory("check-suite-ignore");
    fs::create_directories(dir / "golden");
    fs::copy_file(kGoldenRoot + "/hierarchy/frame_0000.png", dir / "golden" / "frame_0000.png");
    {
        // A white box over the golden at x 10..39, y 20..49, as if a clock had changed.
        OIIO::ImageBuf golden((dir / "golden" / "frame_0000.png").string());
        REQUIRE(golden.read(0, 0, true));
        const float white[4] = {1, 1, 1, 1};
        REQUIRE(OIIO::ImageBufAlgo::fill(golden, white, OIIO::ROI(10, 40, 20, 50)));
        REQUIRE(golden.write((dir / "golden" / "boxed.png").string()));
        fs::rename(dir / "golden" / "boxed.png", dir / "golden" / "frame_0000.png");
    }
    // The hierarchy scene without its own [check] table, comparing frame 0 alone.
    std::string hierarchy = bytesOf(kScenes + "/hierarchy.toml");
    hierarchy = hierarchy.substr(0, hierarchy.find("\n[check]\n"));
    const std::string scene = hierarchy.substr(0, hierarchy.rfind('\n')) + "\n\n[check]\nframes = \"0\"\n";
    versor::test::writeFile(dir / "plain.toml", scene);
    versor::test::writeFile(dir / "masked.toml", scene + "ignore = [[10, 20, 30, 30]]\n");
    versor::test::writeFile(dir / "too-small.toml", scene + "ignore = [[10, 20, 30, 29]]\n");
    const auto check = [&](const std::string& name, const std::string& more = "") {
        return runVersor("check " + (dir / name).string() + " --golden " + (dir / "golden").string() + more);
    };
    // The boxed golden is accepted (recorded) as the masked scene sees it.
    REQUIRE(check("masked.toml", " --update missing").status == 0);
    const auto plain = check("plain.toml");
    CHECK(plain.status == 1);
    CHECK(contains(plain.out, "frame 0: FAIL"));
    const auto masked = check("masked.toml");
    CHECK(masked.status == 0);
    // The box's pixels differ, ignored: a pass that says so, never "exact".
    CHECK(contains(masked.out, "frame 0: pass: "));
    CHECK(contains(masked.out, "900 px (0.521%) ignored, of which"));
    CHECK(check("too-small.toml").status == 1);  // one row of the box left in view
    // The same box as a region with tolerances loose enough for it; as a
    // mask image; and a mask of another size, which is bad input at its line.
    versor::test::writeFile(dir / "region.toml", scene + "[[check.region]]\nrect = [10, 20, 30, 30]\nfail_percent = 100\n"
                                                         "hard_fail = 1\nmean_fail = 1\n");
    const auto region = check("region.toml");
    CHECK(region.status == 0);
    CHECK(contains(region.out, "frame 0: pass"));
    versor::test::writeFile(dir / "strict-region.toml", scene + "[[check.region]]\nrect = [10, 20, 30, 30]\nfail_percent = 100\n");
    const auto strict = check("strict-region.toml");
    CHECK(strict.status == 1);
    CHECK(contains(strict.out, "in check.region[0] (" + (dir / "strict-region.toml").string()));
    const OIIO::ImageSpec spec = OIIO::ImageBuf((dir / "golden" / "frame_0000.png").string()).spec();
    const auto writeMask = [&](const fs::path& path, int width) {
        OIIO::ImageBuf mask(OIIO::ImageSpec(width, spec.height, 1, OIIO::TypeDesc::UINT8));
        const float white[1] = {1};
        REQUIRE(OIIO::ImageBufAlgo::fill(mask, white, OIIO::ROI(10, 40, 20, 50)));
        REQUIRE(mask.write(path.string()));
    };
    writeMask(dir / "box.png", spec.width);
    writeMask(dir / "narrow.png", spec.width / 2);
    versor::test::writeFile(dir / "mask.toml", scene + "ignore_mask = \"box.png\"\n");
    const auto mask = check("mask.toml");
    CHECK(mask.status == 0);
    CHECK(contains(mask.out, "frame 0: pass: "));
    const std::string narrowScene = scene + "ignore_mask = \"narrow.png\"\n";
    versor::test::writeFile(dir / "narrow.toml", narrowScene);
    const auto narrow = check("narrow.toml");
    CHECK(narrow.status == 2);
    const auto line = std::count(narrowScene.begin(), narrowScene.end(), '\n');
    CHECK(contains(narrow.err, (dir / "narrow.toml").string() + ":" + std::to_string(line) +
                                   ":15: error: check.ignore_mask: the mask image is " + std::to_string(spec.width / 2) + "x"));
    // A failing frame has its difference image in the report.
    const auto report = runVersor("check " + (dir / "plain.toml").string() + " --golden " + (dir / "golden").string() +
                                  " --report " + (dir / "report").string());
    CHECK(report.status == 1);
    CHECK(fs::exists(dir / "report" / "diff" / "frame_0000.png"));

    versor::test::writeFile(dir / "bad.toml", scene + "ignore = [[10, 20, 30]]\n");
    const auto bad = check("bad.toml");
    CHECK(bad.status == 2);
    CHECK(contains(bad.err, "check.ignore[0]: expected an array of 4 numbers"));
}

TEST_CASE("check: a suite's report holds this run's scenes only, not an earlier run's") {
    const auto dir = scratchDirectory("check-suite-report-again");
    const std::string two = kScenes + "/demo.toml " + kScenes + "/hierarchy.toml";
    const std::string report = " --report " + (dir / "report").string();
    REQUIRE(runVersor("check " + two + " --golden-root " + kGoldenRoot + report).status == 0);
    CHECK(fs::exists(dir / "report" / "scenes" / "demo" / "actual"));
    CHECK(fs::exists(dir / "report" / "scenes" / "hierarchy" / "actual"));
    REQUIRE(runVersor("check " + kScenes + "/demo.toml --golden-root " + kGoldenRoot + report).status == 0);
    CHECK(fs::exists(dir / "report" / "scenes" / "demo" / "actual"));
    CHECK_FALSE(fs::exists(dir / "report" / "scenes" / "hierarchy"));
}
