// Reports that stay small: a passing frame is a thumbnail linking to its file
// beside the report, a failing one is embedded whole; a suite of 100 scenes
// of 1080p frames makes a page under 20 MB; JUnit's cases carry the scene
// file, the frame and the time.
#include <doctest/doctest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "test_files.hpp"
#include "text_checks.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/regression/report.hpp"

using namespace versor;
using namespace versor::regression;
namespace fs = std::filesystem;

namespace {
using versor::test::scratchDirectory;

std::string base64Decoded(std::string_view text) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::uint32_t bits = 0;
    int count = 0;
    for (const char c : text) {
        if (c == '=') break;
        const auto at = alphabet.find(c);
        if (at == std::string::npos) return "not base64";
        bits = (bits << 6) | std::uint32_t(at);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out += char((bits >> count) & 0xff);
        }
    }
    return out;
}

/// The images embedded in the page, in order: the bytes of each data: URI.
std::vector<std::string> embedded(const std::string& html) {
    std::vector<std::string> images;
    const std::string prefix = "src=\"data:image/png;base64,";
    for (std::size_t at = html.find(prefix); at != std::string::npos; at = html.find(prefix, at + 1)) {
        const std::size_t begin = at + prefix.size(), end = html.find('"', begin);
        images.push_back(base64Decoded(std::string_view(html).substr(begin, end - begin)));
    }
    return images;
}

std::string fileBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writePng(const fs::path& path, const image::Image& picture) {
    const auto bytes = image::encodePng(path.string(), picture, {}, {});
    REQUIRE(bytes);
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes->data()), std::streamsize(bytes->size()));
}

/// An RGB image whose pixel (x, y), counted from the top, is colour(x, y).
template <class Colour>
image::Image imageOf(int width, int height, Colour colour) {
    image::Image picture;
    picture.width = width;
    picture.height = height;
    picture.channels = 3;
    picture.pixels.resize(picture.byteCount());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::array<std::uint8_t, 3> c = colour(x, y);
            std::uint8_t* p = picture.pixels.data() + std::size_t(height - 1 - y) * picture.rowBytes() + std::size_t(x) * 3;
            std::copy(c.begin(), c.end(), p);
        }
    return picture;
}

FrameCheck frameAt(std::int64_t frame, const fs::path& golden, const fs::path& actual, const fs::path& diff, bool fails) {
    FrameCheck f;
    f.frame = frame;
    f.fileName = actual.filename().string();
    f.goldenPath = golden.string();
    f.actualPath = actual.string();
    if (fails) f.diffPath = diff.string();
    f.comparison.verdict = fails ? Verdict::Fail : Verdict::Exact;
    f.comparison.maxError = fails ? 0.5 : 0;
    f.comparison.compared = 100;
    return f;
}
}  // namespace

