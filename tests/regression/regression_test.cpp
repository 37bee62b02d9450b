// Comparing images and checking goldens: every tolerance can fail, exact
// matches are exact, and the reports say what moved.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "result_checks.hpp"
#include "cube_check.hpp"
#include "render_test_support.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/image_compare.hpp"
#include "versor/regression/report.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/number_text.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor;
using namespace versor::regression;
namespace fs = std::filesystem;

namespace {
using versor::test::scratchDirectory;

/// A 64x64 RGB image of grey 0.5, changed by `edit`, written as 8-bit PNG.
template <class Edit>
std::string writeImage(const fs::path& path, Edit edit, int width = 64, int channels = 3) {
    OIIO::ImageBuf image(OIIO::ImageSpec(width, 64, channels, OIIO::TypeDesc::FLOAT));
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1.0f};
    OIIO::ImageBufAlgo::fill(image, grey);
    edit(image);
    REQUIRE(image.write(path.string(), OIIO::TypeDesc::UINT8));
    return path.string();
}
void nothing(OIIO::ImageBuf&) {}

/// Adds `delta` to every channel of the first `count` pixels (row by row).
auto shiftPixels(int count, float delta) {
    return [=](OIIO::ImageBuf& image) {
        for (int i = 0; i < count; ++i) {
            const int x = i % 64, y = i / 64;
            float p[3];
            image.getpixel(x, y, p, 3);
            for (float& v : p) v += delta;
            image.setpixel(x, y, p, 3);
        }
    };
}

image::ImageFile readPixels(const std::string& path) {
    std::string error;
    auto image = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    REQUIRE_MESSAGE(image, test::messageOf(image));
    return std::move(*image);
}

scene::CheckSettings ignoring(std::vector<scene::PixelRect> rects) {
    scene::CheckSettings s;
    s.ignore = std::move(rects);
    return s;
}

Comparison compareWith(const image::ImageFile& a, const image::ImageFile& b, const scene::CheckSettings& s,
                       std::int64_t frame = 0, const MaskImages& masks = {}) {
    return compareImages(a, b, partitionFor(s, {}, frame, a.width, a.height, masks));
}

scene::CheckSource sourceAt(std::uint32_t line, std::uint32_t column, std::string path) {
    scene::CheckSource source;
    source.where.file = "scene.toml";
    source.where.line = line;
    source.where.column = column;
    source.path = std::move(path);
    return source;
}

scene::CheckRegion region(std::optional<scene::PixelRect> rect, double failPercent) {
    scene::CheckRegion r;
    r.source = sourceAt(12, 1, "check.region[0]");
    r.rect = rect;
    r.failPercent = failPercent;
    r.meanFail = 0.05;  // 8 pixels off by 0.1 in a row of 64: a mean of 0.0125
    return r;
}

/// Pixels (x, 0) for x below `count` moved by `delta`: a horizontal run in the top row.
auto shiftRow(int count, float delta) { return shiftPixels(count, delta); }

