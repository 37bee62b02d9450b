// A glTF asset given to the commands as the scene itself.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>
#include <vector>

#include <OpenImageIO/imagebuf.h>

#include "gltf_fixture.hpp"
#include "run_command.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using versor::test::bytesOf;
using versor::test::runVersor;
using versor::test::scratchDirectory;
namespace fs = std::filesystem;

namespace {
/// A PNG's pixels, 8 bits a channel (empty when it cannot be read).
std::vector<unsigned char> pixelsOf(const fs::path& p) {
    OIIO::ImageBuf image(p.string());
    if (!image.read(0, 0, true, OIIO::TypeDesc::UINT8)) return {};
    const OIIO::ImageSpec& spec = image.spec();
    std::vector<unsigned char> out(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    if (!image.get_pixels(image.roi(), OIIO::TypeDesc::UINT8, out.data())) return {};
    return out;
}

/// One triangle turning 90° about z over a second (LINEAR, two keys).
std::string turningTriangle() {
    versor::test::GltfFixture f;
    const int mesh = f.triangleMesh();
    const int times = f.floats({0, 1}, "SCALAR");
    const float s = float(std::sin(std::numbers::pi / 4)), c = float(std::cos(std::numbers::pi / 4));
    const int keys = f.floats({0, 0, 0, 1, 0, 0, s, c}, "VEC4");
    return f.json("{\"name\":\"blade\",\"mesh\":" + std::to_string(mesh) + "}",
                  "{\"samplers\":[{\"input\":" + std::to_string(times) + ",\"output\":" + std::to_string(keys) +
                      "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"rotation\"}}]}");
}
}  // namespace

TEST_CASE("glTF: an animated asset renders as the same motion written as TOML keys, byte for byte") {
    const auto dir = scratchDirectory("gltf-render");
    versor::test::writeFile(dir / "blade.gltf", turningTriangle());
    // The same mesh (the glTF's geometry) and the same keys in a TOML scene.
    versor::test::writeFile(dir / "blade.toml",
                            "[[object]]\nname = \"blade\"\nmesh = \"blade.gltf\"\n"
                            "keys = [{ time = 0, axis = [0, 0, 1], angle = 0 }, { time = 1, axis = [0, 0, 1], angle = 90 }]\n");
    const auto validate = runVersor("validate " + (dir / "blade.gltf").string());
    CHECK(validate.status == 0);
    CHECK_CONTAINS(validate.out, "31 frames");
    CHECK_CONTAINS(validate.out, "animations[0].channels[0]: rotation, LINEAR, 2 keys, 0 s to 1 s");
    const std::string frames = " --frames 0-30 --size 96x72 -q";
    REQUIRE(runVersor("render " + (dir / "blade.gltf").string() + " -o " + (dir / "from-gltf").string() + frames).status == 0);
    REQUIRE(runVersor("render " + (dir / "blade.toml").string() + " -o " + (dir / "from-toml").string() + frames).status == 0);
    for (const char* name : {"frame_0000.png", "frame_0007.png", "frame_0015.png", "frame_0030.png"}) {
        CAPTURE(name);
        const auto a = pixelsOf(dir / "from-gltf" / name), b = pixelsOf(dir / "from-toml" / name);
        REQUIRE(a.size() == 96u * 72 * 3);  // opaque background: RGB
        CHECK(a == b);  // the pixels; the files' metadata may name the scene
        // Not a blank frame: the triangle covers some pixels.
        std::size_t lit = 0;
        for (std::size_t i = 0; i < a.size(); i += 3) lit += a[i] > 100;
        CHECK(lit > 50);
    }
    // And the frames move: the first and the last differ.
    CHECK(bytesOf(dir / "from-gltf" / "frame_0000.png") != bytesOf(dir / "from-gltf" / "frame_0030.png"));
}

namespace {
// The numbers after `key` in a JSON line ("wxyz":[a,b,c,d]).
std::vector<double> numbersAfter(const std::string& line, const std::string& key) {
    std::vector<double> out;
    std::size_t at = line.find("\"" + key + "\":[");
    if (at == std::string::npos) return out;
    const char* p = line.c_str() + at + key.size() + 4;
    while (*p && *p != ']') {
        char* end = nullptr;
        out.push_back(std::strtod(p, &end));
        p = *end == ',' ? end + 1 : end;
    }
    return out;
}
}  // namespace

TEST_CASE("sample: a matrix node's rotation is decomposed from its matrix, and morph weights are printed") {
    const auto dir = scratchDirectory("gltf-sample-matrix");
    versor::test::GltfFixture f;
    const int position = f.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
    const int up = f.floats({0, 0, 0, 0, 0, 0, 0, 1, 0}, "VEC3");
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"targets\":[{\"POSITION\":" +
           std::to_string(up) + "}]}],\"weights\":[0.25]}");
    // Khronos Cameras' Z_UP: -90° about x, here with a scale of 2 and a translation; column-major.
    const std::string matrix = "[2,0,0,0, 0,0,-2,0, 0,2,0,0, 1,2,3,1]";
    versor::test::writeFile(dir / "m.gltf", f.json("{\"name\":\"z_up\",\"mesh\":0,\"matrix\":" + matrix + "}", ""));
    const auto r = runVersor("sample " + (dir / "m.gltf").string());
    REQUIRE(r.status == 0);
    const auto wxyz = numbersAfter(r.out, "wxyz");
    REQUIRE(wxyz.size() == 4);
    // -90° about x: (cos 45°, -sin 45°, 0, 0), up to sign.
    const double h = std::sqrt(0.5), sign = wxyz[0] < 0 ? -1 : 1;
    CHECK(std::abs(sign * wxyz[0] - h) < 1e-15);
    CHECK(std::abs(sign * wxyz[1] + h) < 1e-15);
    CHECK(wxyz[2] == 0);
    CHECK(wxyz[3] == 0);
    CHECK_NOT_CONTAINS(r.out, "-0,");  // zeros print as 0
    CHECK(numbersAfter(r.out, "weights") == std::vector<double>{0.25});
    const auto csv = runVersor("sample " + (dir / "m.gltf").string() + " --format csv");
    CHECK_CONTAINS(csv.out, ",weights\n");
    CHECK_CONTAINS(csv.out, ",0.25\n");
}

