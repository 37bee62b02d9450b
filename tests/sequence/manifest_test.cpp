// Manifests: written whole, read back, and refused with a clear message
// when they are not what versor writes.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "heap_peak.hpp"
#include "test_files.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/sequence/manifest.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
using versor::test::scratchDirectory;

sequence::Manifest sample() {
    sequence::Manifest m;
    m.scene = "scenes/demo.toml";
    sequence::RenderStamp stamp{base::hashBytes("a"), base::hashBytes("b"), base::hashBytes("c"), base::hashBytes("d"),
                              base::hashBytes("e")};
    m.stamp = stamp.text();
    m.options = {64, 48, 4, ".png"};
    m.pattern = "frame_####.png";
    m.frameCount = 9;
    m.shard = {1, 3};
    m.sequence = {{0, 8}};
    m.frames = {{3, 5}};
    m.files = {{3, "frame_0003.png", 120, base::hashBytes("3")}, {5, "frame_0005.png", 130, base::hashBytes("5")}};
    return m;
}

std::string errorOf(const std::string& text) {
    const auto m = sequence::parseManifest(text, "m.json");
    REQUIRE_FALSE(m);
    CHECK(m.error().isBadInput());
    return m.error().message;
}

// The sample's text with the first `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
    std::string text = sequence::manifestText(sample());
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    return text.replace(at, from.size(), to);
}
}  // namespace

TEST_CASE("a manifest is written under its shard's name and reads back as written") {
    const fs::path dir = scratchDirectory("manifest-roundtrip");
    const base::Status written = sequence::writeManifest(dir, sample());
    REQUIRE_MESSAGE(written, (written ? std::string() : written.error().message));
    CHECK(versor::test::listing(dir) == std::vector<std::string>{"versor-manifest-1-of-3.json"});
    const auto m = sequence::readManifest(dir / "versor-manifest-1-of-3.json");
    REQUIRE_MESSAGE(m, (m ? std::string() : m.error().message));
    const sequence::Manifest s = sample();
    CHECK(m->stamp == s.stamp);
    CHECK(m->options.text() == s.options.text());
    CHECK(m->sequence == s.sequence);
    CHECK(m->frames == s.frames);
    CHECK(m->shard.index == 1);
    CHECK(m->shard.count == 3);
    CHECK(m->frameCount == 9);
    REQUIRE(m->files.size() == 2);
    CHECK(m->files[1].fileName == "frame_0005.png");
    CHECK(m->files[1].bytes == 130);
    CHECK(m->files[1].hash == s.files[1].hash);
    CHECK(sequence::manifestText(*m) == sequence::manifestText(s));
}

TEST_CASE("manifest names are recognised, and nothing else") {
    CHECK(sequence::isManifestFileName(sequence::manifestFileName({0, 1})));
    CHECK(sequence::isManifestFileName("versor-manifest-12-of-40.json"));
    for (const char* other : {"versor-manifest-1-of-3.json.tmp", "versor-manifest-01-of-3.json", "manifest.json",
                              ".versor-versor-manifest-1-of-3.json.host.1.abc.tmp", "versor-manifest-x-of-3.json"})
        CHECK_FALSE(sequence::isManifestFileName(other));
}

TEST_CASE("JSON that is cut short or broken is refused with its line and column") {
    const std::string text = sequence::manifestText(sample());
    const std::string cut = errorOf(text.substr(0, text.size() / 2));
    CHECK(cut.rfind("m.json:", 0) == 0);
    CHECK_CONTAINS(cut, ": not a versor manifest: ");
    // A comma missing at the end of line 4: the column is the last character read, the end of the next key.
    const std::string broken = errorOf("{\n  \"versor_manifest\": 1,\n  \"scene\": \"s.toml\",\n  \"stamp\": \"x\"\n  \"options\": {}\n}\n");
    CAPTURE(broken);
    CHECK(broken.rfind("m.json:5:11: not a versor manifest: syntax error", 0) == 0);
    CHECK(errorOf("").rfind("m.json:1:1: ", 0) == 0);
    CHECK(errorOf("{\"scene\": \"\xff\"}").find("m.json:1:") == 0);  // not UTF-8
    // A number beyond a double: the parser throws another kind of exception (found by the fuzzer).
    CHECK(errorOf("{\"versor_manifest\": 29e369381}").find("m.json: not a versor manifest: number overflow parsing '29e369381'") == 0);
}

