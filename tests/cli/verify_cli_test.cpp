// versor verify: a folder of frames is whole (0), or the frames that are
// missing, corrupt or stale are listed ready to draw again (1); a folder
// that cannot be verified is bad input (2).
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include "run_command.hpp"
#include "versor/base/content_hash.hpp"
#include "test_files.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
using versor::test::writeFile;
namespace fs = std::filesystem;

namespace {
using versor::test::contains;  // prints the text when a check on it fails

std::string sceneText(const std::string& color, int frames = 12) {
    return "[output]\nsize = [32, 24]\nfps = 10\nframes = " + std::to_string(frames) + "\nsamples = 1\n"
           "[[object]]\nname = \"cube\"\nmesh = \"cube\"\ncolor = " + color + "\nspin = { axis = [0, 1, 0], speed = 45 }\n";
}

// A scene rendered in three shards into dir/out.
struct Rendered {
    fs::path dir, scene, out;
};
Rendered renderInShards(const std::string& name) {
    Rendered r{scratchDirectory(name), {}, {}};
    r.scene = r.dir / "s.toml";
    r.out = r.dir / "out";
    writeFile(r.scene, sceneText("[0.8, 0.2, 0.2]"));
    for (int k = 0; k < 3; ++k)
        REQUIRE(runVersor("render " + r.scene.string() + " -q -o " + r.out.string() + " --shard " + std::to_string(k) + "/3").status == 0);
    return r;
}

// The frame files (*.png) in `dir`, sorted.
std::vector<std::string> framesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const std::string& n : versor::test::listing(dir))
        if (fs::path(n).extension() == ".png") names.push_back(n);
    return names;
}

// frame_0000.png ... for frames 0 to count - 1: the names a render of `count` frames makes.
std::vector<std::string> framesNamed(int count) {
    std::vector<std::string> names;
    for (int f = 0; f < count; ++f) {
        std::string number = std::to_string(f);
        names.push_back("frame_" + std::string(4 - number.size(), '0') + number + ".png");
    }
    return names;
}

// The arguments of the "to draw them again: versor render ..." line.
std::string rerunArguments(const std::string& out) {
    const std::string marker = "to draw them again: versor ";
    const auto at = out.find(marker);
    REQUIRE(at != std::string::npos);
    const auto end = out.find('\n', at);
    return out.substr(at + marker.size(), end - at - marker.size());
}
}  // namespace

TEST_CASE("verify: the shards of a render together are whole, exit 0, with or without the scene") {
    const Rendered r = renderInShards("verify-whole");
    const auto plain = runVersor("verify " + r.out.string());
    CHECK(plain.status == 0);
    CHECK(contains(plain.out, "versor verify: 12 of 12 frames whole in " + r.out.string() + " (3 manifests)"));
    const auto withScene = runVersor("verify " + r.out.string() + " --scene " + r.scene.string());
    CHECK(withScene.status == 0);
    CHECK(contains(withScene.out, "12 of 12 frames whole"));
    CHECK(runVersor("verify " + r.out.string() + " --frames 0-11:2").status == 0);
}

TEST_CASE("verify: a truncated frame and a deleted one are listed as a --frames list, exit 1, and that list repairs them") {
    const Rendered r = renderInShards("verify-damaged");
    const std::string whole = bytesOf(r.out / "frame_0005.png");
    writeFile(r.out / "frame_0005.png", whole.substr(0, whole.size() - 30));
    fs::remove(r.out / "frame_0009.png");
    fs::copy_file(r.out / "frame_0001.png", r.out / "frame_0002.png", fs::copy_options::overwrite_existing);
    std::string flipped = bytesOf(r.out / "frame_0007.png");  // the same size, a damaged pixel chunk
    const auto pixels = flipped.find("IDAT");
    REQUIRE(pixels != std::string::npos);
    flipped[pixels + 8] = char(flipped[pixels + 8] ^ 0x5a);
    writeFile(r.out / "frame_0007.png", flipped);
    const auto v = runVersor("verify " + r.out.string());
    CHECK(v.status == 1);
    CHECK(contains(v.out, "frame 2: corrupt: frame_0002.png is not the file its manifest records"));
    CHECK(contains(v.out, "frame 5: corrupt: frame_0005.png is not the file its manifest records: " +
                              std::to_string(whole.size() - 30) + " bytes, recorded " + std::to_string(whole.size())));
    CHECK(contains(v.out, "frame 7: corrupt: cannot read "));
    CHECK(contains(v.out, "frame 9: missing: frame_0009.png is missing"));
    CHECK(contains(v.out, "versor verify: 8 of 12 frames whole; 3 corrupt; 1 missing;"));
    const std::string again = rerunArguments(v.out);
    CHECK(contains(again, " --frames 2,5,7,9"));
    // The line is a command that works: it redraws those frames, and the folder is whole again.
    const auto repair = runVersor(again + " -q");
    CHECK(repair.status == 0);
    CHECK(bytesOf(r.out / "frame_0005.png") == whole);
    const auto after = runVersor("verify " + r.out.string() + " --scene " + r.scene.string());
    CHECK(after.status == 0);
    CHECK(contains(after.out, "12 of 12 frames whole"));
}

