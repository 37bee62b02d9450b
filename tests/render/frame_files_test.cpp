// Frame files as other programs see them: alpha that composites to what the
// GL drew, in every format that holds alpha; and files that are whole or
// absent, written only where they were asked for.
#include "test_files.hpp"
#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "render_test_support.hpp"
#include "versor/base/errors.hpp"
#include "versor/image/image_file.hpp"
#include "versor/render/render_job.hpp"
#include "versor/base/safe_files.hpp"
#include "text_checks.hpp"
#include "result_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

using versor::test::bytesOf;
using versor::test::listing;

namespace {
const std::atomic<bool> kNeverStop{false};

using versor::test::scratchDirectory;

// A cube of colour (47, 118, 178) in sRGB, turned so every edge is diagonal,
// with 4x multisampling: its edge pixels are partly covered.
std::string cubeOn(const std::string& background) {
    return "[output]\nsize = [64, 48]\nfps = 10\nframes = 2\nsamples = 4\nbackground = " + background +
           "\n[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.1843, 0.4627, 0.698]\n"
           "rotation = { euler = [30, 40, 10], order = \"XYZ\" }\n";
}

/// Renders frame 1 of `sceneText` into `dir` as `pattern` and returns the file's path.
std::string renderFrame(const std::string& sceneText, const fs::path& dir, const std::string& pattern) {
    const auto s = test::parseScene(sceneText);
    fs::create_directories(dir);
    render::RenderRequest r;
    r.outputDirectory = dir.string();
    std::string error;
    r.pattern = sequence::FramePattern::parse(pattern).value();
    r.frames = {1};
    r.size = {s.output.width, s.output.height, s.output.samples};
    r.software = "versor test";
    r.backend = test::backend();
    render::renderSequence(s, r, {}, kNeverStop);
    return (dir / r.pattern.fileName(1)).string();
}

/// A file outside the folder under test that nothing may write to.
fs::path victim(const fs::path& dir, const std::string& name) {
    const fs::path path = dir / name;
    std::ofstream(path) << "not versor's to write";
    return path;
}

// The CRC-32 of PNG chunks (ISO 3309, as the PNG specification gives it).
std::uint32_t crc32(std::string_view bytes) {
    std::uint32_t c = 0xffffffffu;
    for (const char b : bytes) {
        c ^= static_cast<unsigned char>(b);
        for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xffffffffu;
}

struct Pixels {
    int width = 0, height = 0, channels = 0;
    std::vector<float> values;  ///< top row first, 0..255
    float at(int x, int y, int c) const { return values[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)]; }
};

/// The file's pixels; `asStored` keeps alpha as the file holds it, otherwise
/// OpenImageIO premultiplies colour by alpha as it reads.
Pixels readPixels(const std::string& path, bool asStored) {
    OIIO::ImageSpec config;
    if (asStored) config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    REQUIRE_MESSAGE(in, OIIO::geterror());
    Pixels p{in->spec().width, in->spec().height, in->spec().nchannels, {}};
    p.values.resize(std::size_t(p.width) * std::size_t(p.height) * std::size_t(p.channels));
    REQUIRE(in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::FLOAT, p.values.data()));
    for (float& v : p.values) v *= 255;
    return p;
}
}  // namespace

TEST_CASE("a transparent PNG's straight colour composited over black is the frame rendered on black, edges included") {
    const fs::path dir = scratchDirectory("alpha-png");
    const Pixels clear = readPixels(renderFrame(cubeOn("[0, 0, 0, 0]"), dir / "clear", "frame_####.png"), true);
    const Pixels black = readPixels(renderFrame(cubeOn("[0, 0, 0]"), dir / "black", "frame_####.png"), true);
    REQUIRE(clear.channels == 4);
    REQUIRE(black.channels == 3);
    REQUIRE(clear.width == black.width);
    REQUIRE(clear.height == black.height);
    int edges = 0, wrong = 0;
    std::ostringstream worst;
    for (int y = 0; y < clear.height; ++y)
        for (int x = 0; x < clear.width; ++x) {
            const float a = clear.at(x, y, 3);
            if (a > 0 && a < 255) ++edges;
            for (int c = 0; c < 3; ++c) {
                // Straight colour over black: colour × alpha, in whole levels.
                const float over = std::round(clear.at(x, y, c) * a / 255);
                if (std::abs(over - black.at(x, y, c)) > 1) {
                    if (!wrong++)
                        worst << "pixel (" << x << ", " << y << ") channel " << c << ": file holds " << clear.at(x, y, c)
                              << " at alpha " << a << ", which over black is " << over << "; on black it is " << black.at(x, y, c);
                }
            }
        }
    INFO(worst.str());
    CHECK(edges > 40);  // the cube's outline, partly covered: the pixels this is about
    CHECK(wrong == 0);
}