std::string text(const fs::path& p) {
    std::ifstream in(p);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("identical pixels are an exact match, found by hash first") {
    const fs::path dir = scratchDirectory("compare-exact");
    const auto a = writeImage(dir / "a.png", nothing), b = writeImage(dir / "b.png", nothing);
    const Comparison c = compareFiles(a, b, {});
    CHECK(c.verdict == Verdict::Exact);
    CHECK(describe(c, {}) == "exact");
}

TEST_CASE("each tolerance can fail on its own") {
    const fs::path dir = scratchDirectory("compare-tolerances");
    const auto base = writeImage(dir / "base.png", nothing);
    const Tolerances defaults;

    // 1% of pixels off by 0.05: above `fail`, so they count as different and exceed
    // `fail_percent`; max and mean stay within their limits.
    const auto some = writeImage(dir / "some.png", shiftPixels(41, 0.05f));
    const Comparison percent = compareFiles(base, some, defaults);
    CHECK(percent.verdict == Verdict::Fail);
    CHECK(percent.differing == 41);
    CHECK_CONTAINS(percent.message, "of pixels differ by more than");
    CHECK_NOT_CONTAINS(percent.message, "hard limit");
    CHECK_NOT_CONTAINS(percent.message, "mean error");
    // A looser `fail` stops counting them: the same pair passes.
    Tolerances looseFail = defaults;
    looseFail.fail = 0.06;
    CHECK(compareFiles(base, some, looseFail).verdict == Verdict::Pass);
    // A looser `fail_percent` lets them through as well.
    Tolerances loosePercent = defaults;
    loosePercent.failPercent = 2;
    CHECK(compareFiles(base, some, loosePercent).verdict == Verdict::Pass);

    // One pixel off by 0.5: a tiny share and mean, but above `hard_fail`.
    const auto one = writeImage(dir / "one.png", shiftPixels(1, 0.5f));
    const Comparison hard = compareFiles(base, one, defaults);
    CHECK(hard.verdict == Verdict::Fail);
    CHECK_CONTAINS(hard.message, "above the hard limit 0.25");
    CHECK_NOT_CONTAINS(hard.message, "of pixels differ");
    CHECK(hard.maxX == 0);
    CHECK(hard.maxY == 0);

    // Every pixel off by 0.01: below `fail`, so none differ, but the mean is above `mean_fail`.
    const auto all = writeImage(dir / "all.png", shiftPixels(64 * 64, 0.01f));
    const Comparison mean = compareFiles(base, all, defaults);
    CHECK(mean.verdict == Verdict::Fail);
    CHECK(mean.differing == 0);
    CHECK(mean.message == "the mean error " + std::string(mean.message.substr(15, mean.message.find(' ', 15) - 15)) +
                              " is above 0.001");
    Tolerances looseMean = defaults;
    looseMean.meanFail = 0.02;
    CHECK(compareFiles(base, all, looseMean).verdict == Verdict::Pass);
}

TEST_CASE("a figure a hair above its tolerance never prints as the tolerance") {
    // 10x10 grey pixels of 3 channels; one channel of one pixel raised by 0.1.
    image::ImageFile reference;
    reference.width = reference.height = 10;
    reference.channels = 3;
    reference.pixels.assign(300, 0.5f);
    image::ImageFile actual = reference;
    actual.pixels[0] = 0.6f;
    // The measures by their definitions (image_compare.hpp): the largest channel
    // error, the channel errors summed over pixels times channels, and 1 pixel in 100.
    const double error = double(0.6f) - double(0.5f), mean = error / 300, percent = 1.0;
    Tolerances t;
    t.fail = 0.01;
    t.hardFail = std::nextafter(error, 0.0);  // each limit one ulp below its figure
    t.meanFail = std::nextafter(mean, 0.0);
    t.failPercent = std::nextafter(percent, 0.0);
    const Comparison c = compareImages(reference, actual, t);
    REQUIRE(c.verdict == Verdict::Fail);
    CAPTURE(c.message);
    // The text between `before` and `after` (or the end) in the message.
    const auto between = [&](const std::string& before, const std::string& after) {
        const std::size_t start = c.message.find(before);
        REQUIRE(start != std::string::npos);
        const std::size_t from = start + before.size(), to = after.empty() ? c.message.size() : c.message.find(after, from);
        REQUIRE(to != std::string::npos);
        return c.message.substr(from, to - from);
    };
    const auto above = [](const std::string& measured, const std::string& limit, double limitValue) {
        CAPTURE(measured);
        CAPTURE(limit);
        CHECK(measured != limit);
        CHECK(std::stod(measured) > std::stod(limit));
        CHECK(std::stod(limit) == doctest::Approx(limitValue).epsilon(1e-12));
    };
    above(between("the mean error ", " is above"), between(" is above ", ""), t.meanFail);  // the last reason
    above(between("a pixel differs by ", ", above"), between("above the hard limit ", ";"), t.hardFail);
    above(between("", "% of pixels"), between("(at most ", "% may)"), t.failPercent);
    // Clear of their limits, the figures keep their few digits.
    Tolerances clear;
    clear.fail = 0.01;
    clear.hardFail = 0.05;
    clear.meanFail = 1e-5;
    clear.failPercent = 0.5;
    const Comparison short_ = compareImages(reference, actual, clear);
    CHECK(short_.message == "1% of pixels differ by more than 0.01 (at most 0.5% may); a pixel differs by " +
                                base::significant(error, 4) + ", above the hard limit 0.05; the mean error " +
                                base::significant(mean, 3) + " is above 1e-05");
}

TEST_CASE("a tolerance that is not a number in its range fails every comparison, exact ones too") {
    const fs::path dir = scratchDirectory("compare-nan-tolerance");
    const auto a = writeImage(dir / "a.png", nothing), b = writeImage(dir / "b.png", shiftPixels(64 * 64, 0.4f));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double Tolerances::*field : {&Tolerances::fail, &Tolerances::failPercent, &Tolerances::hardFail, &Tolerances::meanFail}) {
        for (double bad : {nan, -0.5, std::numeric_limits<double>::infinity()}) {
            Tolerances t;
            t.*field = bad;
            CAPTURE(bad);
            REQUIRE(t.problem());
            const Comparison different = compareFiles(a, b, t), same = compareFiles(a, a, t);
            CHECK(different.verdict == Verdict::Fail);
            CHECK(same.verdict == Verdict::Fail);
            CHECK(different.message.find("the tolerance ") == 0);
        }
    }
    CHECK_FALSE(Tolerances{}.problem());
}