TEST_CASE("verify: a shard whose manifest is gone leaves its frames unaccounted for") {
    const Rendered r = renderInShards("verify-lost-manifest");
    fs::remove(r.out / "versor-manifest-2-of-3.json");
    const auto v = runVersor("verify " + r.out.string());
    CHECK(v.status == 1);
    CHECK(contains(v.out, "frame 8: missing: frame_0008.png is in no manifest"));
    CHECK(contains(v.out, "--frames 8-11"));
}

TEST_CASE("verify --scene: after the scene is edited under the same name every frame is stale, exit 1") {
    const Rendered r = renderInShards("verify-stale");
    writeFile(r.scene, sceneText("[0.2, 0.8, 0.2]"));
    const auto v = runVersor("verify " + r.out.string() + " --scene " + r.scene.string());
    CHECK(v.status == 1);
    CHECK(contains(v.out, "frame 0: stale: scene changed"));
    CHECK(contains(v.out, "versor verify: 0 of 12 frames whole; 12 stale: scene changed;"));
    CHECK(contains(v.out, " --resume --frames 0-11\n"));
    // Without the scene the folder is still one whole render.
    CHECK(runVersor("verify " + r.out.string()).status == 0);
    // --resume draws them all again, and the folder matches the scene once more.
    const auto again = runVersor(rerunArguments(v.out));
    CHECK(contains(again.out, "12 re-rendered: scene changed"));
    CHECK(runVersor("verify " + r.out.string() + " --scene " + r.scene.string()).status == 0);
}

TEST_CASE("verify: frames of another render in the folder are stale even without the scene") {
    const Rendered r = renderInShards("verify-mixed");
    writeFile(r.scene, sceneText("[0.2, 0.8, 0.2]"));
    REQUIRE(runVersor("render " + r.scene.string() + " -q -o " + r.out.string() + " --shard 2/3").status == 0);
    const auto v = runVersor("verify " + r.out.string());
    CHECK(v.status == 1);
    CHECK(contains(v.out, "frame 8: stale: from another render than the rest of the folder"));
    CHECK(contains(v.out, "--frames 8-11"));
}

TEST_CASE("verify: a damaged manifest, no manifest or a bad option is bad input, exit 2, naming the file, line and column") {
    const Rendered r = renderInShards("verify-bad-input");
    const fs::path manifest = r.out / "versor-manifest-1-of-3.json";
    const std::string text = bytesOf(manifest);
    writeFile(manifest, text.substr(0, text.find("\"files\"")));
    const auto cut = runVersor("verify " + r.out.string());
    CHECK(cut.status == 2);
    CHECK(contains(cut.err, "versor verify: " + manifest.string() + ":"));
    CHECK(contains(cut.err, ": not a versor manifest: syntax error"));
    writeFile(manifest, "{\n  \"versor_manifest\": 1,\n  \"scene\": 7\n}\n");
    const auto wrong = runVersor("verify " + r.out.string());
    CHECK(wrong.status == 2);
    CHECK(contains(wrong.err, manifest.string() + ": scene: expected a string, found a number"));

    const auto empty = scratchDirectory("verify-no-manifest");
    const auto none = runVersor("verify " + empty.string());
    CHECK(none.status == 2);
    CHECK(contains(none.err, "holds no manifest"));
    CHECK(runVersor("verify " + (empty / "nowhere").string()).status == 2);
    fs::remove(manifest);
    const auto frames = runVersor("verify " + r.out.string() + " --frames 0-9:0");
    CHECK(frames.status == 2);
    CHECK(contains(frames.err, "--frames: expected a step of 1 or more"));
    // Once an overflow into "missing frame -9223372036854775808", exit 1.
    const auto overflow = runVersor("verify " + r.out.string() + " --frames 1-1:9223372036854775807");
    CHECK(overflow.status == 2);
    CHECK(contains(overflow.err, "--frames: a step goes up to 999999"));
    const auto outside = runVersor("verify " + r.out.string() + " --scene " + r.scene.string() + " --frames 0-12");
    CHECK(outside.status == 2);
    CHECK(contains(outside.err, "the scene has frames 0 to 11"));
}

