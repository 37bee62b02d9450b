// The comparison's forgiving modes: anti-aliasing tolerated by pixelmatch's
// rule, and SSIM as the judge; their keys in a scene and a CI policy. The
// agreement with pixelmatch and scikit-image on many pairs is tests/compare.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_files.hpp"

#include "versor/base/diagnostics.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/regression/antialiasing.hpp"
#include "versor/regression/image_compare.hpp"
#include "versor/regression/pixel_partition.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/ssim.hpp"

using namespace versor;
using namespace versor::regression;

namespace {
/// An opaque RGB image of w×h whose pixel (x, y) is the grey `level(x, y)` (0..255).
template <class Level>
image::ImageFile greyImage(int w, int h, Level level) {
    image::ImageFile f;
    f.width = w, f.height = h, f.channels = 3;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) f.pixels.push_back(float(level(x, y)) / 255.0f);
    return f;
}

// A dark-to-light edge with one grey column of coverage at x = 3: 0, 0, 0, grey, 255, 255, 255.
image::ImageFile edge(int grey) {
    return greyImage(7, 5, [grey](int x, int) { return x < 3 ? 0 : x == 3 ? grey : 255; });
}

Tolerances tolerating() {
    Tolerances t;
    t.antialiasing = scene::AntialiasingMode::Tolerate;
    return t;
}

Tolerances bySsim(double ssimFail) {
    Tolerances t;
    t.metric = scene::CompareMetric::Ssim;
    t.ssimFail = ssimFail;
    return t;
}

std::string messages(const io::LoadResult& r) {
    std::string out;
    for (const auto& d : r.diagnostics.all()) out += base::format(d) + "\n";
    return out;
}
const char* kCube = "[[object]]\nname = \"cube\"\nmesh = \"cube\"\n";
}  // namespace

TEST_CASE("a pixel on an edge's slope whose flat neighbours are unchanged is anti-aliasing, a lone speck is not") {
    // The grey column moves from 128 to 192: in both images each of its
    // pixels has a darker neighbour (x = 2) and a brighter one (x = 4), at
    // most two of its own brightness (above and below), and the brighter
    // one lies in a flat area (x = 4..6) that both images share.
    const image::ImageFile a = edge(128), b = edge(192);
    const AntialiasingRule rule(a, b);
    for (int y = 0; y < 5; ++y) {
        CAPTURE(y);
        CHECK(rule.forgives(std::size_t(y * 7 + 3)));
    }
    // A speck in a flat field: its neighbours all equal it in one image,
    // all darker in the other, so it lies on no slope in either.
    const image::ImageFile flat = greyImage(7, 5, [](int, int) { return 128; });
    const image::ImageFile speck = greyImage(7, 5, [](int x, int y) { return x == 3 && y == 2 ? 200 : 128; });
    CHECK_FALSE(AntialiasingRule(flat, speck).forgives(2 * 7 + 3));
    // Equal siblings are counted within each image: a flat side that is
    // another flat colour in b (255 → 250) still counts as flat in both.
    const image::ImageFile recoloured = greyImage(7, 5, [](int x, int) { return x < 3 ? 0 : x == 3 ? 192 : 250; });
    CHECK(AntialiasingRule(a, recoloured).forgives(2 * 7 + 3));
    // Sides striped row by row in b: no neighbour of the edge has three
    // equal ones there (its left and right only), so neither extreme
    // neighbour is flat in both images, and the edge is no longer forgiven.
    const image::ImageFile striped =
        greyImage(7, 5, [](int x, int y) { return x == 3 ? 192 : (x < 3 ? 0 : 255) + (y % 2 ? (x < 3 ? 20 : -20) : 0); });
    CHECK_FALSE(AntialiasingRule(a, striped).forgives(2 * 7 + 3));
}

TEST_CASE("antialiasing tolerate leaves forgiven pixels out of the count, the maximum and the mean, and counts them apart") {
    const image::ImageFile a = edge(128), b = edge(192);
    // 64 levels on 5 of 35 pixels: above fail, fail_percent and hard_fail (0.251 > 0.25).
    const Comparison strict = compareImages(a, b, Tolerances{});
    CHECK(strict.verdict == Verdict::Fail);
    CHECK(strict.differing == 5);
    CHECK(strict.antialiased == 0);
    CHECK(strict.maxError == doctest::Approx(64.0 / 255));
    const Comparison tolerant = compareImages(a, b, tolerating());
    CHECK(tolerant.verdict == Verdict::Pass);
    CHECK(tolerant.differing == 0);
    CHECK(tolerant.antialiased == 5);
    CHECK(tolerant.maxError == 0);
    CHECK(tolerant.meanError == 0);
    CHECK(describe(tolerant, tolerating()).find("5 more forgiven as anti-aliasing") != std::string::npos);
    // A speck beside the edge is still a difference.
    image::ImageFile specked = b;
    for (int c = 0; c < 3; ++c) specked.pixels[std::size_t((2 * 7 + 5) * 3 + c)] = 0;
    const Comparison mixed = compareImages(a, specked, tolerating());
    CHECK(mixed.verdict == Verdict::Fail);
    CHECK(mixed.differing == 1);
    CHECK(mixed.antialiased == 5);
    CHECK(mixed.maxError == 1.0);
}

