// report.json, the record of a check: what check writes reads back as the
// same (every figure to the last bit, infinities and NaN too), and a record
// that is not one, or that points out of the report folder, is refused at its
// line and column.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "versor/regression/report_record.hpp"

using namespace versor::regression;

namespace {
ReportRecord sample() {
    ReportRecord r;
    r.versor = "versor 9.8.7";
    r.goldenRoot = "tests/golden";
    r.shard = "1/3";
    r.suiteSize = 7;
    r.allowRead = {"assets", "a dir with \"quotes\""};
    r.fps = 7.5;
    r.framesOption = "0-9:3";
    SceneRecord s;
    s.order = 4;
    s.check.name = "spin \xc3\xa9";
    s.check.file = "scenes/spin.toml";
    s.check.line = 3;
    s.check.acceptCommand = "versor accept out --scene 'spin \xc3\xa9'";
    s.check.sheetPath = "out/scenes/spin/sheet.png";
    s.check.tolerances.fail = 0.1;
    s.check.tolerances.meanFail = 1e-300;
    s.check.tolerances.ssimFail = 0.999;
    s.check.tolerances.antialiasing = versor::scene::AntialiasingMode::Tolerate;
    s.check.tolerances.metric = versor::scene::CompareMetric::Ssim;
    s.goldenFolder = "tests/golden/spin";
    s.sceneHash = "0123456789abcdef0123456789abcdef";
    s.stamp = "versor-stamp/1 scene=...";
    s.obsoleteNames = {"frame_0099.png"};
    s.check.outcome.sequenceLength = 120;
    s.check.outcome.environment = {"versor 9.8.7", "llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6", "egl-surfaceless"};
    s.check.outcome.obsolete = {"tests/golden/spin/frame_0099.png"};
    s.check.outcome.recordProblems = {"line one\nline two\ttab"};
    FrameCheck f;
    f.frame = 3;
    f.fileName = "frame_0003.png";
    f.goldenPath = "tests/golden/spin/frame_0003.png";
    f.actualPath = "out/scenes/spin/actual/frame_0003.png";
    f.diffPath = "out/scenes/spin/diff/frame_0003.png";
    f.comparison.verdict = Verdict::Fail;
    f.comparison.message = "137 pixels differ";
    f.comparison.width = 40;
    f.comparison.height = 30;
    f.comparison.channels = 4;
    f.comparison.maxError = 0.1 + 0.2;  // 0.30000000000000004: not its shortest neighbour
    f.comparison.meanError = std::numeric_limits<double>::denorm_min();
    f.comparison.maxX = 39;
    f.comparison.maxY = 29;
    f.comparison.maxChannel = 3;
    f.comparison.differing = 137;
    f.comparison.differingPercent = 100.0 * 137 / 1200;
    f.comparison.compared = 1200;
    f.comparison.antialiased = 21;
    f.comparison.ssim = 0.9987654321;
    f.comparison.ssimWorst = 0.25;
    f.comparison.ssimWorstX = 12;
    f.comparison.ssimWorstY = 7;
    f.seconds = 0.125;
    s.check.outcome.frames.push_back(f);
    FrameCheck nan = f;
    nan.frame = 4;
    nan.fileName = "frame_0004.png";
    nan.actualPath = "";
    nan.diffPath = "";
    nan.goldenMissing = true;
    nan.updated = true;
    nan.comparison.maxError = std::numeric_limits<double>::infinity();
    nan.comparison.meanError = std::numeric_limits<double>::quiet_NaN();
    nan.comparison.ssim.reset();
    s.check.outcome.frames.push_back(nan);
    s.frames = {{"fedcba9876543210fedcba9876543210", "00000000000000000000000000000001"}, {}};
    r.scenes.push_back(s);
    SceneCheck orphanCheck;
    orphanCheck.name = "gone";
    orphanCheck.file = "tests/golden/gone";
    orphanCheck.orphanFolder = true;
    SceneRecord orphan;
    orphan.check = orphanCheck;
    orphan.order = 7;
    r.scenes.push_back(orphan);
    return r;
}

std::string errorOf(const std::string& text) {
    const auto r = parseReportRecord(text, "out/report.json", "out");
    REQUIRE_FALSE(r);
    CHECK(r.error().isBadInput());
    return r.error().message;
}

bool sameBits(double a, double b) { return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b)); }
}  // namespace