TEST_CASE("redrawing a few frames of an unsharded render keeps the manifest's record of the others") {
    const auto dir = scratchDirectory("verify-merge");
    writeFile(dir / "s.toml", sceneText("[0.8, 0.2, 0.2]"));
    const std::string render = "render " + (dir / "s.toml").string() + " -q -o " + (dir / "out").string();
    REQUIRE(runVersor(render).status == 0);
    fs::remove(dir / "out" / "frame_0004.png");
    REQUIRE(runVersor(render + " --frames 4").status == 0);
    const auto v = runVersor("verify " + (dir / "out").string());
    CHECK(v.status == 0);
    CHECK(contains(v.out, "12 of 12 frames whole"));
}

TEST_CASE("verify: the repair command quotes paths that hold spaces and quotes, and runs as printed") {
    const auto dir = scratchDirectory("verify-quoted");
    const fs::path scene = dir / "it's a scene.toml", out = dir / "out dir";
    writeFile(scene, sceneText("[0.8, 0.2, 0.2]"));
    REQUIRE(runVersor("render '" + scene.string().replace(scene.string().find("it's"), 4, "it'\\''s") + "' -q -o '" + out.string() + "'").status == 0);
    fs::remove(out / "frame_0003.png");
    const auto v = runVersor("verify '" + out.string() + "'");
    CHECK(v.status == 1);
    const std::string again = rerunArguments(v.out);
    CHECK(contains(again, "-o '" + out.string() + "'"));
    CHECK(contains(again, "'\\''s a scene.toml'"));
    REQUIRE(runVersor(again).status == 0);
    CHECK(runVersor("verify '" + out.string() + "'").status == 0);
}

TEST_CASE("verify: manifests larger than the limits are bad input naming the limit, before they are read") {
    const Rendered r = renderInShards("verify-manifest-limits");
    // Sparse files: sizes the limits refuse, at no cost in disk.
    const fs::path one = r.out / "versor-manifest-1-of-3.json";
    fs::resize_file(one, (std::uintmax_t(256) << 20) + 1);
    const auto big = runVersor("verify " + r.out.string());
    CHECK(big.status == 2);
    CHECK(contains(big.err, "has 268435457 bytes; at most 268435456 are read"));
    fs::resize_file(one, std::uintmax_t(200) << 20);
    for (const char* name : {"versor-manifest-0-of-3.json", "versor-manifest-2-of-3.json"}) fs::resize_file(r.out / name, std::uintmax_t(500) << 20);
    const auto folder = runVersor("verify " + r.out.string());
    CHECK(folder.status == 2);
    CHECK(contains(folder.err, "its 3 manifests hold 1258291200 bytes together; at most 1073741824 are read"));
}