TEST_CASE("every integer format that holds alpha, read premultiplied, gives the frame rendered on black") {
    const fs::path dir = scratchDirectory("alpha-formats");
    const Pixels black = readPixels(renderFrame(cubeOn("[0, 0, 0]"), dir / "black", "frame_####.png"), false);
    for (const char* extension : {"png", "tif", "tga"}) {
        CAPTURE(extension);
        const Pixels clear =
            readPixels(renderFrame(cubeOn("[0, 0, 0, 0]"), dir / extension, std::string("f_#.") + extension), false);
        REQUIRE(clear.channels == 4);
        float largest = 0;
        int edges = 0;
        for (int y = 0; y < clear.height; ++y)
            for (int x = 0; x < clear.width; ++x) {
                const float a = clear.at(x, y, 3);
                edges += a > 0.5f && a < 254.5f ? 1 : 0;
                for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(clear.at(x, y, c) - black.at(x, y, c)));
            }
        CHECK(edges > 40);
        CHECK(largest <= 1.0f);
    }
}

namespace {
// The sRGB transfer function inverted (IEC 61966-2-1), for a code 0..255.
double linearOf(double code) {
    const double c = code / 255;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
}  // namespace

TEST_CASE("OpenEXR frames hold linear light (the PNG's sRGB decoded), premultiplied, labelled Linear, and PNG says sRGB") {
    const fs::path dir = scratchDirectory("exr-linear");
    for (const char* background : {"[0.2, 0.3, 0.4]", "[0, 0, 0, 0]"}) {
        CAPTURE(background);
        const std::string tag = background[1] == '0' && background[2] == ',' ? "clear" : "opaque";
        const std::string png = renderFrame(cubeOn(background), dir / (tag + "-png"), "f_#.png");
        const std::string exr = renderFrame(cubeOn(background), dir / (tag + "-exr"), "f_#.exr");
        const Pixels p = readPixels(png, true), e = readPixels(exr, true);  // as stored: the EXR premultiplied, the PNG straight
        REQUIRE(e.channels == p.channels);
        REQUIRE(e.width == p.width);
        const bool alpha = p.channels == 4;
        double worst = 0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                const double a = alpha ? p.at(x, y, 3) / 255 : 1.0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(e.at(x, y, c) / 255 - linearOf(p.at(x, y, c)) * a));
                if (alpha) worst = std::max(worst, std::abs(e.at(x, y, 3) / 255 - a));
            }
        CHECK(worst <= 2e-7);  // float rounding of the decoded value, nothing 8-bit about it
        // The centre is the cube: an sRGB level like 205 gives 0.6104 there, not 205/255 = 0.8039.
        const double centre = e.at(p.width / 2, p.height / 2, 2) / 255;
        CHECK(std::abs(centre - linearOf(p.at(p.width / 2, p.height / 2, 2))) <= 2e-7);
        CHECK(std::abs(centre - p.at(p.width / 2, p.height / 2, 2) / 255) > 0.05);
        auto in = OIIO::ImageInput::open(exr);
        REQUIRE(in);
        CHECK(in->spec().format == OIIO::TypeDesc::FLOAT);
        CHECK(in->spec().get_string_attribute("oiio:ColorSpace") == "Linear");
        const std::string bytes = bytesOf(png);
        CHECK_CONTAINS(bytes, "sRGB");  // the PNG's sRGB chunk
        // Read back by versor (sheets, diffs), the EXR gives the PNG's values again.
        std::string error;
        const auto decoded = image::readImageFile(exr, image::FinalSymlink::Follow, image::ImageContent::Pixels);
        REQUIRE_MESSAGE(decoded, test::messageOf(decoded));
        double back = 0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                const std::size_t i = (std::size_t(y) * std::size_t(p.width) + std::size_t(x)) * std::size_t(p.channels);
                const double a = alpha ? p.at(x, y, 3) / 255 : 1.0;
                for (int c = 0; c < 3; ++c) back = std::max(back, std::abs(decoded->pixels[i + std::size_t(c)] - p.at(x, y, c) / 255 * a));
            }
        CHECK(back <= 1e-5);
    }
}

