// On llvmpipe, OSMesa, EGL surfaceless and EGL's device platform (on Mesa's
// software device) run the same driver: every frame of every example scene
// must come out the same pixel for pixel. Built only when the build has EGL
// (tests/cli/CMakeLists.txt); the OSMesa case only when it has OSMesa too.
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "run_command.hpp"
#include "versor/render/gl_context.hpp"

using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
struct Pixels {
    int width = 0, height = 0, channels = 0;
    std::vector<unsigned char> data;
};

Pixels decode(const fs::path& png) {
    auto in = OIIO::ImageInput::open(png.string());
    REQUIRE(in);
    const OIIO::ImageSpec& spec = in->spec();
    Pixels p{spec.width, spec.height, spec.nchannels, {}};
    p.data.resize(std::size_t(p.width) * std::size_t(p.height) * std::size_t(p.channels));
    REQUIRE(in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::UINT8, p.data.data()));
    return p;
}

// Renders every example scene with versor options `a` and `b` (each with
// its environment) and requires the same pixels in every frame.
// `label` keeps each case's scratch folders apart.
void requireSamePixels(const std::string& label, const std::string& a, const std::string& environmentA, const std::string& b,
                       const std::string& environmentB) {
    std::vector<fs::path> scenes;
    for (const auto& entry : fs::directory_iterator(VERSOR_SCENES_DIR))
        if (entry.path().extension() == ".toml") scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    REQUIRE(scenes.size() >= 5);
    for (const fs::path& scene : scenes) {
        const std::string name = scene.stem().string();
        INFO("scene " << name);
        const auto dirA = scratchDirectory("agree-a-" + label + "-" + name);
        const auto dirB = scratchDirectory("agree-b-" + label + "-" + name);
        REQUIRE(runVersor("render " + scene.string() + " -q " + a + " -o " + dirA.string(), environmentA).status == 0);
        REQUIRE(runVersor("render " + scene.string() + " -q " + b + " -o " + dirB.string(), environmentB).status == 0);
        std::vector<fs::path> frames;
        for (const auto& entry : fs::directory_iterator(dirA))  // the frames, not the run's manifest
            if (entry.path().extension() == ".png") frames.push_back(entry.path().filename());
        std::sort(frames.begin(), frames.end());
        REQUIRE_FALSE(frames.empty());
        std::size_t differing = 0;
        int largest = 0;
        for (const fs::path& frame : frames) {
            INFO("frame " << frame.string());
            const Pixels pa = decode(dirA / frame), pb = decode(dirB / frame);
            REQUIRE(pa.width == pb.width);
            REQUIRE(pa.height == pb.height);
            REQUIRE(pa.channels == pb.channels);
            // Equal frames, the usual case, are told by one memcmp; the
            // value-by-value count runs only for a frame that differs (a
            // byte loop is slow in the sanitizer build, and this test
            // compares some 200 million values).
            if (pa.data == pb.data) continue;
            for (std::size_t i = 0; i < pa.data.size(); ++i)
                if (pa.data[i] != pb.data[i]) {
                    ++differing;
                    largest = std::max(largest, std::abs(int(pa.data[i]) - int(pb.data[i])));
                }
        }
        INFO(frames.size() << " frames, " << differing << " channel values differ, by at most " << largest);
        CHECK(differing == 0);
        fs::remove_all(dirA);
        fs::remove_all(dirB);
    }
}

std::string backendOf(const fs::path& png) {
    auto in = OIIO::ImageInput::open(png.string());
    REQUIRE(in);
    return in->spec().get_string_attribute("versor:gl_backend");
}
}  // namespace

#if VERSOR_TEST_HAVE_OSMESA
TEST_CASE("OSMesa and EGL draw every frame of every example scene with the same pixels") {
    requireSamePixels("osmesa", "--backend osmesa", "", "--backend egl", "");
}
#endif

TEST_CASE("EGL's device platform on Mesa's software device draws every frame of every example scene as its surfaceless platform does") {
    const std::string software = std::string(versor::render::kSoftwareDeviceVariable) + "=1";
    const std::string unset = std::string(versor::render::kSoftwareDeviceVariable) + "=";
    // What each side ran: the device platform, and llvmpipe on the surfaceless platform.
    const auto probe = scratchDirectory("agree-probe");
    REQUIRE(runVersor("render --demo --frame 0 --size 32x24 -q --backend egl-device -o " + (probe / "device").string(), software).status == 0);
    CHECK(backendOf(probe / "device" / "frame_0000.png") == "egl-device");
    REQUIRE(runVersor("render --demo --frame 0 --size 32x24 -q --backend egl -o " + (probe / "surfaceless").string(), unset).status == 0);
    INFO("the comparison is of llvmpipe through each platform; --backend egl found a GPU here");
    REQUIRE(backendOf(probe / "surfaceless" / "frame_0000.png") == "egl-surfaceless");
    requireSamePixels("device", "--backend egl-device", software, "--backend egl", unset);
}