TEST_CASE("an image holding NaN fails however loose the tolerances") {
    const fs::path dir = scratchDirectory("compare-nan-pixels");
    OIIO::ImageBuf image(OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::FLOAT));
    const float grey[3] = {0.5f, 0.5f, 0.5f};
    OIIO::ImageBufAlgo::fill(image, grey);
    REQUIRE(image.write((dir / "a.exr").string(), OIIO::TypeDesc::HALF));
    const float nan[3] = {std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f};
    image.setpixel(3, 4, nan, 3);
    REQUIRE(image.write((dir / "b.exr").string(), OIIO::TypeDesc::HALF));
    const Tolerances loose{1, 100, 1, 1};
    const Comparison c = compareFiles((dir / "a.exr").string(), (dir / "b.exr").string(), loose);
    CHECK(c.verdict == Verdict::Fail);
    CHECK(c.message == "the actual image holds 1 values that are not finite numbers (NaN or infinity), which no tolerance can measure");
}

TEST_CASE("different sizes or channel counts are a failure with their own message") {
    const fs::path dir = scratchDirectory("compare-mismatch");
    const auto base = writeImage(dir / "base.png", nothing);
    const Comparison size = compareFiles(base, writeImage(dir / "wide.png", nothing, 80), {});
    CHECK(size.verdict == Verdict::Mismatch);
    CHECK(size.message == "the images are not comparable: 64x64 with 3 channels against 80x64 with 3");
    CHECK_FALSE(size.passed());
    const Comparison channels = compareFiles(base, writeImage(dir / "rgba.png", nothing, 64, 4), {});
    CHECK(channels.verdict == Verdict::Mismatch);
    CHECK_CONTAINS(channels.message, "against 64x64 with 4");
    const Comparison missing = compareFiles(base, (dir / "nope.png").string(), {});
    CHECK(missing.verdict == Verdict::Unreadable);
    CHECK(missing.message.find("cannot read") == 0);
}

TEST_CASE("the difference image is a heat map over a grey copy, with ignored pixels striped") {
    const fs::path dir = scratchDirectory("compare-diffimage");
    // A red reference: the scene's own colour must not look like a difference.
    const auto red = [](OIIO::ImageBuf& image) {
        const float c[3] = {0.9f, 0.1f, 0.1f};
        OIIO::ImageBufAlgo::fill(image, c);
    };
    const auto base = writeImage(dir / "base.png", red);
    const auto one = writeImage(dir / "one.png", [&](OIIO::ImageBuf& image) {
        red(image);
        const float small[3] = {0.9f + 1.0f / 255, 0.1f, 0.1f}, large[3] = {0.1f, 0.1f, 0.1f};
        image.setpixel(0, 0, small, 3);
        image.setpixel(1, 0, large, 3);
    });
    REQUIRE(writeDifferenceImage(base, one, (dir / "diff.png").string()));
    OIIO::ImageBuf diff((dir / "diff.png").string());
    float faint[3], gross[3], still[3];
    diff.getpixel(0, 0, faint, 3);
    diff.getpixel(1, 0, gross, 3);
    diff.getpixel(10, 10, still, 3);
    // Unchanged pixels: grey, of the reference's brightest channel dimmed.
    CHECK(still[0] == doctest::Approx(0.15 + 0.45 * 0.9).epsilon(0.02));
    CHECK(still[1] == doctest::Approx(still[0]).epsilon(0.01));
    CHECK(still[2] == doctest::Approx(still[0]).epsilon(0.01));
    // One level: the scale's first colour; 0.8: its last. Both far from grey.
    const auto near = [](const float* got, std::array<float, 3> want) {
        for (int c = 0; c < 3; ++c)
            if (std::fabs(got[c] - want[std::size_t(c)]) > 2.5f / 255) return false;
        return true;
    };
    CHECK(near(faint, differenceColour(1.0 / 255)));
    CHECK(near(gross, differenceColour(0.8)));
    CHECK(differenceColour(0.8) == differenceColour(kDifferenceScaleTop));
    CHECK(differenceColour(1.0 / 255)[2] > differenceColour(1.0 / 255)[1] + 0.4f);  // violet, not grey
    CHECK(differenceColour(kDifferenceScaleTop)[0] > differenceColour(kDifferenceScaleTop)[2] + 0.5f);  // yellow

    // Pixels the partition ignores are striped cyan and grey, and their difference is not shown.
    scene::CheckSettings s = ignoring({{0, 0, 2, 8}});
    const image::ImageFile a = readPixels(base), b = readPixels(one);
    const PixelPartition p = partitionFor(s, {}, 0, 64, 64, {});
    REQUIRE(writeDifferenceImage(a, b, (dir / "masked.png").string(), &p));
    OIIO::ImageBuf masked((dir / "masked.png").string());
    float stripe[3], between[3];
    masked.getpixel(1, 0, stripe, 3);
    masked.getpixel(1, 4, between, 3);
    CHECK(stripe[2] > stripe[0] + 0.4f);  // cyan
    CHECK(between[0] == doctest::Approx(still[0]).epsilon(0.02));
}