TEST_CASE("values that are not what versor writes are refused, naming the field") {
    CHECK(errorOf("[1, 2]") == "m.json: expected a JSON object, found an array");
    CHECK_CONTAINS(errorOf(edited("\"versor_manifest\": 1", "\"versor_manifest\": 2")), "versor_manifest: this versor reads manifests of format 1");
    CHECK_CONTAINS(errorOf(edited("\"versor_manifest\": 1,", "")), "missing field \"versor_manifest\"");
    CHECK(errorOf(edited("\"stamp\": \"versor-stamp/1", "\"stamp\": \"versor-stamp/2")).find("m.json: stamp: expected a render stamp") == 0);
    CHECK(errorOf(edited("\"width\":64", "\"width\":0")).find("m.json: options.width: expected 1 to 16384, found 0") == 0);
    CHECK_CONTAINS(errorOf(edited("\"width\":64", "\"width\":\"64\"")), "options.width: expected a whole number, found a string");
    CHECK_CONTAINS(errorOf(edited("\"index\":1", "\"index\":3")), "shard.index: expected 0 to 2");
    CHECK(errorOf(edited("\"frames\": \"3-5\"", "\"frames\": \"3-x\"")).find("m.json: frames: expected a frame list") == 0);
    CHECK_CONTAINS(errorOf(edited("\"frame\":5", "\"frame\":8")), "files[1].frame: a frame not in the manifest's frames");
    CHECK_CONTAINS(errorOf(edited("\"file\":\"frame_0005.png\"", "\"file\":\"../../etc/passwd\"")), "files[1].file: expected frame_0005.png");
    CHECK_CONTAINS(errorOf(edited("\"hash\":\"", "\"hash\":\"zz")), "files[0].hash: expected 32 lower-case hex digits");
    CHECK_CONTAINS(errorOf(edited("\"bytes\":120", "\"bytes\":-1")), "files[0].bytes: expected 1 to");
}

TEST_CASE("a deeply nested document is refused while it is parsed") {
    const std::string deep = "{\"scene\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    CHECK_CONTAINS(errorOf(deep), "nested more than 8 levels deep");
}

TEST_CASE("a manifest keeps only the fields versor reads: a planted unknown field costs little memory beyond its text") {
    // An unknown array of two million numbers (4 MB of text) was built whole as
    // JSON values, 16 bytes each plus the array's growth: about 10x its text.
    const sequence::Manifest s = sample();
    std::string text = sequence::manifestText(s);
    std::string planted = "\"planted\": [";
    for (int i = 0; i < 2'000'000; ++i) planted += i ? ",1" : "1";
    planted += "], \"scene\": ";
    text.replace(text.find("\"scene\": "), 9, planted);
    const std::size_t before = versor::test::peakHeapBytes(true);
    const auto m = sequence::parseManifest(text, "m.json");
    const std::size_t peak = versor::test::peakHeapBytes(false) - before;
    REQUIRE_MESSAGE(m, (m ? std::string() : m.error().message));
    CHECK(m->scene == s.scene);
    CAPTURE(text.size());
    CHECK(peak < text.size());
    // A known field holding an array where versor reads one value is still refused by its type.
    std::string wrongType = sequence::manifestText(s);
    wrongType.replace(wrongType.find("\"stamp\": "), 9, "\"stamp\": [1,2,3], \"unused\": ");
    CHECK_CONTAINS(errorOf(wrongType), "stamp: expected a string, found an array");
}

TEST_CASE("a manifest's frame lists are ranges: thousands of repeats of a million frames read at once") {
    const sequence::Manifest s = sample();
    std::string text = sequence::manifestText(s);
    std::string sequence = "\"sequence\": \"";
    for (int i = 0; i < 4000; ++i) sequence += (i ? "," : "") + std::string("0-999999");
    text.replace(text.find("\"sequence\": \"0-8\""), 17, sequence + "\"");
    text.replace(text.find("\"frame_count\": 9"), 16, "\"frame_count\": 1000000");  // a scene of a million frames
    const auto m = sequence::parseManifest(text, "m.json");
    REQUIRE_MESSAGE(m, (m ? std::string() : m.error().message));
    CHECK(m->sequence == std::vector<sequence::FrameRange>{{0, 999999}});
}

TEST_CASE("a manifest's frame_count bounds its sequence, and a manifest without one still reads") {
    CHECK(errorOf(edited("\"frame_count\": 9", "\"frame_count\": 8")) ==
          "m.json: sequence: a frame beyond the scene's 8 frames (frame_count)");
    CHECK(errorOf(edited("\"frame_count\": 9", "\"frame_count\": 0")) == "m.json: frame_count: expected 1 to 1000000, found 0");
    const auto older = sequence::parseManifest(edited("\n  \"frame_count\": 9,", ""), "m.json");
    REQUIRE_MESSAGE(older, (older ? std::string() : older.error().message));
    CHECK(older->frameCount == 0);
}