TEST_CASE("symlinks planted at the temporary names versor once used are never followed") {
    // versor named its temporary files after the frame and its process id,
    // and its output-folder probe after the process id alone: a symlink
    // planted at either name had versor overwrite the file it pointed to.
    const fs::path dir = scratchDirectory("planted-temporaries");
    const fs::path out = dir / "out";
    fs::create_directories(out);
    const std::string pid = std::to_string(::getpid());
    const fs::path frameTarget = victim(dir, "frame-victim"), probeTarget = victim(dir, "probe-victim");
    fs::create_symlink(frameTarget, out / (".frame_0001.png.versor-" + pid + ".tmp"));
    fs::create_symlink(probeTarget, out / (".versor-write-test-" + pid));
    CHECK(base::prepareOutputFolder(out, "output folder").ok());
    const std::string frame = renderFrame(cubeOn("[0, 0, 0]"), out, "frame_####.png");
    CHECK(bytesOf(frameTarget) == "not versor's to write");
    CHECK(bytesOf(probeTarget) == "not versor's to write");
    CHECK(fs::is_regular_file(fs::symlink_status(frame)));
}

TEST_CASE("replaceFile puts a new file in place of a symlink and leaves the symlink's target alone" * doctest::test_suite("without-gl")) {
    const fs::path dir = scratchDirectory("replace-symlink");
    const fs::path target = victim(dir, "target");
    fs::create_directories(dir / "folder");
    fs::create_symlink(target, dir / "folder" / "file.png");
    REQUIRE(base::replaceFile(dir / "folder" / "file.png", "new bytes").ok());
    CHECK(bytesOf(target) == "not versor's to write");
    CHECK(fs::is_regular_file(fs::symlink_status(dir / "folder" / "file.png")));
    CHECK(bytesOf(dir / "folder" / "file.png") == "new bytes");
    CHECK(listing(dir / "folder") == std::vector<std::string>{"file.png"});  // no temporary left behind
    // The permissions are what the umask leaves of 0666, as for any new file.
    const ::mode_t mask = ::umask(0);
    ::umask(mask);
    CHECK((fs::status(dir / "folder" / "file.png").permissions() & fs::perms::all) == (fs::perms(0666 & ~mask) & fs::perms::all));
}

TEST_CASE("the writer check says why a format will not do") {
    CHECK(image::canWrite(".png", true).ok());
    CHECK(image::canWrite(".jpg", false).ok());
    CHECK(test::failureOf(image::canWrite(".xyz", false)) == "no image writer for \".xyz\" files");
    CHECK(image::canWrite(".xyz", false).error().kind == base::Error::Kind::BadInput);
    CHECK_CONTAINS(test::failureOf(image::canWrite(".jpg", true)), "cannot hold alpha");
    // GIF holds opaque frames, but not a transparent background (its writer would make it opaque black).
    CHECK(image::canWrite(".gif", false).ok());
    CHECK_CONTAINS(test::failureOf(image::canWrite(".gif", true)), "\".gif\" files cannot hold alpha");
    CHECK_CONTAINS(test::failureOf(image::canWrite(".ppm", true)), "cannot hold alpha");
    CHECK_CONTAINS(test::failureOf(image::canWrite(".fits", false)), "cannot encode into memory");
    // renderSequence refuses such a request before it draws.
    const auto s = test::parseScene(cubeOn("[0, 0, 0, 0]"));
    render::RenderRequest r;
    const fs::path dir = scratchDirectory("writer-check");
    r.outputDirectory = dir.string();
    std::string error;
    r.pattern = sequence::FramePattern::parse("f_#.jpg").value();
    r.frames = {0};
    r.size = {64, 48, 1};
    r.backend = test::backend();
    CHECK_THROWS_WITH_AS(render::renderSequence(s, r, {}, kNeverStop), doctest::Contains("cannot hold alpha"),
                         base::UnsupportedRequest);
    CHECK(listing(dir).empty());
}

TEST_CASE("readImageFile reads pixels and metadata as stored, with straight alpha") {
    const fs::path dir = scratchDirectory("read-image");
    const std::string path = renderFrame(cubeOn("[0, 0, 0, 0]"), dir, "frame_####.png");
    std::string error;
    const auto image = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    REQUIRE_MESSAGE(image, test::messageOf(image));
    CHECK(image->width == 64);
    CHECK(image->height == 48);
    CHECK(image->channels == 4);
    CHECK(image->alphaChannel == 3);
    CHECK(image->straightAlpha);
    CHECK(image->textValue("Software") == "versor test");
    CHECK(image->textValue("versor:frame") == "1");
    const Pixels stored = readPixels(path, true);
    REQUIRE(image->pixels.size() == stored.values.size());
    for (std::size_t i = 0; i < stored.values.size(); ++i) CHECK_MESSAGE(image->pixels[i] * 255 == doctest::Approx(stored.values[i]), i);
    const auto header = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Header);
    REQUIRE(header);
    CHECK(header->pixels.empty());
    CHECK(header->width == 64);
}