TEST_CASE("a difference image of images of two sizes is refused as bad input, and a missing file keeps its reading's kind") {
    const fs::path dir = scratchDirectory("compare-diffimage-fails");
    const auto narrow = writeImage(dir / "narrow.png", nothing, 32), wide = writeImage(dir / "wide.png", nothing);
    const base::Status sizes = writeDifferenceImage(readPixels(narrow), readPixels(wide), (dir / "d.png").string());
    CHECK(test::failureOf(sizes) == "cannot write " + (dir / "d.png").string() + ": the images are not the same size");
    CHECK(sizes.error().isBadInput());
    CHECK_FALSE(fs::exists(dir / "d.png"));
    const base::Status missing = writeDifferenceImage((dir / "none.png").string(), wide, (dir / "d.png").string());
    const auto reading = image::readImageFile((dir / "none.png").string(), image::FinalSymlink::Follow, image::ImageContent::Pixels);
    REQUIRE_FALSE(reading);
    CHECK(test::failureOf(missing) == reading.error().message);
    CHECK(missing.error().kind == reading.error().kind);
}

namespace {
constexpr int kCubeWidth = 96, kCubeHeight = 72;
std::string cubeScene(double degrees) { return test::cubeScene(degrees, kCubeWidth, kCubeHeight); }
CheckRequest checkRequest(const fs::path& golden, UpdateMode update = UpdateMode::None) {
    return test::cubeCheckRequest(golden, kCubeWidth, kCubeHeight, update);
}
}  // namespace

TEST_CASE("a golden rendered with a rotation off by one degree fails, and the same frame re-rendered passes exactly") {
    const fs::path golden = scratchDirectory("check-golden");
    const auto scene = test::parseScene(cubeScene(60));
    const CheckOutcome made = runCheck(scene, checkRequest(golden, UpdateMode::Missing));
    REQUIRE(made.written.size() == 4);  // frames 0, 1, 2, 3 (sampleFrames of 4)
    const CheckOutcome again = runCheck(scene, checkRequest(golden));
    REQUIRE(again.frames.size() == 4);
    for (const FrameCheck& f : again.frames) CHECK(f.comparison.verdict == Verdict::Exact);
    CHECK(again.allPassed());

    const auto offByOne = test::parseScene(cubeScene(61));
    const CheckOutcome moved = runCheck(offByOne, checkRequest(golden));
    CHECK_FALSE(moved.allPassed());
    CHECK(moved.frames[0].comparison.verdict == Verdict::Exact);  // frame 0 is before the motion
    for (std::size_t i = 1; i < 4; ++i) {
        CAPTURE(i);
        CHECK(moved.frames[i].comparison.verdict == Verdict::Fail);
    }
    // Same environment: the note says the scene changed, not the renderer.
    REQUIRE(moved.environmentNote());
    CHECK_CONTAINS(*moved.environmentNote(), "this same environment");
}

TEST_CASE("update modes: missing writes new goldens only, changed the failing ones, all every frame") {
    const fs::path golden = scratchDirectory("check-update");
    const auto scene = test::parseScene(cubeScene(60));
    CHECK(runCheck(scene, checkRequest(golden, UpdateMode::Missing)).written.size() == 4);
    CHECK(runCheck(scene, checkRequest(golden, UpdateMode::Missing)).written.empty());
    fs::remove(golden / "frame_0002.png");
    const auto moved = test::parseScene(cubeScene(70));
    // Without --frames only frames that have goldens are checked; name them all.
    auto request = checkRequest(golden, UpdateMode::Changed);
    request.frames = {0, 1, 2, 3};
    const CheckOutcome changed = runCheck(moved, request);
    // Frames 1 and 3 fail and frame 2 is missing: three written; frame 0 is unchanged.
    CHECK(changed.written.size() == 3);
    CHECK(changed.allPassed());
    CHECK(runCheck(moved, checkRequest(golden)).allPassed());
    CHECK(runCheck(moved, checkRequest(golden, UpdateMode::All)).written.size() == 4);
}

