// versor's own PNG reader and writer (image/png_codec.hpp) against
// OpenImageIO's, which wrote every golden and every frame before them: the
// same pixels and text through either reader, whichever wrote the file; and
// hostile files refused with a sentence, within bounds.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "heap_peak.hpp"
#include "result_checks.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"
#include "versor/base/limits.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/sequence/frame_inspection.hpp"
#include "versor/sequence/render_stamp.hpp"

namespace fs = std::filesystem;
using namespace versor;
using image::ImageContent;
using image::ImageFile;
using namespace std::string_literals;

namespace {

std::string text(const std::vector<unsigned char>& bytes) { return std::string(bytes.begin(), bytes.end()); }

// OpenImageIO's reader: the tests link versor::oiio, so the table is its functions.
base::Result<ImageFile> oiioDecode(const std::string& bytes, const std::string& name, ImageContent content) {
    return image::imageLibrary().decode(bytes, name, content);
}

// What both readers must agree on, field by field, with the first differing pixel named.
void checkSameImage(const ImageFile& ours, const ImageFile& theirs) {
    CHECK(ours.width == theirs.width);
    CHECK(ours.height == theirs.height);
    CHECK(ours.channels == theirs.channels);
    CHECK(ours.alphaChannel == theirs.alphaChannel);
    CHECK(ours.straightAlpha == theirs.straightAlpha);
    REQUIRE(ours.pixels.size() == theirs.pixels.size());
    std::size_t differing = 0, first = 0;
    for (std::size_t i = 0; i < ours.pixels.size(); ++i)
        if (ours.pixels[i] != theirs.pixels[i] && differing++ == 0) first = i;
    INFO("first differing value " << first << ": " << (differing ? ours.pixels[first] : 0.f) << " against "
                                  << (differing ? theirs.pixels[first] : 0.f));
    CHECK(differing == 0);
}

// A frame of flat areas, gradients and noise, like a render with a textured object.
image::Image testFrame(int width, int height, bool alpha, unsigned seed) {
    image::Image frame{width, height, alpha, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 4)};
    std::mt19937 random(seed);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            std::uint8_t* p = frame.pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
            const bool noisy = x > width / 2;
            for (int c = 0; c < 4; ++c) p[c] = noisy ? std::uint8_t(random()) : std::uint8_t(x * 3 + y * (c + 1));
            if (!alpha) p[3] = 255;
        }
    return frame;
}

// The frame's own bytes, top row first, as a reader's 0..1 values must round back to them.
void checkPixelsOf(const ImageFile& read, const image::Image& frame) {
    REQUIRE(read.width == frame.width);
    REQUIRE(read.height == frame.height);
    REQUIRE(read.channels == frame.fileChannels());
    std::size_t wrong = 0;
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            for (int c = 0; c < read.channels; ++c) {
                const float v = read.pixels[(std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * std::size_t(read.channels) +
                                            std::size_t(c)];
                if (std::lround(v * 255) != frame.pixelFromTop(x, y)[c]) ++wrong;
            }
    CHECK(wrong == 0);
}

const image::FrameMetadata kMetadata{{{"Software", "versor 0.1.0"},
                                      {"versor:scene", "scènes/hierarchy.toml"},  // UTF-8, as a file name may be
                                      {"versor:gl_renderer", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                                      {"versor:stamp", "versor-stamp/1 scene=0123 files=4567; a=b"},
                                      {"versor:frame", "20"},
                                      {"versor:time", "0.66666666666666663"}}};

// ---- PNG files built by hand (ISO/IEC 15948), independent of both writers ----

std::uint32_t crc32(const std::string& bytes) {  // clause 5.5 and Annex D
    std::uint32_t crc = 0xffffffffu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xffffffffu;
}
std::string be32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }
std::string chunk(const std::string& type, const std::string& data) { return be32(std::uint32_t(data.size())) + type + data + be32(crc32(type + data)); }
// A zlib stream of stored (uncompressed) blocks (RFC 1950, RFC 1951 3.2.4).
std::string zlibStored(const std::string& data) {
    std::string out = "\x78\x01";
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, data.size() - at);
        out += char(at + n == data.size() ? 1 : 0);
        out += {char(n & 0xff), char(n >> 8), char(~n & 0xff), char((~n >> 8) & 0xff)};
        out += data.substr(at, n);
        at += n;
    } while (at < data.size());
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : data) a = (a + c) % 65521, b = (b + a) % 65521;
    return out + be32(b << 16 | a);
}
const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
std::string ihdr(std::uint32_t w, std::uint32_t h, int depth, int colourType) {
    return chunk("IHDR", be32(w) + be32(h) + char(depth) + char(colourType) + std::string(3, '\0'));
}
// A whole file: `rows` are the unfiltered scanlines (each gets filter type 0).
std::string pngFile(std::uint32_t w, std::uint32_t h, int depth, int colourType, const std::vector<std::string>& rows,
                    const std::string& extra = "") {
    std::string data;
    for (const std::string& row : rows) data += '\0' + row;
    return kSignature + ihdr(w, h, depth, colourType) + extra + chunk("IDAT", zlibStored(data)) + chunk("IEND", "");
}

}  // namespace

