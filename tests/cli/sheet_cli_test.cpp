// versor sheet: the tiles counted and found where the layout puts them,
// each the frame's pixels scaled down by whole blocks, each with a label
// under it; and bad input refused before a sheet is written.
#include <doctest/doctest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <map>
#include <sstream>

#include "run_command.hpp"
#include "test_files.hpp"
#include "text_checks.hpp"

using namespace versor::test;
namespace fs = std::filesystem;

namespace {
struct Picture {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;
    std::map<std::string, std::string> text;
    const unsigned char* at(int x, int y) const { return rgb.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3; }
};

Picture readPicture(const fs::path& path) {
    Picture p;
    auto in = OIIO::ImageInput::open(path.string());
    REQUIRE(in);
    const OIIO::ImageSpec spec = in->spec();
    p.width = spec.width;
    p.height = spec.height;
    p.rgb.resize(std::size_t(p.width) * std::size_t(p.height) * 3);
    REQUIRE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, p.rgb.data()));
    for (const auto& attribute : spec.extra_attribs) p.text[attribute.name().string()] = attribute.get_string();
    return p;
}

// "tiles=10 columns=4 ..." as numbers; "tile=64x48" as tile_w and tile_h.
std::map<std::string, int> layoutOf(const Picture& sheet) {
    std::map<std::string, int> out;
    std::istringstream words(sheet.text.at("versor:sheet"));
    std::string word;
    while (words >> word) {
        const auto eq = word.find('=');
        const std::string key = word.substr(0, eq), value = word.substr(eq + 1);
        if (key == "tile") {
            out["tile_w"] = std::stoi(value.substr(0, value.find('x')));
            out["tile_h"] = std::stoi(value.substr(value.find('x') + 1));
        } else {
            out[key] = std::stoi(value);
        }
    }
    return out;
}

const char* kSpinningCube = R"(
[output]
size = [64, 48]
samples = 1
fps = 10
frames = 10
background = [0.1, 0.1, 0.12]

[[object]]
name = "cube"
mesh = "cube"
color = [0.9, 0.6, 0.2]
spin = { axis = [0, 1, 0], speed = 36 }
)";

constexpr unsigned char kSheetGrey[3] = {43, 45, 49};

// Pixels of `sheet` in the rectangle that are not the sheet's grey.
int inked(const Picture& sheet, int x0, int y0, int width, int height) {
    int n = 0;
    for (int y = y0; y < y0 + height; ++y)
        for (int x = x0; x < x0 + width; ++x) {
            const unsigned char* p = sheet.at(x, y);
            n += p[0] != kSheetGrey[0] || p[1] != kSheetGrey[1] || p[2] != kSheetGrey[2];
        }
    return n;
}
}  // namespace

TEST_CASE("sheet of a folder: one tile a frame, where the layout puts it, with the frame's own pixels and a label") {
    const fs::path dir = scratchDirectory("sheet-folder");
    writeFile(dir / "cube.toml", kSpinningCube);
    // A preview written into the folder is not a frame: the sheet takes the folder's frames alone.
    REQUIRE(runVersor("render " + (dir / "cube.toml").string() + " -o " + (dir / "frames").string() + " --preview " +
                      (dir / "frames" / "preview.webp").string())
                .status == 0);
    REQUIRE(fs::exists(dir / "frames" / "preview.webp"));
    const auto r = runVersor("sheet " + (dir / "frames").string() + " -o " + (dir / "sheet.png").string() + " --grid 4x3");
    REQUIRE(r.status == 0);
    CHECK_CONTAINS(r.out, "10 frames, 4x3, tiles 64x48");
    const Picture sheet = readPicture(dir / "sheet.png");
    auto l = layoutOf(sheet);
    CHECK(l["tiles"] == 10);
    CHECK(l["columns"] == 4);
    CHECK(l["rows"] == 3);
    CHECK(l["scale"] == 1);  // four 64-pixel tiles fit the width whole
    CHECK(l["tile_w"] == 64);
    CHECK(l["tile_h"] == 48);
    CHECK(sheet.text.at("versor:frames") == "0,1,2,3,4,5,6,7,8,9");
    const int pad = l["padding"], label = l["label"];
    CHECK(sheet.width == pad + 4 * (64 + pad));
    CHECK(sheet.height == pad + 3 * (48 + label + pad));
    for (int i = 0; i < 12; ++i) {
        CAPTURE(i);
        const int x = pad + (i % 4) * (64 + pad), y = pad + (i / 4) * (48 + label + pad);
        if (i >= 10) {  // the cells past the last frame are empty
            CHECK(inked(sheet, x, y, 64, 48 + label) == 0);
            continue;
        }
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", i);
        const Picture frame = readPicture(dir / "frames" / name);
        int differing = 0;
        for (int fy = 0; fy < 48; ++fy)
            for (int fx = 0; fx < 64; ++fx)
                for (int c = 0; c < 3; ++c) differing += sheet.at(x + fx, y + fy)[c] != frame.at(fx, fy)[c];
        CHECK(differing == 0);
        CHECK(inked(sheet, x, y + 48, 64, label) > 20);       // the label
        CHECK(inked(sheet, x - pad, y, pad, 48) == 0);         // and nothing in the gap beside the tile
    }
}

