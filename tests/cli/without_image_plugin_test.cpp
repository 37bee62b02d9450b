// The versor command as VERSOR_WITH_OIIO=OFF builds it (make demo): the same
// objects as versor, linked with the loader that has no plugin to load
// (cli/CMakeLists.txt, versor_without_image_plugin). What needs no image
// library works and gives the same bytes as the full command; what needs it
// fails with exit 3, saying the build has no plugin rather than that a file
// is missing, and writes nothing.
#include <doctest/doctest.h>

#include <string>

#include "run_command.hpp"
#include "text_checks.hpp"

namespace fs = std::filesystem;
using versor::test::scratchDirectory;

namespace {
versor::test::CommandResult run(const std::string& binary, const std::string& arguments) {
    static int counter = 0;
    const fs::path out = fs::temp_directory_path() / ("versor-noplugin-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    const int raw = std::system((binary + " " + arguments + " >" + out.string() + ".out 2>" + out.string() + ".err").c_str());
    versor::test::CommandResult r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, versor::test::bytesOf(out.string() + ".out"),
                                  versor::test::bytesOf(out.string() + ".err")};
    fs::remove(out.string() + ".out");
    fs::remove(out.string() + ".err");
    return r;
}

versor::test::CommandResult plain(const std::string& arguments) { return run(VERSOR_BINARY_WITHOUT_PLUGIN, arguments); }

// What every refusal says: the build has no plugin, PNG works, and how to get one.
void checkRefusal(const versor::test::CommandResult& r) {
    INFO("stderr: " << r.err);
    CHECK(r.status == 3);
    CHECK_CONTAINS(r.err, "this versor was built without its image plugin (OpenImageIO): PNG works");
    CHECK_CONTAINS(r.err, "-DVERSOR_WITH_OIIO=ON");
    CHECK(r.err.find("is missing") == std::string::npos);  // nothing to reinstall
}
}  // namespace

TEST_CASE("built without its image plugin, versor renders the same PNG bytes as the full command, and verify and resume work") {
    const fs::path dir = scratchDirectory("without-plugin-png");
    const std::string frames = "render --demo --frames 0-2 --size 64x48 -q -o ";
    REQUIRE(run(VERSOR_BINARY, frames + (dir / "full").string()).status == 0);
    const auto r = plain(frames + (dir / "plain").string());
    INFO("stderr: " << r.err);
    REQUIRE(r.status == 0);
    for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png"}) {
        INFO(name);
        const std::string full = versor::test::bytesOf(dir / "full" / name);
        CHECK(!full.empty());
        CHECK(versor::test::bytesOf(dir / "plain" / name) == full);
    }
    CHECK(plain("verify " + (dir / "plain").string()).status == 0);
    // A frame lost: --resume draws it again and keeps the two that carry this render's stamp.
    fs::remove(dir / "plain" / "frame_0001.png");
    const auto resumed = plain(frames + (dir / "plain").string() + " --resume");
    INFO("resume stderr: " << resumed.err);
    CHECK(resumed.status == 0);
    CHECK(versor::test::bytesOf(dir / "plain" / "frame_0001.png") == versor::test::bytesOf(dir / "full" / "frame_0001.png"));
    CHECK(plain("verify " + (dir / "plain").string()).status == 0);
}

TEST_CASE("built without its image plugin, versor checks PNG goldens") {
    const fs::path dir = scratchDirectory("without-plugin-check");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/two-turns.toml";
    const auto r = plain("check " + scene + " --golden " + VERSOR_GOLDEN_DIR + "/two-turns");
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.status == 0);
}

TEST_CASE("built without its image plugin, a TIFF render, a PNG plot and a contact sheet are exit 3 saying so, writing nothing") {
    const fs::path dir = scratchDirectory("without-plugin-refusals");
    checkRefusal(plain("render --demo --frame 0 --size 32x24 -q --pattern frame_####.tif -o " + (dir / "tiff").string()));
    CHECK_FALSE(fs::exists(dir / "tiff" / "frame_0000.tif"));
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/two-turns.toml";
    checkRefusal(plain("plot " + scene + " -o " + (dir / "plot.png").string()));
    CHECK_FALSE(fs::exists(dir / "plot.png"));
    // An SVG plot draws no raster text: it needs no plugin.
    CHECK(plain("plot " + scene + " -o " + (dir / "plot.svg").string()).status == 0);
    REQUIRE(run(VERSOR_BINARY, "render --demo --frames 0-1 --size 32x24 -q -o " + (dir / "frames").string()).status == 0);
    checkRefusal(plain("sheet " + (dir / "frames").string() + " -o " + (dir / "sheet.png").string()));
    CHECK_FALSE(fs::exists(dir / "sheet.png"));
}

TEST_CASE("built without its image plugin, a scene with a label is exit 3 before any frame, never an unlabelled frame") {
    const fs::path dir = scratchDirectory("without-plugin-label");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/two_vehicles.toml";
    const auto r = plain("render " + scene + " --frames 0-1 -q -o " + (dir / "frames").string());
    checkRefusal(r);
    CHECK_CONTAINS(r.err, "[output] label");
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0000.png"));
    CHECK_FALSE(fs::exists(dir / "frames" / "frame_0001.png"));
}
