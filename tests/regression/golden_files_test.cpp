// Goldens and reports on disk: written only by rename inside their own
// folders, read only as the files there, and transparent goldens compared
// as they look.
#include "test_files.hpp"
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cube_check.hpp"
#include "render_test_support.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/image_compare.hpp"
#include "versor/regression/report.hpp"
#include "versor/base/errors.hpp"
#include "text_checks.hpp"

using namespace versor;
using namespace versor::regression;
namespace fs = std::filesystem;

using versor::test::bytesOf;
using versor::test::listing;

namespace {
using versor::test::scratchDirectory;

constexpr int kCubeWidth = 48, kCubeHeight = 36;
std::string cubeScene(double degrees) { return test::cubeScene(degrees, kCubeWidth, kCubeHeight); }
CheckRequest checkRequest(const fs::path& golden, UpdateMode update = UpdateMode::None) {
    return test::cubeCheckRequest(golden, kCubeWidth, kCubeHeight, update);
}

/// True when `text` is UTF-8 (strictly: no overlong forms, no surrogates)
/// of characters XML 1.0 allows (its Char production); `bad` is the offset
/// of the first that is not.
bool isXmlText(const std::string& text, std::size_t& bad) {
    for (std::size_t i = 0; i < text.size();) {
        bad = i;
        const auto b = static_cast<unsigned char>(text[i]);
        std::size_t n = b < 0x80 ? 1 : (b & 0xe0) == 0xc0 ? 2 : (b & 0xf0) == 0xe0 ? 3 : (b & 0xf8) == 0xf0 ? 4 : 0;
        if (n == 0 || i + n > text.size()) return false;
        char32_t c = n == 1 ? b : n == 2 ? b & 0x1f : n == 3 ? b & 0x0f : b & 0x07;
        for (std::size_t k = 1; k < n; ++k) {
            const auto next = static_cast<unsigned char>(text[i + k]);
            if ((next & 0xc0) != 0x80) return false;
            c = (c << 6) | (next & 0x3f);
        }
        const char32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (c < smallest[n]) return false;  // overlong
        const bool allowed = c == 0x9 || c == 0xa || c == 0xd || (c >= 0x20 && c <= 0xd7ff) || (c >= 0xe000 && c <= 0xfffd) ||
                             (c >= 0x10000 && c <= 0x10ffff);
        if (!allowed) return false;
        i += n;
    }
    return true;
}

/// C0 controls but newline, DEL, and C1 controls as UTF-8 (U+0080 to U+009F).
bool hasControlBytes(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto b = static_cast<unsigned char>(text[i]);
        if ((b < 0x20 && b != '\n') || b == 0x7f) return true;
        if (b == 0xc2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9f) return true;
    }
    return false;
}

/// 200 characters of base64 from the middle of `bytes`, where two PNGs of
/// different pictures differ, to look for a file embedded in a report.
std::string base64Middle(const std::string& bytes) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v = (std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16) |
                                (std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                                std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
        for (int k = 0; k < 4; ++k) out += kAlphabet[(v >> (18 - 6 * k)) & 63];
    }
    return out.substr(out.size() / 8 * 4, 200);
}
}  // namespace

