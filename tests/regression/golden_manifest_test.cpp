// The golden folder's record, versor-goldens.txt: what --update writes reads
// back as the same, and every malformed line is refused at its line and column.
#include <doctest/doctest.h>

#include <string>

#include "versor/regression/golden_manifest.hpp"

using namespace versor::regression;

namespace {
GoldenManifest twoGoldens() {
    GoldenManifest m;
    m.scene = "a spin, with spaces";
    m.frameCount = 12;
    m.pattern = "frame_####.png";
    m.goldens[0] = {"frame_0000.png", "0123456789abcdef0123456789abcdef"};
    m.goldens[11] = {"frame_0011.png", "fedcba9876543210fedcba9876543210"};
    return m;
}
const std::string kHeader = "versor-goldens 1\nscene spin\nframe-count 4\npattern frame_####.png\n";
const std::string kHash = "0123456789abcdef0123456789abcdef";

std::string errorOf(const std::string& text) {
    const auto m = parseGoldenManifest(text, "g/versor-goldens.txt");
    REQUIRE_FALSE(m);
    CHECK(m.error().isBadInput());
    return m.error().message;
}
}  // namespace

TEST_CASE("golden manifest: the text --update writes reads back as the same record, one golden a line") {
    const GoldenManifest m = twoGoldens();
    const std::string text = goldenManifestText(m);
    CHECK(text == "versor-goldens 1\nscene a spin, with spaces\nframe-count 12\npattern frame_####.png\n"
                  "golden 0 frame_0000.png 0123456789abcdef0123456789abcdef\n"
                  "golden 11 frame_0011.png fedcba9876543210fedcba9876543210\n");
    const auto back = parseGoldenManifest(text, "versor-goldens.txt");
    REQUIRE_MESSAGE(back, (back ? std::string() : back.error().message));
    CHECK(back->scene == m.scene);
    CHECK(back->frameCount == 12);
    CHECK(back->pattern == m.pattern);
    REQUIRE(back->goldens.size() == 2);
    CHECK(back->goldens.at(11).fileName == "frame_0011.png");
    CHECK(back->goldens.at(11).hash == m.goldens.at(11).hash);
    CHECK(parseGoldenManifest(kHeader, "x"));  // no goldens yet
}

TEST_CASE("golden manifest: each malformed line is refused at its line and column, saying what was expected") {
    CHECK(errorOf("") == "g/versor-goldens.txt:1:1: not a versor golden manifest: expected \"versor-goldens\"");
    CHECK(errorOf("versor-goldens 2\n") ==
          "g/versor-goldens.txt:1:16: not a versor golden manifest: this versor reads golden manifests of format 1");
    CHECK(errorOf("versor-goldens 1\nscene\n") == "g/versor-goldens.txt:2:1: not a versor golden manifest: expected \"scene\" and the scene's name");
    CHECK(errorOf("versor-goldens 1\nscene s\nframe-count 0\n") ==
          "g/versor-goldens.txt:3:13: not a versor golden manifest: expected the scene's frame count, a whole number from 1 to 1000000");
    CHECK(errorOf("versor-goldens 1\nscene s\nframe-count 4\npattern frame.png\n").rfind("g/versor-goldens.txt:4:9: ", 0) == 0);
    CHECK(errorOf(kHeader + "golden 4 frame_0004.png " + kHash + "\n") ==
          "g/versor-goldens.txt:5:8: not a versor golden manifest: expected a frame of the scene, a whole number from 0 to 3");
    CHECK(errorOf(kHeader + "golden 1 frame_0002.png " + kHash + "\n") ==
          "g/versor-goldens.txt:5:10: not a versor golden manifest: expected frame_0001.png, the pattern's name for frame 1");
    CHECK(errorOf(kHeader + "golden 1 frame_0001.png " + kHash.substr(1) + "\n") ==
          "g/versor-goldens.txt:5:25: not a versor golden manifest: expected 32 lower-case hex digits");
    CHECK(errorOf(kHeader + "golden 2 frame_0002.png " + kHash + "\ngolden 1 frame_0001.png " + kHash + "\n") ==
          "g/versor-goldens.txt:6:8: not a versor golden manifest: expected frames in increasing order");
    CHECK(errorOf(kHeader + "golden  1 frame_0001.png " + kHash + "\n") ==
          "g/versor-goldens.txt:5:8: not a versor golden manifest: expected one space between words");
    CHECK(errorOf(kHeader + "golden 1 frame_0001.png\n") ==
          "g/versor-goldens.txt:5:10: not a versor golden manifest: expected 3 values after \"golden\"");
    CHECK(errorOf(kHeader + "golden 1 frame_0001.png " + kHash) ==
          "g/versor-goldens.txt:5:57: not a versor golden manifest: expected the line to end with a line break");
    // Bytes of the file are never echoed: a control character is named by its place.
    CHECK(errorOf("versor-goldens 1\nscene a\x1b[2Jb\n") ==
          "g/versor-goldens.txt:2:8: not a versor golden manifest: expected printable text (a control character is there)");
    CHECK(errorOf(kHeader + std::string(5000, 'x') + "\n").rfind("g/versor-goldens.txt:5:4097: ", 0) == 0);
}
