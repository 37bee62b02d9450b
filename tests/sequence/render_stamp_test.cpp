// The render stamp: its text, what changes it, and how a mismatch is named.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "scene_test_support.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/sequence/render_stamp.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
using versor::test::scratchDirectory;

scene::Scene loadFile(const fs::path& path) {
    auto r = io::loadSceneFile(path.string());
    std::string messages;
    for (const auto& d : r.diagnostics.all()) messages += base::format(d) + "\n";
    INFO(messages);
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

const sequence::PixelOptions kOptions{64, 48, 4, ".png"};

sequence::RenderStamp stampOf(const scene::Scene& s, const sequence::PixelOptions& options = kOptions,
                            const sequence::GlIdentity& gl = {"osmesa", "llvmpipe", "4.5 Mesa"}) {
    const auto stamp = sequence::makeStamp(s, options, "versor test", gl);
    REQUIRE_MESSAGE(stamp, (stamp ? std::string() : stamp.error().message));
    return *stamp;
}
}  // namespace

TEST_CASE("content hashes are 32 hex digits, the same fed whole or in pieces, and differ for different bytes") {
    const std::string a = base::hashBytes("frame"), b = base::hashBytes("frama");
    CHECK(base::isHashText(a));
    CHECK(a != b);
    base::StreamingHash pieces;
    pieces.update("fr");
    pieces.update("ame");
    CHECK(pieces.hex() == a);
    CHECK_FALSE(base::isHashText("0123"));
    CHECK_FALSE(base::isHashText(std::string(32, 'g')));
}

TEST_CASE("a stamp reads back from its text, and malformed text is no stamp") {
    const fs::path dir = scratchDirectory("stamp-text");
    std::ofstream(dir / "s.toml") << "[[object]]\nname = \"o1\"\nmesh = \"cube\"\n";
    const sequence::RenderStamp stamp = stampOf(loadFile(dir / "s.toml"));
    const std::string text = stamp.text();
    CHECK(text.rfind("versor-stamp/1 scene=", 0) == 0);
    REQUIRE(sequence::RenderStamp::parse(text));
    CHECK(*sequence::RenderStamp::parse(text) == stamp);
    CHECK_FALSE(sequence::RenderStamp::parse(""));
    CHECK_FALSE(sequence::RenderStamp::parse(text.substr(0, text.size() - 1)));
    CHECK_FALSE(sequence::RenderStamp::parse(text + " "));
    CHECK_FALSE(sequence::RenderStamp::parse("versor-stamp/2" + text.substr(14)));
    std::string upper = text;
    upper[upper.find("scene=") + 6] = 'G';
    CHECK_FALSE(sequence::RenderStamp::parse(upper));
}

TEST_CASE("each input of the stamp changes its own part, and the mismatch says which") {
    const fs::path dir = scratchDirectory("stamp-parts");
    std::ofstream(dir / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "s.toml") << "[[object]]\nname = \"o2\"\nmesh = \"mesh.obj\"\n";
    const scene::Scene s = loadFile(dir / "s.toml");
    REQUIRE(s.inputFiles.size() == 1);
    const sequence::RenderStamp base = stampOf(s);
    CHECK(stampOf(s) == base);  // the same inputs, the same stamp
    CHECK_FALSE(sequence::staleReason(base, base));
    CHECK(sequence::staleReason(base, std::nullopt) == "no stamp");

    std::ofstream(dir / "s.toml") << "[[object]]\nname = \"o2\"\nmesh = \"mesh.obj\"\ncolor = [1, 0, 0]\n";
    CHECK(sequence::staleReason(base, stampOf(loadFile(dir / "s.toml"))) == "scene changed");
    std::ofstream(dir / "s.toml") << "[[object]]\nname = \"o2\"\nmesh = \"mesh.obj\"\n";

    // The same scene text, a mesh with other bytes under the same name.
    std::ofstream(dir / "mesh.obj") << "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK(sequence::staleReason(base, stampOf(s)) == "a file the scene reads changed");
    std::ofstream(dir / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    CHECK(stampOf(s) == base);

    CHECK(sequence::staleReason(base, stampOf(s, {64, 48, 1, ".png"})) == "options changed");
    CHECK(sequence::staleReason(base, stampOf(s, {64, 49, 4, ".png"})) == "options changed");
    CHECK(sequence::staleReason(base, stampOf(s, {64, 48, 4, ".tif"})) == "options changed");
    CHECK(sequence::staleReason(base, stampOf(s, kOptions, {"osmesa", "llvmpipe", "4.6 Mesa"})) == "GL renderer changed");
    const auto otherVersion = sequence::makeStamp(s, kOptions, "versor 9.9.9", {"osmesa", "llvmpipe", "4.5 Mesa"});
    REQUIRE(otherVersion);
    CHECK(sequence::staleReason(base, *otherVersion) == "versor version changed");

    // A file the scene read that is gone by the time of the stamp.
    fs::remove(dir / "mesh.obj");
    const auto gone = sequence::makeStamp(s, kOptions, "versor test", {});
    REQUIRE_FALSE(gone);
    CHECK_CONTAINS(gone.error().message, "mesh.obj");
}

TEST_CASE("the files a scene reads are recorded: meshes and data files of keys, each once") {
    const fs::path dir = scratchDirectory("stamp-inputs");
    std::ofstream(dir / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "log.csv") << "t,w,x,y,z\n0,1,0,0,0\n1,0,1,0,0\n";
    std::ofstream(dir / "s.toml") << "[[object]]\nname = \"o5\"\nmesh = \"mesh.obj\"\n[[object]]\nname = \"o6\"\nmesh = \"mesh.obj\"\n"
                                     "[[object]]\nname = \"o7\"\nmesh = \"cube\"\nkeys = { file = \"log.csv\", time = \"t\", wxyz = [\"w\", \"x\", \"y\", \"z\"] }\n";
    auto r = io::loadSceneFile((dir / "s.toml").string());
    std::string messages;
    for (const auto& d : r.diagnostics.all()) messages += base::format(d) + "\n";
    INFO(messages);
    REQUIRE(r.scene);
    REQUIRE(r.scene->inputFiles.size() == 2);
    CHECK(r.scene->inputFiles[0].filename() == "mesh.obj");
    CHECK(r.scene->inputFiles[1].filename() == "log.csv");
}