TEST_CASE("every golden decodes to the same pixels and text through versor's PNG reader as through OpenImageIO's") {
    int goldens = 0;
    for (const auto& entry : fs::recursive_directory_iterator(VERSOR_GOLDEN_DIR)) {
        if (entry.path().extension() != ".png") continue;
        ++goldens;
        const std::string name = entry.path().string();
        INFO(name);
        const std::string bytes = test::bytesOf(entry.path());
        const auto ours = image::decodePng(bytes, name, ImageContent::Pixels);
        const auto theirs = oiioDecode(bytes, name, ImageContent::Pixels);
        REQUIRE_MESSAGE(ours.ok(), test::messageOf(ours));
        REQUIRE(theirs.ok());
        checkSameImage(*ours, *theirs);
        // Every text chunk reads back the same through both, and OpenImageIO's
        // versor keys and Software are all there.
        REQUIRE_FALSE(ours->text.empty());
        for (const auto& [key, value] : ours->text) CHECK(theirs->textValue(key) == value);
        for (const auto& [key, value] : theirs->text)
            if (key.rfind("versor:", 0) == 0 || key == "Software") CHECK(ours->textValue(key) == value);
        CHECK(image::decodePng(bytes, name, ImageContent::Verify).ok());
    }
    CHECK(goldens >= 40);
}

TEST_CASE("PNG that versor writes reads back exactly through both readers, for every filter and level") {
    using image::PngFilter;
    for (const bool alpha : {false, true})
        for (const PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average, PngFilter::Paeth,
                                       PngFilter::Adaptive})
            for (const int level : {0, 1, 3, 6, 9}) {
                INFO("alpha " << alpha << ", filter " << int(filter) << ", level " << level);
                const image::Image frame = testFrame(67, 23, alpha, unsigned(level) + 10u * unsigned(filter));
                const auto bytes = image::encodePng("f.png", frame, kMetadata, {level, filter});
                REQUIRE(bytes.ok());
                const std::string file = text(*bytes);
                const auto ours = image::decodePng(file, "f.png", ImageContent::Pixels);
                const auto theirs = oiioDecode(file, "f.png", ImageContent::Pixels);
                REQUIRE_MESSAGE(ours.ok(), test::messageOf(ours));
                REQUIRE_MESSAGE(theirs.ok(), test::messageOf(theirs));
                checkPixelsOf(*ours, frame);
                checkSameImage(*ours, *theirs);
                CHECK(ours->alphaChannel == (alpha ? 3 : -1));
                for (const auto& [key, value] : kMetadata.text) {
                    CHECK(ours->textValue(key) == value);
                    CHECK(theirs->textValue(key) == value);
                }
            }
}

TEST_CASE("a frame OpenImageIO wrote reads, verifies and resumes through versor's reader") {
    const image::Image frame = testFrame(40, 30, false, 7);
    sequence::RenderStamp stamp{std::string(32, 'a'), std::string(32, 'b'), std::string(32, 'c'), std::string(32, 'd'),
                                std::string(32, 'e')};
    image::FrameMetadata metadata = kMetadata;
    for (auto& [key, value] : metadata.text)
        if (key == sequence::kStampAttribute) value = stamp.text();
    const auto bytes = image::imageLibrary().encode("old.png", frame, metadata, {6, image::PngFilter::Adaptive});
    REQUIRE(bytes.ok());
    const auto ours = image::decodePng(text(*bytes), "old.png", ImageContent::Pixels);
    REQUIRE_MESSAGE(ours.ok(), test::messageOf(ours));
    checkPixelsOf(*ours, frame);
    for (const auto& [key, value] : metadata.text) CHECK(ours->textValue(key) == value);
    // What `versor verify` and `render --resume` read of a frame on disk.
    const fs::path dir = fs::path(VERSOR_TEST_OUTPUT_DIR) / "png-codec-old-writer";
    fs::create_directories(dir);
    const fs::path path = dir / "frame_0020.png";
    REQUIRE(base::replaceFile(path.string(), text(*bytes)).ok());
    const sequence::FrameOnDisk disk = sequence::inspectFrame(path.string());
    CHECK(disk.problem == "");
    CHECK(disk.whole());
    CHECK(disk.width == 40);
    CHECK(disk.channels == 3);
    CHECK(disk.frameAttribute == "20");
    REQUIRE(disk.stamp.has_value());
    CHECK(*disk.stamp == stamp);
    CHECK_FALSE(sequence::frameMismatch(disk, 20, stamp, 40, 30, 3).has_value());
}