TEST_CASE("verify: a frame whose channel count differs from the manifest's says so, not only the size") {
    const auto dir = scratchDirectory("verify-channels");
    writeFile(dir / "s.toml", sceneText("[0.8, 0.2, 0.2]"));
    const fs::path out = dir / "out";
    REQUIRE(runVersor("render " + (dir / "s.toml").string() + " -q -o " + out.string() + " --frames 0-1").status == 0);
    // Frame 0 replaced by an RGBA PNG of the same size, and the manifest's record made to match its bytes:
    // the size agrees, the channels (4 against the render's 3) do not.
    {
        auto png = OIIO::ImageOutput::create((out / "frame_0000.png").string());
        REQUIRE(png);
        OIIO::ImageSpec spec(32, 24, 4, OIIO::TypeDesc::UINT8);
        std::vector<unsigned char> pixels(32 * 24 * 4, 200);
        REQUIRE(png->open((out / "frame_0000.png").string(), spec));
        REQUIRE(png->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
        REQUIRE(png->close());
    }
    const std::string bytes = bytesOf(out / "frame_0000.png");
    const fs::path manifest = out / "versor-manifest-0-of-1.json";
    std::string text = bytesOf(manifest);
    const auto at = text.find("{\"frame\":0,");
    REQUIRE(at != std::string::npos);
    text.replace(at, text.find('}', at) + 1 - at,
                 "{\"frame\":0,\"file\":\"frame_0000.png\",\"bytes\":" + std::to_string(bytes.size()) + ",\"hash\":\"" +
                     versor::base::hashBytes(bytes) + "\"}");
    writeFile(manifest, text);
    const auto v = runVersor("verify " + out.string());
    CHECK(v.status == 1);
    CHECK(contains(v.out, "frame_0000.png is 32x24, 4 channels, the manifest says 32x24, 3 channels"));
}
TEST_CASE("verify: a manifest's scene that looks like an option stays a path in the repair command") {
    const Rendered r = renderInShards("verify-option-scene");
    fs::remove(r.out / "frame_0001.png");
    const fs::path manifest = r.out / "versor-manifest-0-of-3.json";
    std::string text = bytesOf(manifest);
    const auto at = text.find("\"scene\": ");
    REQUIRE(at != std::string::npos);
    const auto end = text.find(",\n", at);
    text.replace(at, end - at, "\"scene\": \"--allow-read=/\"");
    writeFile(manifest, text);
    const auto v = runVersor("verify " + r.out.string());
    CHECK(v.status == 1);
    const std::string again = rerunArguments(v.out);
    CHECK(again.find("render ./--allow-read=/ -o ") == 0);
    CHECK(contains(again, " '--pattern=frame_####.png' "));
    // Run as printed, it names a scene file that does not exist: bad input, never an option.
    const auto rerun = runVersor(again);
    CHECK(rerun.status == 2);
    CHECK(contains(rerun.err, "./--allow-read=/"));
}

TEST_CASE("render: a shorter scene into the folder of a longer render is refused, naming the frames beyond it, and --clean removes only them") {
    const auto dir = scratchDirectory("render-shorter");
    const fs::path scene = dir / "s.toml", out = dir / "out";
    writeFile(scene, sceneText("[0.8, 0.2, 0.2]", 6));
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + out.string()).status == 0);
    REQUIRE(framesIn(out) == framesNamed(6));
    std::vector<std::string> before;
    for (const std::string& name : framesNamed(6)) before.push_back(bytesOf(out / name));
    // Shards and --frames lists of the same scene leave the other frames of its sequence alone.
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + out.string() + " --frames 1-2 --shard 1/2").status == 0);
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + out.string() + " --resume").status == 0);

    writeFile(scene, sceneText("[0.2, 0.8, 0.2]", 2));
    const auto refused = runVersor("render " + scene.string() + " -q -o " + out.string());
    CHECK(refused.status == 2);
    CHECK(contains(refused.err, "holds 4 frames of --pattern frame_####.png beyond this scene's 2 (frames 0 to 1)"));
    CHECK(contains(refused.err, "frame_0002.png, frame_0003.png, frame_0004.png, ... frame_0005.png"));
    CHECK(contains(refused.err, "--clean"));
    // Nothing was drawn or removed.
    CHECK(framesIn(out) == framesNamed(6));
    for (std::size_t f = 0; f < 6; ++f) CHECK(bytesOf(out / framesNamed(6)[f]) == before[f]);

    const auto cleaned = runVersor("render " + scene.string() + " -o " + out.string() + " --clean");
    CHECK(cleaned.status == 0);
    CHECK(contains(cleaned.out, "removed 4 frames beyond the scene's 2 (--clean)"));
    CHECK(framesIn(out) == framesNamed(2));
    CHECK(bytesOf(out / "frame_0000.png") != before[0]);
    const auto v = runVersor("verify " + out.string() + " --scene " + scene.string());
    CHECK(v.status == 0);
    CHECK(contains(v.out, "2 of 2 frames whole"));
}

TEST_CASE("verify: frames beyond the scene's count are reported, exit 1, and the printed repair (with --clean) removes them") {
    const auto dir = scratchDirectory("verify-beyond");
    writeFile(dir / "long.toml", sceneText("[0.8, 0.2, 0.2]", 6));
    writeFile(dir / "short.toml", sceneText("[0.2, 0.8, 0.2]", 2));
    const fs::path longOut = dir / "long", out = dir / "out";
    REQUIRE(runVersor("render " + (dir / "long.toml").string() + " -q -o " + longOut.string()).status == 0);
    REQUIRE(runVersor("render " + (dir / "short.toml").string() + " -q -o " + out.string()).status == 0);
    // The tail an earlier longer render (or a copy) left beside the short render's frames.
    for (int f = 2; f < 6; ++f) fs::copy_file(longOut / framesNamed(6)[std::size_t(f)], out / framesNamed(6)[std::size_t(f)]);
    const std::string shortFrame0 = bytesOf(out / "frame_0000.png");
    for (const std::string& scene : {std::string(), " --scene " + (dir / "short.toml").string()}) {
        CAPTURE(scene);
        const auto v = runVersor("verify " + out.string() + scene);
        CHECK(v.status == 1);
        CHECK(contains(v.out, "frame 2: beyond: frame_0002.png is beyond the scene's 2 frames (0 to 1)"));
        CHECK(contains(v.out, "frame 5: beyond: frame_0005.png"));
        CHECK(contains(v.out, "versor verify: 2 of 2 frames whole; 4 beyond the scene's 2 frames (0 to 1);"));
    }
    // The printed repair, run twice, converges: the tail goes, the short render's frames stay.
    for (int round = 0; round < 2; ++round) {
        const auto v = runVersor("verify " + out.string());
        if (v.status == 0) break;
        const std::string again = rerunArguments(v.out);
        CHECK(contains(again, " --resume --clean"));
        CHECK(runVersor(again + " -q").status == 0);
    }
    CHECK(framesIn(out) == framesNamed(2));
    CHECK(bytesOf(out / "frame_0000.png") == shortFrame0);
    const auto after = runVersor("verify " + out.string());
    CHECK(after.status == 0);
    CHECK(contains(after.out, "2 of 2 frames whole"));
}