TEST_CASE("goldens from another environment are named as such when they fail") {
    const fs::path golden = scratchDirectory("check-environment");
    const auto scene = test::parseScene(cubeScene(60));
    runCheck(scene, checkRequest(golden, UpdateMode::Missing));
    // Rewrite frame 1 as if made by another Mesa, and with the rotation of another scene.
    const fs::path other = scratchDirectory("check-environment-other");
    const auto moved = test::parseScene(cubeScene(64));
    auto request = checkRequest(other, UpdateMode::Missing);
    runCheck(moved, request);
    OIIO::ImageBuf image((other / "frame_0001.png").string());
    image.read();
    image.specmod().attribute("versor:gl_version", "4.5 (Core Profile) Mesa 25.0.0");
    REQUIRE(image.write((golden / "frame_0001.png").string()));
    CHECK(environmentOf((golden / "frame_0001.png").string()).glVersion == "4.5 (Core Profile) Mesa 25.0.0");
    const CheckOutcome outcome = runCheck(scene, checkRequest(golden));
    CHECK_FALSE(outcome.frames[1].passed());
    REQUIRE(outcome.environmentNote());
    CHECK_CONTAINS(*outcome.environmentNote(), "another environment");
    CHECK_CONTAINS(*outcome.environmentNote(), "Mesa 25.0.0");
}

TEST_CASE("the report is one self-contained page with every frame, and JUnit XML for CI") {
    const fs::path golden = scratchDirectory("report-golden"), report = scratchDirectory("report-out");
    runCheck(test::parseScene(cubeScene(60)), checkRequest(golden, UpdateMode::Missing));
    auto request = checkRequest(golden);
    request.reportDirectory = report.string();
    const auto checkStart = std::chrono::steady_clock::now();
    const CheckOutcome outcome = runCheck(test::parseScene(cubeScene(62)), request);
    const double checkSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - checkStart).count();
    REQUIRE_FALSE(writeReports(report.string(), "cube", outcome, request.tolerances));
    const std::string html = text(report / "index.html");
    CHECK_CONTAINS(html, "<section id=\"frame-0\" class=\"exact\">");
    CHECK_CONTAINS(html, "<section id=\"frame-1\" class=\"fail\">");
    CHECK_CONTAINS(html, "data:image/png;base64,iVBORw0KGgo");  // PNG signature, embedded
    CHECK_NOT_CONTAINS(html, "src=\"http");                       // nothing from the network
    CHECK_NOT_CONTAINS(html, "<script src");
    CHECK_CONTAINS(html, "type=\"range\"");                   // the golden/actual slider
    CHECK_CONTAINS(html, "class=\"fail first\"");             // first failure outlined in the strip
    CHECK(fs::exists(report / "diff" / "frame_0001.png"));
    // Every image opens full size in the viewer, which zooms and pans.
    CHECK_CONTAINS(html, "<div id=\"viewer\" hidden>");
    CHECK_CONTAINS(html, "addEventListener('wheel'");
    CHECK_CONTAINS(html, "pointermove");
    // The passing frame is a thumbnail linking to its file beside the report; the failing frames' images are whole.
    const std::size_t exactFrame = html.find("<section id=\"frame-0\""), failingFrame = html.find("<section id=\"frame-1\"");
    REQUIRE(failingFrame != std::string::npos);
    CHECK_CONTAINS(html.substr(exactFrame, failingFrame - exactFrame), "<figure class=\"thumb\"><a href=\"actual/frame_0000.png\">");
    CHECK_NOT_CONTAINS(html.substr(failingFrame, html.find("</section>", failingFrame) - failingFrame), "<details");
    CHECK_NOT_CONTAINS(html.substr(failingFrame, html.find("</section>", failingFrame) - failingFrame), "class=\"thumb\"");
    // The side-by-side view, beside the flip and the crossfade.
    CHECK_CONTAINS(html, "<button type=\"button\" class=\"side\"");
    CHECK_CONTAINS(html, "class=\"side-by-side\"");
    // The legend's scale is the difference image's own: its ends are differenceColour's.
    const auto rgb = [](std::array<float, 3> c) {
        return "rgb(" + std::to_string(std::lround(c[0] * 255)) + "," + std::to_string(std::lround(c[1] * 255)) + "," +
               std::to_string(std::lround(c[2] * 255)) + ")";
    };
    CHECK_CONTAINS(html, rgb(differenceColour(1.0 / 255)) + " 0.00%");
    CHECK_CONTAINS(html, rgb(differenceColour(kDifferenceScaleTop)) + " 100.00%");
    CHECK_CONTAINS(html, "class=\"swatch ignored\"");
    const std::string junit = text(report / "junit.xml");
    CHECK_CONTAINS(junit, "<testsuite name=\"cube\" tests=\"4\" failures=\"3\">");
    CHECK_CONTAINS(junit, "<testcase classname=\"versor.check.cube\" name=\"frame 0 (frame_0000.png)\" file=\"\" line=\"1\" time=\"");
    CHECK_CONTAINS(junit, "<property name=\"frame\" value=\"3\"/>");
    // Each frame's time is measured: more than nothing, and no more than the whole check took.
    CHECK(outcome.frames[0].seconds > 0);
    double sum = 0;
    for (const FrameCheck& f : outcome.frames) sum += f.seconds;
    CHECK(sum <= checkSeconds);
    CHECK_CONTAINS(junit, "<failure message=\"FAIL: ");
}