TEST_CASE("an opaque frame held as RGB gives the bytes the same frame held as RGBA gives, for every filter and level") {
    using image::PngFilter;
    for (const PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average, PngFilter::Paeth,
                                   PngFilter::Adaptive})
        for (const int level : {0, 1, 6, 9}) {
            INFO("filter " << int(filter) << ", level " << level);
            const image::Image rgba = testFrame(67, 23, false, unsigned(level) + 10u * unsigned(filter));
            // The same pixels three bytes each, alpha dropped by hand.
            image::Image rgb{rgba.width, rgba.height, false, {}, 3};
            for (std::size_t i = 0; i < rgba.pixels.size(); i += 4)
                rgb.pixels.insert(rgb.pixels.end(), rgba.pixels.begin() + std::ptrdiff_t(i), rgba.pixels.begin() + std::ptrdiff_t(i + 3));
            REQUIRE(rgb.pixels.size() == rgb.byteCount());
            const auto fromRgba = image::encodePng("f.png", rgba, kMetadata, {level, filter});
            const auto fromRgb = image::encodePng("f.png", rgb, kMetadata, {level, filter});
            REQUIRE(fromRgba.ok());
            REQUIRE(fromRgb.ok());
            CHECK(*fromRgb == *fromRgba);
            const auto read = image::decodePng(text(*fromRgb), "f.png", ImageContent::Pixels);
            REQUIRE_MESSAGE(read.ok(), test::messageOf(read));
            checkPixelsOf(*read, rgba);
        }
}

TEST_CASE("the same frame gives the same PNG bytes on every call and every thread") {
    const image::Image frame = testFrame(128, 64, true, 3);
    const auto first = image::encodePng("f.png", frame, kMetadata, {6, image::PngFilter::None});
    const auto second = image::encodePng("f.png", frame, kMetadata, {6, image::PngFilter::None});
    base::Result<std::vector<unsigned char>> other = base::Error::system("not run");
    std::thread([&] { other = image::encodePng("f.png", frame, kMetadata, {6, image::PngFilter::None}); }).join();
    REQUIRE(first.ok());
    CHECK(*first == *second);
    REQUIRE(other.ok());
    CHECK(*first == *other);
    // The layout the writer promises: signature, IHDR, the sRGB colour space
    // (with the gAMA and cHRM clause 11.3.3.5 asks beside it), the text in
    // order, IEND last.
    const std::string file = text(*first);
    CHECK(file.substr(0, 8) == kSignature);
    CHECK(file.substr(12, 4) == "IHDR");
    std::string chromaticities;
    for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) chromaticities += be32(v);
    const std::string colour = chunk("gAMA", be32(45455)) + chunk("sRGB", "\x03") + chunk("cHRM", chromaticities);
    CHECK(file.find(colour) == 33);
    CHECK(file.find(chunk("tEXt", "Software\0versor 0.1.0"s)) == 33 + colour.size());
    CHECK(file.substr(file.size() - 12) == chunk("IEND", ""));
}