TEST_CASE("a region may tolerate anti-aliasing while the rest of the frame stays strict") {
    const image::ImageFile a = edge(128), b = edge(192);
    scene::CheckSettings s;
    scene::CheckRegion r;
    r.rect = scene::PixelRect{0, 0, 7, 2};  // rows 0 and 1
    r.antialiasing = scene::AntialiasingMode::Tolerate;
    s.regions.push_back(r);
    const Comparison c = compareImages(a, b, partitionFor(s, {}, 0, a.width, a.height, {}));
    CHECK(c.antialiased == 2);
    CHECK(c.differing == 3);
    CHECK(c.verdict == Verdict::Fail);
}

TEST_CASE("SSIM of two flat images is the luminance term alone, in every window") {
    // σ = 0 in both, so SSIM = (2 μx μy + C1) / (μx² + μy² + C1) with C1 = 0.01².
    const image::ImageFile a = greyImage(16, 16, [](int, int) { return 51; }), b = greyImage(16, 16, [](int, int) { return 102; });
    const double lx = 0.2125 * (51 / 255.0) + 0.7154 * (51 / 255.0) + 0.0721 * (51 / 255.0);
    const double ly = 0.2125 * (102 / 255.0) + 0.7154 * (102 / 255.0) + 0.0721 * (102 / 255.0);
    const double expected = (2 * lx * ly + 1e-4) / (lx * lx + ly * ly + 1e-4);
    const Comparison pass = compareImages(a, b, bySsim(0.5));
    REQUIRE(pass.ssim);
    CHECK(*pass.ssim == doctest::Approx(expected).epsilon(1e-6));
    CHECK(pass.ssimWorst == doctest::Approx(expected).epsilon(1e-6));
    CHECK(pass.verdict == Verdict::Pass);  // SSIM alone judges: the pixel rules would fail 0.2 everywhere
    const Comparison fail = compareImages(a, b, bySsim(0.9));
    CHECK(fail.verdict == Verdict::Fail);
    CHECK(fail.message.find("the mean SSIM 0.8") == 0);
    CHECK(fail.message.find("is below 0.9") != std::string::npos);
    // The mean is over the pixels 5 or more inside the edges: 6×6 of them.
    const SsimMap map = ssimMap(a, b);
    CHECK(map.inside(5, 5));
    CHECK_FALSE(map.inside(4, 5));
    CHECK_FALSE(map.inside(11, 5));
}

TEST_CASE("SSIM finds its worst window where the images differ, and an image too small for a window fails") {
    // One pixel changed in a flat field: the least similar window is centred on it.
    const image::ImageFile a = greyImage(31, 25, [](int, int) { return 128; });
    const image::ImageFile b = greyImage(31, 25, [](int x, int y) { return x == 17 && y == 9 ? 255 : 128; });
    const Comparison c = compareImages(a, b, bySsim(0.99));
    REQUIRE(c.ssim);
    CHECK(c.ssimWorstX == 17);
    CHECK(c.ssimWorstY == 9);
    CHECK(c.ssimWorst < *c.ssim);
    CHECK(describe(c, bySsim(0.99)).find("worst") != std::string::npos);
    const image::ImageFile small = greyImage(10, 20, [](int, int) { return 1; }), other = greyImage(10, 20, [](int, int) { return 2; });
    const Comparison tiny = compareImages(small, other, bySsim(0.5));
    CHECK(tiny.verdict == Verdict::Fail);
    CHECK(tiny.message.find("no pixel lies 5 or more pixels inside the frame") == 0);
}

TEST_CASE("antialiasing, metric and ssim_fail are keys of a check table and a check region, with errors at their line and column") {
    const auto load = [](const std::string& check) { return io::loadSceneText(std::string(kCube) + check, "test.toml", "."); };
    const auto good = load("[check]\nantialiasing = \"tolerate\"\nmetric = \"ssim\"\nssim_fail = 0.995\n"
                           "[[check.region]]\nrect = [0, 0, 4, 4]\nmetric = \"pixels\"\nantialiasing = \"strict\"\n");
    INFO(messages(good));
    REQUIRE(good.scene);
    const scene::CheckSettings& c = good.scene->check;
    CHECK(c.antialiasing == scene::AntialiasingMode::Tolerate);
    CHECK(c.metric == scene::CompareMetric::Ssim);
    CHECK(c.ssimFail == 0.995);
    REQUIRE(c.regions.size() == 1);
    CHECK(c.regions[0].metric == scene::CompareMetric::Pixels);
    CHECK(c.regions[0].antialiasing == scene::AntialiasingMode::Strict);
    const Tolerances t = overridesOf(c).over({});
    CHECK(t.antialiasing == scene::AntialiasingMode::Tolerate);
    CHECK(t.metric == scene::CompareMetric::Ssim);
    CHECK(overridesOf(c.regions[0]).over(t).metric == scene::CompareMetric::Pixels);

    CHECK(messages(load("[check]\nantialiasing = \"blur\"\n")) ==
          "test.toml:5:16: error: check.antialiasing: expected \"strict\" or \"tolerate\", found the string \"blur\"\n");
    CHECK(messages(load("[[check.region]]\nmetric = \"psnr\"\n")) ==
          "test.toml:5:10: error: check.region[0].metric: expected \"pixels\" or \"ssim\", found the string \"psnr\"\n");
    CHECK(messages(load("[check]\nssim_fail = 1.5\n")).find("test.toml:5:13: error: check.ssim_fail: ") == 0);
    CHECK(messages(load("[[check.region]]\nignore = true\nmetric = \"ssim\"\n")).find("warning: check.region[0].metric: has no effect") !=
          std::string::npos);
}