TEST_CASE("verify: a full render over the shards of an older one wins, and the old manifests are superseded, not votes against it") {
    const Rendered r = renderInShards("verify-newest-wins");
    writeFile(r.scene, sceneText("[0.2, 0.8, 0.2]"));
    REQUIRE(runVersor("render " + r.scene.string() + " -q -o " + r.out.string()).status == 0);
    // What the edited scene gives in a folder of its own: the frames the shared folder must hold.
    const fs::path fresh = r.dir / "fresh";
    REQUIRE(runVersor("render " + r.scene.string() + " -q -o " + fresh.string()).status == 0);
    for (const std::string& scene : {std::string(), " --scene " + r.scene.string()}) {
        CAPTURE(scene);
        const auto v = runVersor("verify " + r.out.string() + scene);
        CHECK(v.status == 0);
        CHECK(contains(v.out, "12 of 12 frames whole in " + r.out.string() + " (4 manifests, 3 superseded)"));
        for (int k = 0; k < 3; ++k) CHECK(contains(v.out, "versor-manifest-" + std::to_string(k) + "-of-3.json: superseded"));
    }
    // A frame lost afterwards: only it is listed, and the printed repair, run twice, converges.
    fs::remove(r.out / "frame_0007.png");
    const auto lost = runVersor("verify " + r.out.string());
    CHECK(lost.status == 1);
    CHECK(contains(lost.out, "versor verify: 11 of 12 frames whole; 1 missing;"));
    CHECK(contains(rerunArguments(lost.out), " --resume --frames 7"));
    for (int round = 0; round < 2; ++round) {
        const auto v = runVersor("verify " + r.out.string());
        if (v.status == 0) break;
        CHECK(runVersor(rerunArguments(v.out) + " -q").status == 0);
    }
    CHECK(runVersor("verify " + r.out.string()).status == 0);
    CHECK(runVersor("verify " + r.out.string() + " --scene " + r.scene.string()).status == 0);
    for (const std::string& name : framesNamed(12)) {
        CAPTURE(name);
        CHECK(bytesOf(r.out / name) == bytesOf(fresh / name));
    }
}

TEST_CASE("verify: the printed repair converges when a newer render is part done over an older one") {
    // An unsharded render, then the edited scene's first shard of three over it.
    const auto dir = scratchDirectory("verify-part-newer");
    const fs::path scene = dir / "s.toml", out = dir / "out", fresh = dir / "fresh";
    writeFile(scene, sceneText("[0.8, 0.2, 0.2]"));
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + out.string()).status == 0);
    writeFile(scene, sceneText("[0.2, 0.8, 0.2]"));
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + out.string() + " --shard 0/3").status == 0);
    REQUIRE(runVersor("render " + scene.string() + " -q -o " + fresh.string()).status == 0);
    CHECK(runVersor("verify " + out.string()).status == 1);
    for (int round = 0; round < 2; ++round) {
        const auto v = runVersor("verify " + out.string());
        if (v.status == 0) break;
        CHECK(runVersor(rerunArguments(v.out) + " -q").status == 0);
    }
    const auto after = runVersor("verify " + out.string() + " --scene " + scene.string());
    CHECK(after.status == 0);
    CHECK(contains(after.out, "12 of 12 frames whole"));
    CHECK(runVersor("verify " + out.string()).status == 0);
    for (const std::string& name : framesNamed(12)) {
        CAPTURE(name);
        CHECK(bytesOf(out / name) == bytesOf(fresh / name));
    }
}