TEST_CASE("sheet of a scene: frames spread over the cells, scaled down by whole blocks of pixels") {
    const fs::path dir = scratchDirectory("sheet-scene");
    const std::string scene = std::string(VERSOR_SCENES_DIR) + "/two-turns.toml";
    const auto spread = runVersor("sheet " + scene + " -o " + (dir / "spread.png").string() + " --grid 3x1 --frames 0-9");
    REQUIRE(spread.status == 0);
    CHECK(readPicture(dir / "spread.png").text.at("versor:frames") == "0,4,9");

    const auto r = runVersor("sheet " + scene + " -o " + (dir / "sheet.png").string() + " --grid 6x1 --frames 10-15");
    REQUIRE(r.status == 0);
    REQUIRE(runVersor("render " + scene + " --frames 10-15 -o " + (dir / "frames").string()).status == 0);
    const Picture sheet = readPicture(dir / "sheet.png");
    auto l = layoutOf(sheet);
    // Six 480-pixel frames side by side are wider than 1920 pixels; halved, they fit.
    CHECK(l["scale"] == 2);
    CHECK(l["tile_w"] == 240);
    CHECK(l["tile_h"] == 180);
    CHECK(sheet.width <= 1920);
    CHECK(sheet.text.at("versor:frames") == "10,11,12,13,14,15");
    const int pad = l["padding"];
    for (int i = 0; i < 6; ++i) {
        CAPTURE(i);
        char name[32];
        std::snprintf(name, sizeof name, "frame_%04d.png", 10 + i);
        const Picture frame = readPicture(dir / "frames" / name);
        const int x0 = pad + i * (240 + pad), y0 = pad;
        int worst = 0;
        for (int y = 0; y < 180; ++y)
            for (int x = 0; x < 240; ++x)
                for (int c = 0; c < 3; ++c) {
                    const int sum = frame.at(2 * x, 2 * y)[c] + frame.at(2 * x + 1, 2 * y)[c] + frame.at(2 * x, 2 * y + 1)[c] +
                                    frame.at(2 * x + 1, 2 * y + 1)[c];
                    worst = std::max(worst, std::abs(int(sheet.at(x0 + x, y0 + y)[c]) - (sum + 2) / 4));
                }
        CHECK(worst == 0);
        CHECK(inked(sheet, x0, y0 + 180, 240, l["label"]) > 40);
    }
}

TEST_CASE("sheet: a bad grid, output, folder or font is refused and no sheet is written") {
    const fs::path dir = scratchDirectory("sheet-bad");
    writeFile(dir / "cube.toml", kSpinningCube);
    const std::string scene = (dir / "cube.toml").string(), out = " -o " + (dir / "s.png").string();
    for (const char* grid : {"0x3", "6", "3x0", "65x1", "axb", "2x2x2"}) {
        CAPTURE(grid);
        const auto r = runVersor("sheet " + scene + out + " --grid " + grid);
        CHECK(r.status == 2);
        CHECK_CONTAINS(r.err, "--grid: expected COLUMNSxROWS with each 1 to 64");
    }
    const auto jpeg = runVersor("sheet " + scene + " -o " + (dir / "s.jpg").string());
    CHECK(jpeg.status == 2);
    CHECK_CONTAINS(jpeg.err, "expected a file name ending in .png");
    fs::create_directories(dir / "empty");
    const auto empty = runVersor("sheet " + (dir / "empty").string() + out);
    CHECK(empty.status == 2);
    CHECK_CONTAINS(empty.err, "no image files");
    REQUIRE(runVersor("render " + scene + " --frames 0-1 -o " + (dir / "mixed").string()).status == 0);
    REQUIRE(runVersor("render " + scene + " --frames 2 --size 32x24 -o " + (dir / "mixed").string()).status == 0);
    const auto mixed = runVersor("sheet " + (dir / "mixed").string() + out);
    CHECK(mixed.status == 2);
    CHECK_CONTAINS(mixed.err, "frame_0002.png is 32x24, but the first frame on the sheet is 64x48");
    const auto range = runVersor("sheet " + scene + out + " --frames 5-20");
    CHECK(range.status == 2);
    CHECK_CONTAINS(range.err, "--frames");
    const auto font = runVersor("sheet " + scene + out, "VERSOR_FONT=" + (dir / "gone.ttf").string());
    CHECK(font.status == 3);
    CHECK_CONTAINS(font.err, "gone.ttf");
    CHECK_CONTAINS(font.err, "fonts-dejavu-core");
    const auto backend = runVersor("sheet " + scene + out + " --backend vulkan");
    CHECK(backend.status == 2);
    CHECK_CONTAINS(backend.err, "unknown backend \"vulkan\"; expected auto, egl, egl-device or osmesa");
    CHECK_FALSE(fs::exists(dir / "s.png"));
    CHECK_FALSE(fs::exists(dir / "s.jpg"));
}