namespace {
/// A scene of a suite whose frames pass or fail with the given largest errors (0: exact).
SceneCheck sceneWithErrors(const std::string& name, std::vector<double> maxErrors) {
    SceneCheck s;
    s.name = name;
    s.file = "scenes/" + name + ".toml";
    s.outcome.sequenceLength = std::int64_t(maxErrors.size());
    for (std::size_t i = 0; i < maxErrors.size(); ++i) {
        FrameCheck f;
        f.frame = std::int64_t(i);
        f.fileName = "frame_000" + std::to_string(i) + ".png";
        f.comparison.maxError = maxErrors[i];
        f.comparison.meanError = maxErrors[i] / 10;
        f.comparison.verdict = maxErrors[i] == 0 ? Verdict::Exact : maxErrors[i] < 0.1 ? Verdict::Pass : Verdict::Fail;
        s.outcome.frames.push_back(f);
    }
    return s;
}
}  // namespace

TEST_CASE("a suite's report has a summary table with failures first, a failures-only toggle, and a JUnit testsuite per scene") {
    const fs::path report = scratchDirectory("suite-report");
    std::vector<SceneCheck> suite = {sceneWithErrors("alpha", {0, 0.05}), sceneWithErrors("beta", {0, 0.5, 0.25}),
                                     sceneWithErrors("gamma", {0})};
    SceneCheck broken;
    broken.name = "delta";
    broken.file = "scenes/delta.toml";
    broken.problem = "scenes/delta.toml:3:1: error: output.size: expected two numbers";
    suite.push_back(broken);
    REQUIRE_FALSE(writeReports(report.string(), suite));
    const std::string html = text(report / "index.html");
    CHECK_CONTAINS(html, "<title>versor check: a suite of 4 scenes</title>");
    CHECK_CONTAINS(html, "4 scenes, 2 failing; 6 frames checked, 2 failing.");
    // Table rows and scene sections: the scene that was not checked, the failing one, then the passing ones in order.
    const auto row = [&](const std::string& name) { return html.find("\">" + name + "</a></td>"); };
    CHECK(row("delta") < row("beta"));
    CHECK(row("beta") < row("alpha"));
    CHECK(row("alpha") < row("gamma"));
    CHECK_CONTAINS(html, "<td class=\"num\">3</td><td class=\"num\">2</td><td class=\"num\">0.5</td>");
    CHECK_CONTAINS(html, "not checked: scenes/delta.toml:3:1: error: output.size");
    CHECK(html.find("id=\"scene-3\"") < html.find("id=\"scene-1\""));
    CHECK(html.find("id=\"scene-1\"") < html.find("id=\"scene-0\""));
    CHECK_CONTAINS(html, "id=\"failures-only\" checked");
    CHECK_CONTAINS(html, "body.failures-only .passing");
    CHECK_CONTAINS(html, "<div class=\"scene passing\" id=\"scene-2\">");
    CHECK_CONTAINS(html, "<section id=\"scene-1-frame-1\" class=\"fail\">");

    const std::string junit = text(report / "junit.xml");
    CHECK_CONTAINS(junit, "<testsuites name=\"versor check\" tests=\"6\" failures=\"2\" errors=\"1\">");
    CHECK_CONTAINS(junit, "<testsuite name=\"alpha\" tests=\"2\" failures=\"0\">");
    CHECK_CONTAINS(junit, "<testsuite name=\"beta\" tests=\"3\" failures=\"2\">");
    CHECK_CONTAINS(junit, "<testcase classname=\"versor.check.beta\" name=\"frame 1 (frame_0001.png)\" file=\"scenes/beta.toml\" line=\"1\"");
    CHECK_CONTAINS(junit, "<failure message=\"FAIL: ");
    CHECK_CONTAINS(junit, "<error message=\"scenes/delta.toml:3:1: error: output.size");

    const std::string md = markdownSummary(suite);
    CHECK_CONTAINS(md, "| ❌ beta | 3 | 2 | 0.5 | 0.05 | 0% | 2 of 3 frames fail; worst, frame 1: FAIL");
    CHECK_CONTAINS(md, "| gamma | 1 | 0 | 0 | 0 | 0% |  |");
    // A scene whose only frame could not be compared has no figures: a dash, not a 0 that reads as exact.
    SceneCheck unreadable = sceneWithErrors("delta", {0});
    unreadable.outcome.frames[0].comparison.verdict = Verdict::Unreadable;
    unreadable.outcome.frames[0].comparison.message = "the golden: not a PNG";
    const std::string dash = markdownSummary({unreadable});
    CHECK_CONTAINS(dash, "| ❌ delta | 1 | 1 | – | – | 0% | 1 of 1 frames fail; worst, frame 0: FAIL: the golden: not a PNG |");
}


