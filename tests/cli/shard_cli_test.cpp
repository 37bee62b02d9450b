// versor render --shard K/N and --frames lists: the contract a render farm
// drives. Shards share one folder and make exactly the frames, byte for
// byte, that one process makes.
#include <doctest/doctest.h>

#include <set>

#include "run_command.hpp"
#include "test_files.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/sequence/manifest.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
const std::string kScenes = VERSOR_SCENES_DIR;

// The frame files (*.png) in `dir`, sorted.
std::vector<std::string> framesIn(const fs::path& dir) {
    std::vector<std::string> names;
    for (const std::string& n : versor::test::listing(dir))
        if (fs::path(n).extension() == ".png") names.push_back(n);
    return names;
}

using versor::test::contains;  // prints the text when a check on it fails
}  // namespace

TEST_CASE("shards of a render into one folder make the frames of a one-process render, byte for byte") {
    // two-turns has no camera: it is framed from the whole animation, which
    // no shard sees alone.
    const auto whole = scratchDirectory("shard-whole"), shared = scratchDirectory("shard-shared");
    const std::string common = kScenes + "/two-turns.toml --size 64x48 -q --frames 0-20:2 ";
    REQUIRE(runVersor("render " + common + "-o " + whole.string()).status == 0);
    std::vector<std::set<std::string>> perShard;
    for (int k = 0; k < 3; ++k) {
        const fs::path own = scratchDirectory("shard-own-" + std::to_string(k));
        const auto r = runVersor("render " + common + "--shard " + std::to_string(k) + "/3 -o " + shared.string());
        REQUIRE(r.status == 0);
        REQUIRE(runVersor("render " + common + "--shard " + std::to_string(k) + "/3 -o " + own.string()).status == 0);
        const auto names = framesIn(own);
        perShard.emplace_back(names.begin(), names.end());
    }
    const std::vector<std::string> expected = framesIn(whole);
    REQUIRE(expected.size() == 11);  // 0, 2, ..., 20
    CHECK(expected.front() == "frame_0000.png");
    CHECK(expected.back() == "frame_0020.png");
    CHECK(framesIn(shared) == expected);
    for (const std::string& name : expected) {
        CAPTURE(name);
        CHECK(bytesOf(shared / name).size() > 100);
        CHECK(bytesOf(shared / name) == bytesOf(whole / name));
    }
    // Contiguous chunks of 4, 4 and 3 frames, none shared.
    CHECK(perShard[0] == std::set<std::string>{"frame_0000.png", "frame_0002.png", "frame_0004.png", "frame_0006.png"});
    CHECK(perShard[1] == std::set<std::string>{"frame_0008.png", "frame_0010.png", "frame_0012.png", "frame_0014.png"});
    CHECK(perShard[2] == std::set<std::string>{"frame_0016.png", "frame_0018.png", "frame_0020.png"});
    for (const auto& e : fs::directory_iterator(shared)) CHECK(e.path().filename().string().rfind(".versor-", 0) != 0);

    // One manifest a shard, each listing its own frames with their sizes and hashes.
    for (std::size_t k = 0; k < 3; ++k) {
        const auto m = versor::sequence::readManifest(shared / ("versor-manifest-" + std::to_string(k) + "-of-3.json"));
        REQUIRE_MESSAGE(m, (m ? std::string() : m.error().message));
        CHECK(m->shard.index == k);
        CHECK(m->sequence.size() == 11);
        CHECK(m->frames.size() == perShard[k].size());
        REQUIRE(m->files.size() == perShard[k].size());
        for (const auto& f : m->files) {
            CAPTURE(f.fileName);
            CHECK(perShard[k].count(f.fileName) == 1);
            CHECK(f.bytes == bytesOf(shared / f.fileName).size());
            CHECK(f.hash == versor::base::hashBytes(bytesOf(shared / f.fileName)));
        }
    }
}

TEST_CASE("without --frames the shards together make every frame of the scene exactly once") {
    const auto dir = scratchDirectory("shard-all");
    std::size_t total = 0;
    for (int k = 0; k < 4; ++k) {
        const fs::path own = scratchDirectory("shard-all-" + std::to_string(k));
        REQUIRE(runVersor("render --demo --size 16x12 -q --shard " + std::to_string(k) + "/4 -o " + own.string()).status == 0);
        const auto names = framesIn(own);
        CHECK((names.size() == 33 || names.size() == 34));  // 135 frames in four
        total += names.size();
        for (const std::string& n : names) {
            CHECK_FALSE(fs::exists(dir / n));
            fs::copy_file(own / n, dir / n);
        }
    }
    CHECK(total == 135);
    CHECK(framesIn(dir).front() == "frame_0000.png");
    CHECK(framesIn(dir).back() == "frame_0134.png");
}