TEST_CASE("glTF: a bad asset or an unknown --animation is bad input naming the fault") {
    const auto dir = scratchDirectory("gltf-errors");
    versor::test::writeFile(dir / "blade.gltf", turningTriangle());
    const auto unknown = runVersor("render " + (dir / "blade.gltf").string() + " --animation wave -o " + (dir / "out").string());
    CHECK(unknown.status == 2);
    CHECK_CONTAINS(unknown.err, "error: animations: no animation named or numbered wave; the file has 0");
    CHECK_FALSE(fs::exists(dir / "out" / "frame_0000.png"));
    versor::test::writeFile(dir / "broken.gltf", "{\"asset\":{\"version\":\"2.0\"},\"nodes\":[{\"children\":[0]}]}");
    const auto broken = runVersor("validate " + (dir / "broken.gltf").string());
    CHECK(broken.status == 2);
    CHECK_CONTAINS(broken.err, "broken.gltf: error: nodes: every node is another's child");
    versor::test::writeFile(dir / "notjson.glb", "glTF but not really");
    CHECK(runVersor("validate " + (dir / "notjson.glb").string()).status == 2);
}

TEST_CASE("export: a scene written as glTF renders as the scene does, and a wrong file name is bad input") {
    const auto dir = scratchDirectory("gltf-export");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/hierarchy.toml";
    const auto exported = runVersor("export " + scene + " -o " + (dir / "hierarchy.glb").string());
    CHECK(exported.status == 0);
    CHECK(exported.out.find("versor export: 2 objects, 61 frames, to ") == 0);
    REQUIRE(runVersor("render " + scene + " --frames 0-60 -q -o " + (dir / "toml").string()).status == 0);
    REQUIRE(runVersor("render " + (dir / "hierarchy.glb").string() + " --frames 0-60 -q -o " + (dir / "glb").string()).status == 0);
    for (const char* name : {"frame_0000.png", "frame_0030.png", "frame_0060.png"}) {
        CAPTURE(name);
        // The same frame size and rate come back from the asset; within versor's default tolerances.
        const auto same = runVersor("diff " + (dir / "toml" / name).string() + " " + (dir / "glb" / name).string());
        CHECK(same.status == 0);
    }
    const auto wrong = runVersor("export " + scene + " -o " + (dir / "hierarchy.obj").string());
    CHECK(wrong.status == 2);
    CHECK_CONTAINS(wrong.err, "expected a file name ending in .glb or .gltf");
    CHECK_FALSE(fs::exists(dir / "hierarchy.obj"));
    // A missing folder and a folder in the file's place are bad input, exit 2, as for plot, sheet, diff and --preview.
    const auto missing = runVersor("export " + scene + " -o " + (dir / "missing" / "h.glb").string());
    CHECK(missing.status == 2);
    CHECK_CONTAINS(missing.err, "does not exist");
    fs::create_directories(dir / "folder.glb");
    const auto onto = runVersor("export " + scene + " -o " + (dir / "folder.glb").string());
    CHECK(onto.status == 2);
    CHECK_CONTAINS(onto.err, "is a folder");
    CHECK(fs::is_directory(dir / "folder.glb"));
}