TEST_CASE("a passing frame is a thumbnail, each pixel the mean of its block, linking to its file beside the report") {
    const fs::path report = scratchDirectory("report-thumbnail");
    // 330 x 200: the smallest whole step that fits 160 pixels is 3, giving 110 x 67 (the last row of blocks cut short).
    const auto colour = [](int x, int y) {
        return std::array<std::uint8_t, 3>{std::uint8_t((x * 7 + y * 13) % 256), std::uint8_t(x % 256), std::uint8_t(y)};
    };
    const fs::path actual = report / "actual" / "frame_0000.png", golden = report / "golden_0000.png";
    writePng(actual, imageOf(330, 200, colour));
    writePng(golden, imageOf(330, 200, colour));
    writePng(report / "actual" / "frame_0001.png", imageOf(330, 200, colour));
    writePng(report / "diff" / "frame_0001.png", imageOf(330, 200, [](int, int) { return std::array<std::uint8_t, 3>{9, 9, 9}; }));
    SceneCheck scene;
    scene.name = "thumbs";
    scene.file = "scenes/thumbs.toml";
    scene.outcome.sequenceLength = 2;
    scene.outcome.frames = {frameAt(0, golden, actual, {}, false),
                            frameAt(1, golden, report / "actual" / "frame_0001.png", report / "diff" / "frame_0001.png", true)};
    REQUIRE_FALSE(writeReports(report.string(), {scene}));
    const std::string html = test::bytesOf(report / "index.html");
    const std::string passing = html.substr(html.find("<section id=\"frame-0\""), html.find("<section id=\"frame-1\"") - html.find("<section id=\"frame-0\""));
    CHECK_CONTAINS(passing, "<a href=\"actual/frame_0000.png\">full size</a>");
    CHECK_CONTAINS(passing, "data-full=\"actual/frame_0000.png\"");
    CHECK_NOT_CONTAINS(passing, "<details");
    const auto images = embedded(passing);
    REQUIRE(images.size() == 1);
    const auto thumb = image::decodePng(images[0], "thumbnail.png", image::ImageContent::Pixels);
    REQUIRE(thumb);
    CHECK(thumb->width == 110);
    CHECK(thumb->height == 67);
    int worst = 0;
    for (int ty = 0; ty < 67; ++ty)
        for (int tx = 0; tx < 110; ++tx) {
            double sum[3] = {0, 0, 0};
            int n = 0;
            for (int y = 3 * ty; y < std::min(200, 3 * ty + 3); ++y)
                for (int x = 3 * tx; x < 3 * tx + 3; ++x, ++n)
                    for (int c = 0; c < 3; ++c) sum[c] += colour(x, y)[std::size_t(c)];
            for (int c = 0; c < 3; ++c) {
                const int expected = int(std::lround(sum[c] / n));
                const int got = int(std::lround(thumb->pixels[(std::size_t(ty) * 110 + std::size_t(tx)) * 3 + std::size_t(c)] * 255));
                worst = std::max(worst, std::abs(expected - got));
            }
        }
    CHECK(worst == 0);

    // The failing frame: golden, actual and difference each embedded whole, once.
    const std::string failing = html.substr(html.find("<section id=\"frame-1\""));
    const auto whole = embedded(failing);
    REQUIRE(whole.size() == 3);
    CHECK(whole[0] == fileBytes(golden));
    CHECK(whole[1] == fileBytes(report / "actual" / "frame_0001.png"));
    CHECK(whole[2] == fileBytes(report / "diff" / "frame_0001.png"));
    CHECK_CONTAINS(failing, "data-same=\"golden\"");
    CHECK_CONTAINS(failing, "class=\"side-by-side\"");

    // --report-images all: the passing frame whole too, folded away.
    REQUIRE_FALSE(writeReports(report.string(), {scene}, "", ReportImages::All));
    const std::string all = test::bytesOf(report / "index.html");
    const std::string allPassing = all.substr(all.find("<section id=\"frame-0\""), all.find("<section id=\"frame-1\"") - all.find("<section id=\"frame-0\""));
    CHECK_CONTAINS(allPassing, "<details class=\"passing-images\">");
    const auto full = embedded(allPassing);
    REQUIRE(full.size() == 2);
    CHECK(full[0] == fileBytes(golden));
    CHECK(full[1] == fileBytes(actual));

    CHECK(parseReportImages("failed") == ReportImages::Failed);
    CHECK(parseReportImages("all") == ReportImages::All);
    CHECK_FALSE(parseReportImages("passed"));
}