#if VERSOR_TEST_HAVE_EGL && VERSOR_TEST_HAVE_OSMESA
TEST_CASE("sheet of a scene draws the same sheet on either GL backend") {
    const fs::path dir = scratchDirectory("sheet-backends");
    writeFile(dir / "cube.toml", kSpinningCube);
    const std::string scene = (dir / "cube.toml").string();
    REQUIRE(runVersor("sheet " + scene + " --grid 2x2 --backend osmesa -o " + (dir / "osmesa.png").string()).status == 0);
    REQUIRE(runVersor("sheet " + scene + " --grid 2x2 --backend egl -o " + (dir / "egl.png").string()).status == 0);
    OIIO::ImageBuf a((dir / "osmesa.png").string()), b((dir / "egl.png").string());
    REQUIRE(a.read(0, 0, true, OIIO::TypeDesc::UINT8));
    REQUIRE(b.read(0, 0, true, OIIO::TypeDesc::UINT8));
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, 0.0f, 0.0f);
    CHECK(r.nfail == 0);
    CHECK(r.maxerror == 0.0);
}
#endif

TEST_CASE("sheet --frames takes the lists and steps of render --frames, from a scene and from a folder") {
    const fs::path dir = scratchDirectory("sheet-frame-lists");
    writeFile(dir / "cube.toml", kSpinningCube);
    const std::string scene = (dir / "cube.toml").string();
    struct Case {
        const char* list;
        const char* grid;    // a cell for each frame, so that every frame is on the sheet
        const char* frames;  // the frames the list names, written out by hand from the grammar
    } cases[] = {
        {"0,3,7-9", "5x1", "0,3,7,8,9"},
        {"1-9:4", "3x1", "1,5,9"},  // 1, 1+4, 1+8
        {"8,0-4:2", "4x1", "0,2,4,8"},
    };
    for (const Case& c : cases) {
        INFO(c.list);
        const auto r = runVersor("sheet " + scene + " -o " + (dir / "scene.png").string() + " --grid " + c.grid + " --frames " + c.list);
        REQUIRE(r.status == 0);
        CHECK(readPicture(dir / "scene.png").text.at("versor:frames") == c.frames);
    }
    // A folder's files are chosen by the number in their names, with the same grammar.
    REQUIRE(runVersor("render " + scene + " -o " + (dir / "frames").string()).status == 0);
    for (const Case& c : cases) {
        INFO(c.list);
        const auto r = runVersor("sheet " + (dir / "frames").string() + " -o " + (dir / "folder.png").string() + " --grid " + c.grid +
                                 " --frames " + c.list);
        REQUIRE(r.status == 0);
        CHECK(readPicture(dir / "folder.png").text.at("versor:frames") == c.frames);
    }
    for (const std::string& input : {scene, (dir / "frames").string()})
        for (const char* bad : {"0,,3", "0-9:0", "3:2"}) {
            INFO(input << " --frames " << bad);
            const auto r = runVersor("sheet " + input + " -o " + (dir / "bad.png").string() + " --frames " + bad);
            CHECK(r.status == 2);
            CHECK_CONTAINS(r.err, "versor sheet: --frames: ");
            CHECK_FALSE(fs::exists(dir / "bad.png"));
        }
}
