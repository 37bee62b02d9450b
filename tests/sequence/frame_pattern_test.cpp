// Frame file names: patterns of '#' runs, their limits, and reading a
// frame's number back from a name.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "test_files.hpp"
#include "text_checks.hpp"
#include "versor/sequence/frame_pattern.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
// Why `text` is no frame pattern: the message of a BadInput error.
std::string patternError(const std::string& text) {
    const auto pattern = sequence::FramePattern::parse(text);
    REQUIRE_FALSE(pattern);
    CHECK(pattern.error().isBadInput());
    return pattern.error().message;
}
}  // namespace

TEST_CASE("a pattern with control characters or bytes that are not UTF-8 is refused: its names go into the manifest") {
    CHECK_CONTAINS(patternError("frame_\x01####.png"), "control character or bytes that are not UTF-8");
    CHECK_FALSE(sequence::FramePattern::parse("frame_\xff####.png"));
    CHECK(sequence::FramePattern::parse("kader_\xc3\xa9####.png"));  // é, in UTF-8
}

TEST_CASE("FramePattern::frameOf reads back the frame of every name the pattern makes, and no other name") {
    for (const char* text : {"frame_####.png", "#.png", "f##2.tif", "a#b###.exr", "take-7_#####.jpg"}) {
        CAPTURE(text);
        const auto pattern = sequence::FramePattern::parse(text);
        REQUIRE_MESSAGE(pattern, (pattern ? std::string() : pattern.error().message));
        for (std::int64_t f : {0, 1, 9, 10, 99, 100, 999, 1000, 1234, 9999, 10000, 12345, 99999, 100000, 999999}) {
            CAPTURE(f);
            CHECK(pattern->frameOf(pattern->fileName(f)) == f);
        }
    }
    const auto pattern = sequence::FramePattern::parse("frame_####.png");
    REQUIRE(pattern);
    for (const char* other : {"frame_00005.png", "frame_005.png", "frame_0005.PNG", "frame_0005.png.tmp", "frame_.png", "frame_-001.png",
                              "Frame_0005.png", ".versor-frame_0005.png.host.1.abc.tmp", "frame_0005", "versor-manifest-0-of-1.json"}) {
        CAPTURE(other);
        CHECK_FALSE(pattern->frameOf(other));
    }
    // Two runs must hold the same number.
    const auto twice = sequence::FramePattern::parse("f####_####.png");
    REQUIRE(twice);
    CHECK(twice->frameOf("f0012_0012.png") == 12);
    CHECK_FALSE(twice->frameOf("f0012_0013.png"));
}

TEST_CASE("frame patterns: # runs become zero-padded frame numbers") {
    const auto p = sequence::FramePattern::parse("frame_####.png");
    REQUIRE(p);
    CHECK(p->fileName(7) == "frame_0007.png");
    CHECK(p->fileName(123456) == "frame_123456.png");
    CHECK(sequence::FramePattern::parse("shot#_v##.EXR")->fileName(3) == "shot3_v03.EXR");
    CHECK(sequence::FramePattern::parse("shot#_v##.EXR")->extension() == ".exr");
    CHECK_CONTAINS(patternError("frame.png"), "has no #");
    CHECK_FALSE(sequence::FramePattern::parse("a/frame_#.png"));
    CHECK_FALSE(sequence::FramePattern::parse("frame_#"));
}

TEST_CASE("frame patterns whose names could be longer than a file name may be are refused") {
    // The last frame a scene may have, 999999, makes the longest name: 244 + 1 + 6 + 4 = 255 bytes.
    const std::string longest = std::string(244, 'f') + "_#.png";
    const auto fits = sequence::FramePattern::parse(longest);
    REQUIRE(fits);
    CHECK(fits->fileName(999999).size() == 255);
    CHECK_CONTAINS(patternError("f" + longest), "makes file names of up to 256 bytes; a file name may have at most 255");
    CHECK_FALSE(sequence::FramePattern::parse(std::string(10, 'f') + std::string(250, '#') + ".png"));
}