TEST_CASE("--update changed replaces a golden that is a symlink, and leaves what it points to alone") {
    const fs::path dir = scratchDirectory("golden-symlink");
    const fs::path golden = dir / "golden";
    REQUIRE(runCheck(test::parseScene(cubeScene(60)), checkRequest(golden, UpdateMode::Missing)).written.size() == 4);
    // Outside the golden folder, an image a symlink in it points to.
    runCheck(test::parseScene(cubeScene(75)), checkRequest(dir / "elsewhere", UpdateMode::Missing));
    const fs::path outside = dir / "elsewhere" / "frame_0001.png";
    const std::string before = bytesOf(outside);
    fs::remove(golden / "frame_0001.png");
    fs::create_symlink(outside, golden / "frame_0001.png");

    const CheckOutcome checked = runCheck(test::parseScene(cubeScene(60)), checkRequest(golden));
    REQUIRE(checked.frames.size() == 4);
    CHECK(checked.frames[1].comparison.verdict == Verdict::Unreadable);  // read only as the file itself
    CHECK_CONTAINS(checked.frames[1].comparison.message, "is a symlink");

    const CheckOutcome changed = runCheck(test::parseScene(cubeScene(60)), checkRequest(golden, UpdateMode::Changed));
    CHECK(changed.written == std::vector<std::string>{(golden / "frame_0001.png").string()});
    CHECK(bytesOf(outside) == before);
    CHECK(fs::is_regular_file(fs::symlink_status(golden / "frame_0001.png")));
    CHECK(runCheck(test::parseScene(cubeScene(60)), checkRequest(golden)).allPassed());
    CHECK(listing(golden) == std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png", "versor-goldens.txt"});
}

TEST_CASE("a golden folder that is a symlink gets its goldens by rename inside the folder it names") {
    const fs::path dir = scratchDirectory("golden-folder-symlink");
    fs::create_directories(dir / "real");
    fs::create_directory_symlink(dir / "real", dir / "golden");
    REQUIRE(runCheck(test::parseScene(cubeScene(60)), checkRequest(dir / "golden", UpdateMode::Missing)).written.size() == 4);
    CHECK(listing(dir / "real") == std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png", "versor-goldens.txt"});
    for (const auto& name : listing(dir / "real")) CHECK(fs::is_regular_file(fs::symlink_status(dir / "real" / name)));
    CHECK(fs::is_symlink(fs::symlink_status(dir / "golden")));
    CHECK(runCheck(test::parseScene(cubeScene(60)), checkRequest(dir / "golden")).allPassed());
}

TEST_CASE("a golden folder or report folder that is a file is bad input, before anything is drawn") {
    const fs::path dir = scratchDirectory("golden-folder-file");
    std::ofstream(dir / "a-file") << "x";
    const auto scene = test::parseScene(cubeScene(60));
    CHECK_THROWS_WITH_AS(runCheck(scene, checkRequest(dir / "a-file", UpdateMode::Missing)),
                         doctest::Contains("the golden folder"), base::UnsupportedRequest);
    auto request = checkRequest(dir / "golden", UpdateMode::Missing);
    request.reportDirectory = (dir / "a-file").string();
    CHECK_THROWS_WITH_AS(runCheck(scene, request), doctest::Contains("is a file, not a folder"), base::UnsupportedRequest);
    CHECK(bytesOf(dir / "a-file") == "x");
}

TEST_CASE("the report replaces symlinks planted at its file names and embeds no golden that is a symlink") {
    const fs::path dir = scratchDirectory("report-symlinks");
    const fs::path golden = dir / "golden", report = dir / "report";
    runCheck(test::parseScene(cubeScene(60)), checkRequest(golden, UpdateMode::Missing));
    runCheck(test::parseScene(cubeScene(75)), checkRequest(dir / "elsewhere", UpdateMode::Missing));
    const fs::path outside = dir / "elsewhere" / "frame_0002.png";
    fs::remove(golden / "frame_0002.png");
    fs::create_symlink(outside, golden / "frame_0002.png");
    fs::create_directories(report);
    std::ofstream(dir / "victim") << "not versor's to write";
    fs::create_symlink(dir / "victim", report / "index.html");
    fs::create_symlink(dir / "victim", report / "junit.xml");

    auto request = checkRequest(golden);
    request.reportDirectory = report.string();
    SceneCheck scene;
    scene.name = "cube";
    scene.outcome = runCheck(test::parseScene(cubeScene(60)), request);
    scene.tolerances = request.tolerances;
    // Every frame embedded whole, passing ones too: the golden that is a symlink alone is left out.
    REQUIRE_FALSE(writeReports(report.string(), {scene}, "", ReportImages::All));
    CHECK(bytesOf(dir / "victim") == "not versor's to write");
    CHECK(fs::is_regular_file(fs::symlink_status(report / "index.html")));
    CHECK(fs::is_regular_file(fs::symlink_status(report / "junit.xml")));
    const std::string html = bytesOf(report / "index.html");
    CHECK_CONTAINS(html, "<section id=\"frame-2\" class=\"fail\">");
    CHECK_NOT_CONTAINS(html, base64Middle(bytesOf(outside)));  // the file outside is not in the page
    CHECK_CONTAINS(html, base64Middle(bytesOf(golden / "frame_0001.png")));
}

TEST_CASE("transparent images compare as they look over black: exact only for the same stored pixels") {
    const fs::path dir = scratchDirectory("compare-alpha");
    // Straight RGBA as PNG holds it: a half-covered edge pixel and a fully transparent one.
    const auto write = [&](const std::string& name, float hiddenRed) {
        OIIO::ImageSpec spec(8, 8, 4, OIIO::TypeDesc::FLOAT);
        spec.alpha_channel = 3;
        spec.attribute("oiio:UnassociatedAlpha", 1);
        OIIO::ImageBuf image(spec);
        const float opaque[4] = {0.8f, 0.5f, 0.3f, 1.0f};
        OIIO::ImageBufAlgo::fill(image, opaque);
        const float edge[4] = {0.8f, 0.5f, 0.3f, 0.5f}, hidden[4] = {hiddenRed, 0.0f, 0.0f, 0.0f};
        image.setpixel(3, 3, edge, 4);
        image.setpixel(5, 5, hidden, 4);
        REQUIRE(image.write((dir / name).string(), OIIO::TypeDesc::UINT8));
        return (dir / name).string();
    };
    const std::string a = write("a.png", 0.0f), b = write("b.png", 1.0f), again = write("again.png", 0.0f);
    CHECK(compareFiles(a, again, {}).verdict == Verdict::Exact);
    // Colour under alpha 0 is stored but cannot be seen: not exact, and no error.
    const Comparison hidden = compareFiles(a, b, {});
    CHECK(hidden.verdict == Verdict::Pass);
    CHECK(hidden.maxError == 0);
    std::string error;
    const auto image = image::readImageFile(a, image::FinalSymlink::Follow, image::ImageContent::Pixels);
    REQUIRE(image);
    CHECK(image->straightAlpha);
    CHECK(image->pixels[(3 * 8 + 3) * 4] == doctest::Approx(0.8).epsilon(0.01));  // as stored, not multiplied by alpha
}

TEST_CASE("metadata from a golden reaches the terminal, the HTML and the JUnit XML only as printable, valid text") {
    const fs::path dir = scratchDirectory("hostile-metadata");
    const fs::path golden = dir / "golden", report = dir / "report";
    runCheck(test::parseScene(cubeScene(60)), checkRequest(golden, UpdateMode::Missing));
    // Frame 1's golden: another rotation, and metadata with a terminal escape, C0 and C1 controls,
    // bytes that are not UTF-8, a character XML forbids, and markup.
    runCheck(test::parseScene(cubeScene(64)), checkRequest(dir / "other", UpdateMode::Missing));
    const std::string hostile = "Mesa \x1b]0;owned\x07\x1b[2J\x01\x02 \xff\xfe \xc2\x9b" "31m \xef\xbf\xbe </failure><script>alert(1)</script> \xe2\x9c\x93";
    OIIO::ImageBuf image((dir / "other" / "frame_0001.png").string());
    REQUIRE(image.read());
    image.specmod().attribute("versor:gl_version", hostile);
    image.specmod().attribute("Software", std::string(5000, 'v') + "\x1b[0m");
    REQUIRE(image.write((golden / "frame_0001.png").string()));
    REQUIRE_CONTAINS(environmentOf((golden / "frame_0001.png").string()).glVersion, "\\x1b]0;owned");

    auto request = checkRequest(golden);
    request.reportDirectory = report.string();
    const CheckOutcome outcome = runCheck(test::parseScene(cubeScene(60)), request);
    REQUIRE_FALSE(outcome.frames[1].passed());
    const auto note = outcome.environmentNote();
    REQUIRE(note);
    std::size_t bad = 0;
    CHECK_FALSE(hasControlBytes(*note));  // what versor check prints on the terminal
    CHECK_MESSAGE(isXmlText(*note, bad), "at byte " << bad);
    CHECK_CONTAINS(*note, "\\x1b[2J\\x01\\x02 \\xff\\xfe \\xc2\\x9b31m \\xef\\xbf\\xbe");
    CHECK_CONTAINS(*note, "\xe2\x9c\x93");
    CHECK(note->size() < 1000);  // and not 5000 bytes of it
    REQUIRE_FALSE(writeReports(report.string(), "cube \x01\xff<b>", outcome, request.tolerances));

    for (const char* name : {"junit.xml", "index.html"}) {
        CAPTURE(name);
        const std::string text = bytesOf(report / name);
        CHECK_MESSAGE(isXmlText(text, bad), "at byte " << bad << ": " << text.substr(bad > 20 ? bad - 20 : 0, 60));
        CHECK_FALSE(hasControlBytes(text));
        CHECK_NOT_CONTAINS(text, "<script>alert");
        CHECK_CONTAINS(text, "&lt;/failure&gt;&lt;script&gt;");
        CHECK_CONTAINS(text, "\xe2\x9c\x93");  // valid UTF-8 stays as it was
        CHECK_CONTAINS(text, "cube \\x01\\xff&lt;b&gt;");
    }
    const std::string junit = bytesOf(report / "junit.xml");
    CHECK_CONTAINS(junit, "<testsuite name=\"cube \\x01\\xff&lt;b&gt;\" tests=\"4\" failures=\"1\">");
}