TEST_CASE("report record: what is written reads back as the same, to the last bit of every figure") {
    const ReportRecord r = sample();
    const std::string text = reportRecordJson(r, "out");
    const auto back = parseReportRecord(text, "out/report.json", "out");
    REQUIRE_MESSAGE(back, back.error().message);
    CHECK(back->versor == r.versor);
    CHECK(back->goldenRoot == r.goldenRoot);
    CHECK(back->golden.empty());
    CHECK(back->shard == "1/3");
    CHECK(back->suiteSize == 7);
    CHECK(back->allowRead == r.allowRead);
    REQUIRE(back->fps);
    CHECK(*back->fps == 7.5);
    CHECK(back->framesOption == "0-9:3");
    REQUIRE(back->scenes.size() == 2);
    const SceneRecord& s = back->scenes[0];
    const SceneRecord& want = r.scenes[0];
    CHECK(s.order == 4);
    CHECK(s.check.name == want.check.name);
    CHECK(s.check.line == 3);
    CHECK(s.check.acceptCommand == want.check.acceptCommand);
    CHECK(s.check.sheetPath == want.check.sheetPath);  // relative in the file, joined to "out" again
    CHECK(text.find("\"sheet\": \"scenes/spin/sheet.png\"") != std::string::npos);
    CHECK(s.check.tolerances.fail == 0.1);
    CHECK(s.check.tolerances.meanFail == 1e-300);
    CHECK(s.check.tolerances.hardFail == want.check.tolerances.hardFail);
    CHECK(s.check.tolerances.ssimFail == 0.999);
    CHECK(s.check.tolerances.antialiasing == versor::scene::AntialiasingMode::Tolerate);
    CHECK(s.check.tolerances.metric == versor::scene::CompareMetric::Ssim);
    CHECK(s.goldenFolder == want.goldenFolder);
    CHECK(s.sceneHash == want.sceneHash);
    CHECK(s.stamp == want.stamp);
    CHECK(s.obsoleteNames == want.obsoleteNames);
    CHECK(s.check.outcome.environment == want.check.outcome.environment);
    CHECK(s.check.outcome.environment.glBackend == want.check.outcome.environment.glBackend);  // not part of ==
    CHECK(s.check.outcome.recordProblems == want.check.outcome.recordProblems);
    CHECK(s.check.outcome.sequenceLength == 120);
    REQUIRE(s.check.outcome.frames.size() == 2);
    for (std::size_t i = 0; i < 2; ++i) {
        const FrameCheck& f = s.check.outcome.frames[i];
        const FrameCheck& w = want.check.outcome.frames[i];
        CAPTURE(i);
        CHECK(f.frame == w.frame);
        CHECK(f.fileName == w.fileName);
        CHECK(f.goldenPath == w.goldenPath);
        CHECK(f.actualPath == w.actualPath);
        CHECK(f.diffPath == w.diffPath);
        CHECK(f.goldenMissing == w.goldenMissing);
        CHECK(f.updated == w.updated);
        CHECK(f.comparison.verdict == w.comparison.verdict);
        CHECK(f.comparison.message == w.comparison.message);
        CHECK(sameBits(f.comparison.maxError, w.comparison.maxError));
        CHECK(sameBits(f.comparison.meanError, w.comparison.meanError));
        CHECK(sameBits(f.comparison.differingPercent, w.comparison.differingPercent));
        CHECK(f.comparison.differing == w.comparison.differing);
        CHECK(f.comparison.compared == w.comparison.compared);
        CHECK(f.comparison.maxX == w.comparison.maxX);
        CHECK(f.comparison.maxChannel == w.comparison.maxChannel);
        CHECK(f.comparison.antialiased == w.comparison.antialiased);
        CHECK(f.comparison.ssim == w.comparison.ssim);
        CHECK(f.comparison.ssimWorst == w.comparison.ssimWorst);
        CHECK(f.comparison.ssimWorstX == w.comparison.ssimWorstX);
        CHECK(f.comparison.ssimWorstY == w.comparison.ssimWorstY);
        CHECK(f.seconds == w.seconds);
        CHECK(s.frames[i].goldenHash == want.frames[i].goldenHash);
        CHECK(s.frames[i].actualHash == want.frames[i].actualHash);
    }
    CHECK(back->scenes[1].check.orphanFolder);
    CHECK(back->scenes[1].order == 7);
    // Written again, the same text.
    CHECK(reportRecordJson(*back, "out") == text);
}

