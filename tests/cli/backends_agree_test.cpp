// On llvmpipe, OSMesa and EGL surfaceless run the same driver: every frame
// of every example scene must come out the same pixel for pixel. Built
// only when the build has both backends (tests/cli/CMakeLists.txt).
#include <doctest/doctest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "run_command.hpp"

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
}  // namespace

TEST_CASE("OSMesa and EGL draw every frame of every example scene with the same pixels") {
    std::vector<fs::path> scenes;
    for (const auto& entry : fs::directory_iterator(VERSOR_SCENES_DIR))
        if (entry.path().extension() == ".toml") scenes.push_back(entry.path());
    std::sort(scenes.begin(), scenes.end());
    REQUIRE(scenes.size() >= 5);
    for (const fs::path& scene : scenes) {
        const std::string name = scene.stem().string();
        INFO("scene " << name);
        const auto osmesa = scratchDirectory("agree-osmesa-" + name), egl = scratchDirectory("agree-egl-" + name);
        REQUIRE(runVersor("render " + scene.string() + " -q --backend osmesa -o " + osmesa.string()).status == 0);
        REQUIRE(runVersor("render " + scene.string() + " -q --backend egl -o " + egl.string()).status == 0);
        std::vector<fs::path> frames;
        for (const auto& entry : fs::directory_iterator(osmesa))  // the frames, not the run's manifest
            if (entry.path().extension() == ".png") frames.push_back(entry.path().filename());
        std::sort(frames.begin(), frames.end());
        REQUIRE_FALSE(frames.empty());
        std::size_t differing = 0;
        int largest = 0;
        for (const fs::path& frame : frames) {
            INFO("frame " << frame.string());
            const Pixels a = decode(osmesa / frame), b = decode(egl / frame);
            REQUIRE(a.width == b.width);
            REQUIRE(a.height == b.height);
            REQUIRE(a.channels == b.channels);
            for (std::size_t i = 0; i < a.data.size(); ++i)
                if (a.data[i] != b.data[i]) {
                    ++differing;
                    largest = std::max(largest, std::abs(int(a.data[i]) - int(b.data[i])));
                }
        }
        INFO(frames.size() << " frames, " << differing << " channel values differ, by at most " << largest);
        CHECK(differing == 0);
        fs::remove_all(osmesa);
        fs::remove_all(egl);
    }
}