TEST_CASE("pixels inside an ignore rectangle are not compared but still keep a frame from being exact, and those outside are compared") {
    const fs::path dir = scratchDirectory("compare-ignore");
    const image::ImageFile base = readPixels(writeImage(dir / "base.png", nothing));
    const image::ImageFile moved = readPixels(writeImage(dir / "moved.png", shiftPixels(3, 0.5f)));  // (0,0) to (2,0)
    CHECK(compareImages(base, moved, Tolerances{}).verdict == Verdict::Fail);
    const Comparison all = compareWith(base, moved, ignoring({{0, 0, 3, 1}}));
    CHECK(all.verdict == Verdict::Pass);  // the compared pixels are equal, the ignored ones are not: no "exact"
    CHECK(all.ignored == 3);
    CHECK(all.ignoredDiffering == 3);
    CHECK(all.compared == 64 * 64 - 3);
    CHECK(all.maxError == 0);
    CHECK_CONTAINS(describe(all, {}), "4,093 px compared, 3 px (0.0732%) ignored, of which 3 differ");
    // Partly outside the frame: clipped.
    CHECK(compareWith(base, moved, ignoring({{-5, -5, 8, 6}})).verdict == Verdict::Pass);
    // Ignoring pixels that are equal keeps an equal frame exact.
    CHECK(compareWith(base, base, ignoring({{0, 0, 3, 1}})).verdict == Verdict::Exact);
    // Two of the three pixels left out: the third still fails.
    const Comparison partly = compareWith(base, moved, ignoring({{0, 0, 2, 1}, {10, 10, 5, 5}}));
    CHECK(partly.verdict == Verdict::Fail);
    CHECK(partly.maxX == 2);
    CHECK(partly.ignored == 2 + 25);
    CHECK(compareWith(base, moved, ignoring({{3, 0, 60, 60}})).verdict == Verdict::Fail);
}