TEST_CASE("report record: a record that is not one is refused at its line and column, saying what was expected") {
    const std::string head = "{\"format\": \"versor-report/1\",\n";
    const struct {
        std::string text, expected;
    } cases[] = {
        {"", "out/report.json:1:1: expected JSON text"},
        {"[1, 2]", "out/report.json:1:1: expected the record, an object"},
        {"{\"versor\": \"versor 1\"}", "out/report.json:1:1: expected a \"format\" field"},
        {"{\"format\": \"versor-report/2\"}", "out/report.json:1:12: expected format \"versor-report/1\""},
        {head + " \"suite_size\": -3}", "out/report.json:2:16: expected suite_size, a whole number from 0"},
        {head + " \"colour\": 1}", "out/report.json:2:12: unknown field \"colour\" in the record"},
        {head + " \"shard\": \"\", \"shard\": \"\"}", "out/report.json:2:24: \"shard\" appears twice"},
        {head + " \"scenes\": [{\"name\": \"..\"}]}", "out/report.json:2:22: expected name, a scene's name"},
        {head + " \"scenes\": [{\"name\": \"a/b\"}]}", "expected name, a scene's name"},
        {head + " \"scenes\": [{\"file\": \"x\"}]}", "out/report.json:2:13: expected a scene with a \"name\""},
        {head + " \"scenes\": [{\"name\": \"a\", \"frames\": [{\"frame\": 1, \"file_name\": \"../x.png\"}]}]}",
         "expected file_name, a file name"},
        {head + " \"scenes\": [{\"name\": \"a\", \"frames\": [{\"frame\": 1, \"file_name\": \"x.png\", \"actual\": \"../../etc/passwd\"}]}]}",
         "expected actual, a path inside the report folder"},
        {head + " \"scenes\": [{\"name\": \"a\", \"frames\": [{\"frame\": 1, \"file_name\": \"x.png\", \"actual\": \"/etc/passwd\"}]}]}",
         "expected actual, a path inside the report folder"},
        {head + " \"scenes\": [{\"name\": \"a\", \"sheet\": \"scenes/../../x\"}]}", "expected sheet, a path inside the report folder"},
        {head + " \"scenes\": [{\"name\": \"a\", \"scene_hash\": \"beef\"}]}", "expected scene_hash, 32 hex digits"},
        {head + " \"scenes\": [{\"name\": \"a\", \"frames\": [{\"frame\": 1, \"file_name\": \"x.png\", \"comparison\": {\"verdict\": \"meh\"}}]}]}",
         "expected verdict, one of exact, pass, fail, mismatch, unreadable"},
        {head + " \"scenes\": [{\"name\": \"a\", \"tolerances\": {\"fail\": \"high\"}}]}", "expected fail, a number"},
        {head + " \"fps\": true}", "out/report.json:2:9: expected fps, a number"},
        {head + " \"golden\": \"g\"} {}", "out/report.json:2:17: expected the end of the record"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        CHECK(errorOf(c.text).find(c.expected) != std::string::npos);
    }
}

TEST_CASE("report record: a plain name is one name inside a folder") {
    CHECK(isPlainName("frame_0001.png"));
    CHECK(isPlainName("a b"));
    CHECK(isPlainName("..."));
    CHECK_FALSE(isPlainName(""));
    CHECK_FALSE(isPlainName("."));
    CHECK_FALSE(isPlainName(".."));
    CHECK_FALSE(isPlainName("a/b"));
    CHECK_FALSE(isPlainName(std::string("a\0b", 3)));
}