TEST_CASE("a CI policy's ssim_fail is the least a scene may ask for: a lower one is the looser") {
    io::CheckPolicy policy;
    policy.file = "policy.toml";
    policy.loosest[std::size_t(scene::CheckMetric::SsimFail)] = 0.995;
    scene::CheckSettings strict, loose;
    strict.ssimFail = 0.999;
    loose.ssimFail = 0.99;
    loose.toleranceSources[std::size_t(scene::CheckMetric::SsimFail)] = {"scene.toml", 7, 13};
    CHECK(io::policyViolations(policy, strict).empty());
    const auto v = io::policyViolations(policy, loose);
    REQUIRE(v.size() == 1);
    CHECK(base::format(v[0]) ==
          "scene.toml:7:13: error: check.ssim_fail: asks for ssim_fail = 0.99, looser than the CI policy policy.toml allows (at least 0.995)");
}

TEST_CASE("a CI policy may keep every scene strict about anti-aliasing and judged by pixels") {
    io::CheckPolicy policy;
    policy.file = "policy.toml";
    policy.antialiasing = scene::AntialiasingMode::Strict;
    policy.metric = scene::CompareMetric::Pixels;
    scene::CheckSettings asks;
    asks.antialiasing = scene::AntialiasingMode::Tolerate;
    asks.antialiasingWhere = {"scene.toml", 4, 16};
    scene::CheckRegion r;
    r.source.path = "check.region[0]";
    r.metric = scene::CompareMetric::Ssim;
    r.metricWhere = {"scene.toml", 9, 10};
    asks.regions.push_back(r);
    const auto v = io::policyViolations(policy, asks);
    REQUIRE(v.size() == 2);
    CHECK(base::format(v[0]) == "scene.toml:4:16: error: check.antialiasing: asks for antialiasing = \"tolerate\", which the CI "
                                "policy policy.toml does not allow (only \"strict\")");
    CHECK(base::format(v[1]) == "scene.toml:9:10: error: check.region[0].metric: asks for metric = \"ssim\", which the CI "
                                "policy policy.toml does not allow (only \"pixels\")");
    scene::CheckSettings strict;
    strict.antialiasing = scene::AntialiasingMode::Strict;
    strict.metric = scene::CompareMetric::Pixels;
    CHECK(io::policyViolations(policy, strict).empty());
    CHECK(io::policyViolations(io::CheckPolicy{}, asks).empty());
}

TEST_CASE("the HTML report, JUnit and the job summary count the pixels forgiven as anti-aliasing") {
    SceneCheck s;
    s.name = "edges";
    s.file = "scenes/edges.toml";
    s.tolerances = tolerating();
    s.outcome.sequenceLength = 3;
    for (int i = 0; i < 3; ++i) {
        FrameCheck f;
        f.frame = i;
        f.fileName = "frame_000" + std::to_string(i) + ".png";
        f.comparison.verdict = i == 0 ? Verdict::Exact : Verdict::Pass;
        f.comparison.antialiased = i == 0 ? 0 : 20 * i;  // 20 and 40
        s.outcome.frames.push_back(f);
    }
    const auto dir = test::scratchDirectory("report-antialiased");
    REQUIRE_FALSE(writeReports(dir.string(), {s}));
    const auto read = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string html = read(dir / "index.html");
    CHECK(html.find("antialiasing tolerate; 60 pixels in 2 frames forgiven as anti-aliasing") != std::string::npos);
    CHECK(html.find("40 more forgiven as anti-aliasing") != std::string::npos);  // the frame's own line
    const std::string junit = read(dir / "junit.xml");
    CHECK(junit.find("<system-out>pass: ") != std::string::npos);
    CHECK(junit.find("20 more forgiven as anti-aliasing</system-out>") != std::string::npos);
    CHECK(markdownSummary({s}).find("- edges: 60 pixels in 2 frames forgiven as anti-aliasing") != std::string::npos);
}