TEST_CASE("grey, palette, transparency and 16-bit PNG decode as OpenImageIO decodes them") {
    const std::string tRNSgrey = chunk("tRNS", std::string("\0\x40", 2));  // grey level 64 is clear
    const std::string palette = chunk("PLTE", std::string("\xff\0\0\0\xff\0\0\0\xff", 9));
    const std::string tRNSpalette = chunk("tRNS", std::string("\x80\xff", 2));  // entry 0 half clear, 1 opaque, 2 (none) opaque
    const struct {
        const char* name;
        std::string file;
        int channels;
        std::vector<double> expected;  // top row first, as 0..1
    } cases[] = {
        {"grey 8", pngFile(3, 1, 8, 0, {std::string("\0\x40\xff", 3)}), 1, {0, 64 / 255.0, 1}},
        {"grey 8 with tRNS", pngFile(2, 1, 8, 0, {std::string("\x40\x41", 2)}, tRNSgrey), 2, {64 / 255.0, 0, 65 / 255.0, 1}},
        {"grey and alpha 8", pngFile(1, 2, 8, 4, {std::string("\x10\x20", 2), std::string("\x30\x40", 2)}), 2,
         {16 / 255.0, 32 / 255.0, 48 / 255.0, 64 / 255.0}},
        {"palette with tRNS", pngFile(3, 1, 8, 3, {std::string("\0\x01\x02", 3)}, palette + tRNSpalette), 4,
         {1, 0, 0, 128 / 255.0, 0, 1, 0, 1, 0, 0, 1, 1}},
        {"RGB 16", pngFile(2, 1, 16, 2, {std::string("\x12\x34\0\0\xff\xff\0\x01\x80\0\xff\xfe", 12)}), 3,
         {0x1234 / 65535.0, 0, 1, 1 / 65535.0, 0x8000 / 65535.0, 0xfffe / 65535.0}},
        {"RGBA 16", pngFile(1, 1, 16, 6, {std::string("\0\x10\0\x20\0\x30\x80\x00", 8)}), 4,
         {16 / 65535.0, 32 / 65535.0, 48 / 65535.0, 0x8000 / 65535.0}},
    };
    for (const auto& c : cases) {
        INFO(c.name);
        const auto ours = image::decodePng(c.file, "x.png", ImageContent::Pixels);
        const auto theirs = oiioDecode(c.file, "x.png", ImageContent::Pixels);
        REQUIRE_MESSAGE(ours.ok(), test::messageOf(ours));
        REQUIRE_MESSAGE(theirs.ok(), test::messageOf(theirs));
        CHECK(ours->channels == c.channels);
        REQUIRE(ours->pixels.size() == c.expected.size());
        for (std::size_t i = 0; i < c.expected.size(); ++i) CHECK(ours->pixels[i] == doctest::Approx(c.expected[i]).epsilon(1e-6));
        checkSameImage(*ours, *theirs);
    }
}

TEST_CASE("damaged and hostile PNG files are refused with a sentence naming the file, within bounds") {
    const image::Image frame = testFrame(64, 32, false, 5);
    const std::string whole = text(*image::encodePng("f.png", frame, kMetadata, {6, image::PngFilter::None}));
    const std::size_t idat = whole.find("IDAT") - 4;
    const std::size_t iend = whole.size() - 12;
    std::string badIdatCrc = whole;
    badIdatCrc[iend - 1] = char(badIdatCrc[iend - 1] ^ 1);  // the last byte of IDAT's CRC
    std::string badTextCrc = whole;
    badTextCrc[idat - 1] = char(badTextCrc[idat - 1] ^ 1);   // the CRC of the last tEXt chunk
    std::string badData = whole.substr(0, idat);              // IDAT whose deflate data is garbage, with a good CRC
    badData += chunk("IDAT", "\x78\x01garbage, not deflate") + chunk("IEND", "");
    const std::string huge = kSignature + ihdr(100000, 100000, 8, 2) + chunk("IEND", "");
    const std::string tooMany = kSignature + ihdr(8192, 8193, 8, 2) + chunk("IEND", "");
    const struct {
        const char* name;
        std::string bytes;
        std::string message;
    } cases[] = {
        {"not PNG", "GIF89a and more", "it does not begin with the PNG signature"},
        {"cut in IDAT", whole.substr(0, idat + 20), "its chunk 10 declares"},
        {"cut before IEND", whole.substr(0, iend), "it is cut short (truncated)"},
        {"IDAT's CRC", badIdatCrc, "a chunk's CRC does not match its contents (the file is damaged)"},
        {"tEXt's CRC", badTextCrc, "a chunk's CRC does not match its contents (the file is damaged)"},
        {"damaged image data", badData, "its compressed image data is damaged"},
        {"100000 pixels a side", huge, "it claims 100000x100000 pixels of 3 channels; versor reads at most 67108864 pixels"},
        {"more pixels than versor reads", tooMany, "it claims 8192x8193 pixels of 3 channels; versor reads at most 67108864 pixels"},
    };
    for (const auto& c : cases) {
        INFO(c.name);
        const std::size_t held = test::peakHeapBytes(true);
        const std::string error = test::failureOf(image::decodePng(c.bytes, "bad.png", ImageContent::Verify));
        CHECK(error.rfind("cannot read bad.png: ", 0) == 0);
        CHECK_CONTAINS(error, c.message);
        // Refused before anything the size of the claimed image is allocated.
        CHECK(test::peakHeapBytes(false) - held < (std::size_t(1) << 20));
        const auto read = image::decodePng(c.bytes, "bad.png", ImageContent::Pixels);
        REQUIRE_FALSE(read.ok());
        CHECK(read.error().kind == base::Error::Kind::BadInput);
    }
}