TEST_CASE("a region judges its pixels by its own tolerances, and the rest of the frame by the scene's") {
    const fs::path dir = scratchDirectory("compare-regions");
    const image::ImageFile base = readPixels(writeImage(dir / "base.png", nothing));
    // 8 pixels of the top row off by 0.1: 0.2% of the frame, above the default 0.05%.
    const image::ImageFile moved = readPixels(writeImage(dir / "moved.png", shiftRow(8, 0.1f)));
    CHECK(compareImages(base, moved, Tolerances{}).verdict == Verdict::Fail);

    // A region over the top row that allows 20% of its 64 pixels (8 are 12.5%).
    scene::CheckSettings loose;
    loose.regions.push_back(region(scene::PixelRect{0, 0, 64, 1}, 20));
    const Comparison pass = compareWith(base, moved, loose);
    CHECK(pass.verdict == Verdict::Pass);
    CHECK(pass.differing == 8);
    CHECK(pass.ignored == 0);

    // The same region allowing 10%: it fails, and the message names it.
    scene::CheckSettings tight;
    tight.regions.push_back(region(scene::PixelRect{0, 0, 64, 1}, 10));
    const Comparison fail = compareWith(base, moved, tight);
    CHECK(fail.verdict == Verdict::Fail);
    CHECK(fail.message.find("12.5% of pixels in check.region[0] (scene.toml:12) differ") == 0);

    // A loose region elsewhere leaves the top row to the scene's tolerances.
    scene::CheckSettings elsewhere;
    elsewhere.regions.push_back(region(scene::PixelRect{0, 10, 64, 10}, 100));
    const Comparison still = compareWith(base, moved, elsewhere);
    CHECK(still.verdict == Verdict::Fail);
    CHECK_NOT_CONTAINS(still.message, " in ");

    // Where regions overlap the later one judges: a tight region after the loose one.
    scene::CheckSettings overlapping = loose;
    overlapping.regions.push_back(region(scene::PixelRect{0, 0, 4, 1}, 0));
    CHECK(compareWith(base, moved, overlapping).verdict == Verdict::Fail);

    // A region on some frames only.
    scene::CheckSettings later = loose;
    later.regions[0].frames = std::vector<base::FrameRange>{{5, 9}};
    CHECK(compareWith(base, moved, later, 4).verdict == Verdict::Fail);
    CHECK(compareWith(base, moved, later, 5).verdict == Verdict::Pass);
    CHECK(compareWith(base, moved, later, 9).verdict == Verdict::Pass);
    CHECK(compareWith(base, moved, later, 10).verdict == Verdict::Fail);
    // A region on a list of frames ("0,3,7-9"): those frames pass, the frames between fail.
    scene::CheckSettings listed = loose;
    listed.regions[0].frames = std::vector<base::FrameRange>{{0, 0}, {3, 3}, {7, 9}};
    for (std::int64_t f = 0; f <= 10; ++f) {
        INFO("frame " << f);
        const bool named = f == 0 || f == 3 || (f >= 7 && f <= 9);
        CHECK(compareWith(base, moved, listed, f).verdict == (named ? Verdict::Pass : Verdict::Fail));
    }

    // A region of the whole frame (no rect, no mask) on one frame: per-frame tolerances.
    scene::CheckSettings frameThree;
    frameThree.regions.push_back(region(std::nullopt, 1));
    frameThree.regions[0].frames = std::vector<base::FrameRange>{{3, 3}};
    CHECK(compareWith(base, moved, frameThree, 3).verdict == Verdict::Pass);
    CHECK(compareWith(base, moved, frameThree, 2).verdict == Verdict::Fail);

    // ignore = true leaves its pixels out; the scene's ignore wins over any region.
    scene::CheckSettings skip;
    skip.regions.push_back(region(scene::PixelRect{0, 0, 8, 1}, 0));
    skip.regions[0].ignore = true;
    CHECK(compareWith(base, moved, skip).verdict == Verdict::Pass);
    CHECK(compareWith(base, moved, skip).ignoredDiffering > 0);
    scene::CheckSettings ignoredWins = tight;
    ignoredWins.ignore = {{0, 0, 8, 1}};
    CHECK(compareWith(base, moved, ignoredWins).verdict == Verdict::Pass);
    CHECK(compareWith(base, moved, ignoredWins).maxError == 0);
}

TEST_CASE("a mask image selects its light pixels, and one of another size is refused with the scene's line") {
    const fs::path dir = scratchDirectory("compare-masks");
    const image::ImageFile base = readPixels(writeImage(dir / "base.png", nothing));
    const image::ImageFile moved = readPixels(writeImage(dir / "moved.png", shiftRow(8, 0.1f)));
    // White over the first 8 pixels of the top row, black elsewhere.
    const std::string maskPath = writeImage(dir / "mask.png", [](OIIO::ImageBuf& image) {
        const float black[3] = {0, 0, 0}, white[3] = {1, 1, 1};
        OIIO::ImageBufAlgo::fill(image, black);
        OIIO::ImageBufAlgo::fill(image, white, OIIO::ROI(0, 8, 0, 1));
    });
    scene::CheckSettings s;
    s.ignoreMask = maskPath;
    s.ignoreMaskSource = sourceAt(7, 15, "check.ignore_mask");
    const MaskImages masks = readMasks(s, 64, 64);
    REQUIRE(masks.count(maskPath) == 1);
    CHECK(std::count(masks.at(maskPath).selected.begin(), masks.at(maskPath).selected.end(), 1) == 8);
    const Comparison c = compareWith(base, moved, s, 0, masks);
    CHECK(c.verdict == Verdict::Pass);
    CHECK(c.ignored == 8);
    CHECK(c.ignoredDiffering == 8);

    // The same mask as a region's, with tolerances that pass only because of it.
    scene::CheckSettings r;
    r.regions.push_back(region(std::nullopt, 100));
    r.regions[0].mask = maskPath;
    r.regions[0].meanFail = 0.2;  // every pixel of the mask is off by 0.1
    r.regions[0].maskSource = sourceAt(9, 8, "check.region[0].mask");
    CHECK(compareWith(base, moved, r, 0, readMasks(r, 64, 64)).verdict == Verdict::Pass);

    try {
        readMasks(s, 32, 64);
        FAIL("a mask of another size was accepted");
    } catch (const base::UnsupportedRequest& e) {
        CHECK(std::string(e.what()) ==
              "scene.toml:7:15: error: check.ignore_mask: the mask image is 64x64, and a mask must be the frames' size, 32x64");
    }
    s.ignoreMask = (dir / "absent.png").string();
    CHECK_THROWS_AS(readMasks(s, 64, 64), base::UnsupportedRequest);
}