TEST_CASE("more shards than frames leave some shards empty, and each frame is still made once") {
    std::set<std::string> seen;
    for (int k = 0; k < 5; ++k) {
        const fs::path own = scratchDirectory("shard-many-" + std::to_string(k));
        REQUIRE(runVersor("render --demo --size 16x12 -q --frames 5-7 --shard " + std::to_string(k) + "/5 -o " + own.string()).status == 0);
        const auto names = framesIn(own);
        CHECK(names.size() <= 1);
        for (const std::string& n : names) CHECK(seen.insert(n).second);
    }
    CHECK(seen == std::set<std::string>{"frame_0005.png", "frame_0006.png", "frame_0007.png"});
}

TEST_CASE("--frames takes a list and a step") {
    const auto dir = scratchDirectory("frames-list");
    REQUIRE(runVersor("render --demo --size 16x12 -q --frames 3,7-9,20-30:5 -o " + dir.string()).status == 0);
    CHECK(framesIn(dir) == std::vector<std::string>{"frame_0003.png", "frame_0007.png", "frame_0008.png", "frame_0009.png",
                                                    "frame_0020.png", "frame_0025.png", "frame_0030.png"});
}

TEST_CASE("bad --shard and --frames forms are bad input, exit 2, and nothing is written") {
    const auto dir = scratchDirectory("shard-bad");
    for (const char* bad : {"4/4", "1/0", "x", "1", "-1/2", "1/2/3"}) {
        CAPTURE(bad);
        const auto r = runVersor(std::string("render --demo --size 16x12 --shard ") + bad + " -o " + dir.string());
        CHECK(r.status == 2);
        CHECK(contains(r.err, "versor render: --shard: "));
    }
    const auto step = runVersor("render --demo --size 16x12 --frames 0-9:0 -o " + dir.string());
    CHECK(step.status == 2);
    CHECK(contains(step.err, "--frames: expected a step of 1 or more"));
    const auto outside = runVersor("render --demo --size 16x12 --frames 3,200 -o " + dir.string());
    CHECK(outside.status == 2);
    CHECK(contains(outside.err, "the scene has frames 0 to 134"));
    // A step or a frame number past any frame a scene may have once overflowed into frame_-9223372036854775808.png.
    const std::string render = "render --demo --size 16x12 -q -o " + dir.string();
    const std::string check = "check " + kScenes + "/turntable.toml -q --update missing --golden " + (dir / "golden").string();
    for (const std::string& command : {render, check}) {
        CAPTURE(command);
        const auto overflow = runVersor(command + " --frames 1-1:9223372036854775807");
        CHECK(overflow.status == 2);
        CHECK(contains(overflow.err, "a step goes up to 999999"));
        const auto huge = runVersor(command + " --frames 0-9223372036854775807");
        CHECK(huge.status == 2);
        CHECK(contains(huge.err, "frame numbers go up to 999999"));
    }
    CHECK(framesIn(dir).empty());
    CHECK_FALSE(fs::exists(dir / "golden"));
}

TEST_CASE("check --shard with one scene checks part of its frames, and the parts together check them all") {
    const std::string args = "check " + kScenes + "/turntable.toml --golden " + kScenes + "/../tests/golden/turntable";
    std::string together;
    for (int k = 0; k < 3; ++k) {
        const auto r = runVersor(args + " --shard " + std::to_string(k) + "/3");
        CHECK(r.status == 0);
        together += r.out;
    }
    // Goldens at frames 0, 40, 80 and 119: shards of 2, 1 and 1.
    for (const char* f : {"frame 0:", "frame 40:", "frame 80:", "frame 119:"}) CHECK(contains(together, f));
    const auto first = runVersor(args + " --shard 0/3");
    CHECK(contains(first.out, "versor check: 2 of 2 frames pass"));
    const auto stepped = runVersor(args + " --frames 0-80:40 --shard 1/2");
    CHECK(stepped.status == 0);
    CHECK(contains(stepped.out, "frame 80:"));
    CHECK(contains(stepped.out, "versor check: 1 of 1 frames pass"));
}