TEST_CASE("the report of 100 scenes of 1080p frames, every failure at full size, is under 20 MB") {
    const fs::path dir = scratchDirectory("report-size");
    // Frames that compress no better than the example scene that compresses
    // worst (turntable: its floor), so the bound holds for real frames.
    const fs::path reference = fs::path(VERSOR_GOLDEN_DIR) / "turntable" / "frame_0000.png";
    const double referenceBytesPerPixel = double(fs::file_size(reference)) / (480.0 * 360.0);
    // A flat background, a smooth floor, and a band of fine texture.
    const auto frame = [](unsigned seed) {
        std::mt19937 random(seed);
        return imageOf(1920, 1080, [&](int x, int y) {
            if (y < 400) return std::array<std::uint8_t, 3>{40, 44, 52};
            const auto grain = std::uint8_t(random() % 8);
            const bool band = y > 560 && y < 1060;
            return std::array<std::uint8_t, 3>{std::uint8_t(90 + (x / 64 + y / 64) % 2 * 60 + (band ? grain : 0)),
                                               std::uint8_t(80 + y / 8), std::uint8_t(70 + (band ? grain * 2 : 0))};
        });
    };
    const int scenes = 100, framesPerScene = 4, failingEvery = 20;  // 5 failing frames, each three whole images
    const fs::path shared = dir / "passing" / "frame.png";
    writePng(shared, frame(1));
    const double bytesPerPixel = double(fs::file_size(shared)) / (1920.0 * 1080.0);
    CAPTURE(bytesPerPixel);
    CAPTURE(referenceBytesPerPixel);
    REQUIRE(bytesPerPixel >= referenceBytesPerPixel);

    std::vector<SceneCheck> suite;
    std::vector<fs::path> failingFiles;
    for (int s = 0; s < scenes; ++s) {
        SceneCheck scene;
        scene.name = "scene" + std::to_string(s);
        scene.file = "scenes/" + scene.name + ".toml";
        scene.outcome.sequenceLength = framesPerScene;
        for (int f = 0; f < framesPerScene; ++f) {
            const bool fails = f == 1 && s % failingEvery == 0;
            if (!fails) {
                scene.outcome.frames.push_back(frameAt(f, shared, shared, {}, false));
                continue;
            }
            const fs::path base = dir / scene.name;
            writePng(base / "golden.png", frame(unsigned(10 + s)));
            writePng(base / "actual.png", frame(unsigned(1000 + s)));
            writePng(base / "diff.png", frame(unsigned(2000 + s)));
            failingFiles.insert(failingFiles.end(), {base / "golden.png", base / "actual.png", base / "diff.png"});
            scene.outcome.frames.push_back(frameAt(f, base / "golden.png", base / "actual.png", base / "diff.png", true));
        }
        suite.push_back(std::move(scene));
    }
    const auto start = std::chrono::steady_clock::now();
    REQUIRE_FALSE(writeReports((dir / "report").string(), suite));
    MESSAGE("writeReports took " << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s");
    const auto size = fs::file_size(dir / "report" / "index.html");
    MESSAGE("index.html: " << size << " bytes; a 1080p frame here is " << fs::file_size(shared) << " bytes");
    CHECK(size < 20u * 1000 * 1000);
    // Every failure whole, every passing frame a thumbnail.
    const std::string html = test::bytesOf(dir / "report" / "index.html");
    const auto images = embedded(html);
    std::size_t whole = 0;
    for (const fs::path& f : failingFiles) whole += std::count(images.begin(), images.end(), fileBytes(f)) == 1 ? 1 : 0;
    CHECK(whole == failingFiles.size());
    CHECK(images.size() == failingFiles.size() + std::size_t(scenes * framesPerScene) - failingFiles.size() / 3);
}

TEST_CASE("JUnit test cases carry the scene file, its line, the frame and the time") {
    SceneCheck scene;
    scene.name = "spin";
    scene.file = "scenes/spin & co.toml";
    scene.line = 1;
    scene.outcome.sequenceLength = 10;
    FrameCheck pass = frameAt(3, "g.png", "a.png", {}, false), fail = frameAt(7, "g.png", "a.png", "d.png", true);
    pass.fileName = "frame_0003.png";
    fail.fileName = "frame_0007.png";
    pass.seconds = 0.25;
    fail.seconds = 1.5;
    scene.outcome.frames = {pass, fail};
    const std::string junit = junitXml({scene});
    CHECK_CONTAINS(junit, "<testcase classname=\"versor.check.spin\" name=\"frame 3 (frame_0003.png)\" file=\"scenes/spin &amp; co.toml\" "
                          "line=\"1\" time=\"0.250\">\n      <properties><property name=\"frame\" value=\"3\"/></properties>\n    </testcase>");
    CHECK_CONTAINS(junit, "name=\"frame 7 (frame_0007.png)\" file=\"scenes/spin &amp; co.toml\" line=\"1\" time=\"1.500\">\n      "
                          "<properties><property name=\"frame\" value=\"7\"/></properties>\n      <failure message=\"");

    // A scene that did not load is a case at the line of its first error.
    SceneCheck broken;
    broken.name = "broken";
    broken.file = "scenes/broken.toml";
    broken.line = 5;
    broken.problem = "scenes/broken.toml:5:1: error: mesh: unknown";
    CHECK_CONTAINS(junitXml({broken}), "<testcase classname=\"versor.check.broken\" name=\"load\" file=\"scenes/broken.toml\" line=\"5\">");
}