TEST_CASE("readImageFile refuses symlinks where asked, damaged files and misnamed ones, with a reason each") {
    const fs::path dir = scratchDirectory("read-image-errors");
    const std::string path = renderFrame(cubeOn("[0, 0, 0]"), dir, "frame_####.png");
    std::string error;
    using image::FinalSymlink;
    using image::ImageContent;
    fs::create_symlink(path, dir / "link.png");
    error = test::failureOf(image::readImageFile((dir / "link.png").string(), FinalSymlink::Refuse, ImageContent::Verify));
    CHECK(error == (dir / "link.png").string() + " is a symlink; versor reads only the file itself there");
    CHECK(image::readImageFile((dir / "link.png").string(), FinalSymlink::Follow, ImageContent::Verify).ok());
    CHECK(image::isCompleteFrame(path, 64, 48, 3));
    CHECK_FALSE(image::isCompleteFrame((dir / "link.png").string(), 64, 48, 3));

    const std::string whole = bytesOf(path);
    std::ofstream(dir / "cut.png", std::ios::binary) << whole.substr(0, whole.size() - 40);
    error = test::failureOf(image::readImageFile((dir / "cut.png").string(), FinalSymlink::Refuse, ImageContent::Verify));
    CHECK(error.find("cannot read " + (dir / "cut.png").string() + ": ") == 0);
    CHECK(error.size() > ("cannot read " + (dir / "cut.png").string() + ": ").size());  // and a reason
    CHECK_FALSE(image::isCompleteFrame((dir / "cut.png").string(), 64, 48, 3));
    // A damaged file is the file's fault, a symlink refused too: bad input, not the system.
    CHECK(image::readImageFile((dir / "cut.png").string(), FinalSymlink::Refuse, ImageContent::Verify).error().kind ==
          base::Error::Kind::BadInput);
    CHECK(image::readImageFile((dir / "link.png").string(), FinalSymlink::Refuse, ImageContent::Verify).error().kind ==
          base::Error::Kind::BadInput);

    std::ofstream(dir / "frame.tif", std::ios::binary) << whole;  // a PNG named as a TIFF
    error = test::failureOf(image::readImageFile((dir / "frame.tif").string(), FinalSymlink::Refuse, ImageContent::Header));
    CHECK(error.find("cannot read " + (dir / "frame.tif").string() + ": ") == 0);
    std::ofstream(dir / "frame", std::ios::binary) << whole;
    error = test::failureOf(image::readImageFile((dir / "frame").string(), FinalSymlink::Refuse, ImageContent::Header));
    CHECK_CONTAINS(error, "without a file extension");
    fs::create_directories(dir / "folder.png");
    error = test::failureOf(image::readImageFile((dir / "folder.png").string(), FinalSymlink::Follow, ImageContent::Header));
    CHECK_CONTAINS(error, "is a folder");

    // A header that claims more pixels than any frame is refused before anything is allocated.
    std::string huge = whole;
    huge.replace(16, 8, std::string("\x00\x00\x80\x00\x00\x00\x80\x00", 8));  // IHDR: 32768 x 32768
    const std::uint32_t crc = crc32(std::string_view(huge).substr(12, 17));     // over "IHDR" and its 13 bytes
    for (int i = 0; i < 4; ++i) huge[std::size_t(29 + i)] = char((crc >> (24 - 8 * i)) & 0xff);
    std::ofstream(dir / "huge.png", std::ios::binary) << huge;
    error = test::failureOf(image::readImageFile((dir / "huge.png").string(), FinalSymlink::Refuse, ImageContent::Pixels));
    CHECK(error == "cannot read " + (dir / "huge.png").string() +
                       ": it claims 32768x32768 pixels of 3 channels; versor reads at most 67108864 pixels of 1 to 4 channels");
}

TEST_CASE("decodeImageFile decodes bytes in memory as readImageFile decodes their file") {
    const fs::path dir = scratchDirectory("decode-image");
    const std::string path = renderFrame(cubeOn("[0, 0, 0, 0]"), dir, "frame_####.png");
    std::string error;
    const auto fromFile = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    REQUIRE_MESSAGE(fromFile, test::messageOf(fromFile));
    const std::string bytes = bytesOf(path);
    const auto fromBytes = image::decodeImageFile(bytes, "golden.png", image::ImageContent::Pixels);
    REQUIRE_MESSAGE(fromBytes, test::messageOf(fromBytes));
    CHECK(fromBytes->width == fromFile->width);
    CHECK(fromBytes->channels == fromFile->channels);
    CHECK(fromBytes->pixels == fromFile->pixels);
    CHECK(fromBytes->text == fromFile->text);

    error = test::failureOf(image::decodeImageFile(bytes.substr(0, 60), "golden.png", image::ImageContent::Pixels));
    CHECK(error.find("cannot read golden.png: ") == 0);
    error = test::failureOf(image::decodeImageFile(bytes, "golden", image::ImageContent::Header));
    CHECK_CONTAINS(error, "without a file extension");
}

