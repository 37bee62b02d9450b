// Frame files as other programs see them: alpha that composites to what the
// GL drew, in every format that holds alpha.
#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "render_test_support.hpp"
#include "versor/render/render_job.hpp"

using namespace versor;
namespace fs = std::filesystem;

namespace {
const std::atomic<bool> kNeverStop{false};

fs::path freshDirectory(const std::string& name) {
    const fs::path dir = fs::path(VERSOR_TEST_OUTPUT_DIR) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// A cube of colour (47, 118, 178) in sRGB, turned so every edge is diagonal,
// with 4x multisampling: its edge pixels are partly covered.
std::string cubeOn(const std::string& background) {
    return "[output]\nsize = [64, 48]\nfps = 10\nframes = 2\nsamples = 4\nbackground = " + background +
           "\n[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.1843, 0.4627, 0.698]\n"
           "rotation = { euler = [30, 40, 10], order = \"XYZ\" }\n";
}

/// Renders frame 1 of `sceneText` into `dir` as `pattern` and returns the file's path.
std::string renderFrame(const std::string& sceneText, const fs::path& dir, const std::string& pattern) {
    const auto s = test::parseScene(sceneText);
    fs::create_directories(dir);
    render::RenderRequest r;
    r.outputDirectory = dir.string();
    std::string error;
    r.pattern = *render::FramePattern::parse(pattern, error);
    r.frames = {1};
    r.size = {s.output.width, s.output.height, s.output.samples};
    r.software = "versor test";
    render::renderSequence(s, r, {}, kNeverStop);
    return (dir / r.pattern.fileName(1)).string();
}

struct Pixels {
    int width = 0, height = 0, channels = 0;
    std::vector<float> values;  ///< top row first, 0..255
    float at(int x, int y, int c) const { return values[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)]; }
};

/// The file's pixels; `asStored` keeps alpha as the file holds it, otherwise
/// OpenImageIO premultiplies colour by alpha as it reads.
Pixels readPixels(const std::string& path, bool asStored) {
    OIIO::ImageSpec config;
    if (asStored) config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    REQUIRE_MESSAGE(in, OIIO::geterror());
    Pixels p{in->spec().width, in->spec().height, in->spec().nchannels, {}};
    p.values.resize(std::size_t(p.width) * std::size_t(p.height) * std::size_t(p.channels));
    REQUIRE(in->read_image(0, 0, 0, p.channels, OIIO::TypeDesc::FLOAT, p.values.data()));
    for (float& v : p.values) v *= 255;
    return p;
}
}  // namespace

TEST_CASE("a transparent PNG's straight colour composited over black is the frame rendered on black, edges included") {
    const fs::path dir = freshDirectory("alpha-png");
    const Pixels clear = readPixels(renderFrame(cubeOn("[0, 0, 0, 0]"), dir / "clear", "frame_####.png"), true);
    const Pixels black = readPixels(renderFrame(cubeOn("[0, 0, 0]"), dir / "black", "frame_####.png"), true);
    REQUIRE(clear.channels == 4);
    REQUIRE(black.channels == 3);
    REQUIRE(clear.width == black.width);
    REQUIRE(clear.height == black.height);
    int edges = 0, wrong = 0;
    std::ostringstream worst;
    for (int y = 0; y < clear.height; ++y)
        for (int x = 0; x < clear.width; ++x) {
            const float a = clear.at(x, y, 3);
            if (a > 0 && a < 255) ++edges;
            for (int c = 0; c < 3; ++c) {
                // Straight colour over black: colour × alpha, in whole levels.
                const float over = std::round(clear.at(x, y, c) * a / 255);
                if (std::abs(over - black.at(x, y, c)) > 1) {
                    if (!wrong++)
                        worst << "pixel (" << x << ", " << y << ") channel " << c << ": file holds " << clear.at(x, y, c)
                              << " at alpha " << a << ", which over black is " << over << "; on black it is " << black.at(x, y, c);
                }
            }
        }
    INFO(worst.str());
    CHECK(edges > 40);  // the cube's outline, partly covered: the pixels this is about
    CHECK(wrong == 0);
}

TEST_CASE("every format that holds alpha, read premultiplied, gives the frame rendered on black") {
    const fs::path dir = freshDirectory("alpha-formats");
    const Pixels black = readPixels(renderFrame(cubeOn("[0, 0, 0]"), dir / "black", "frame_####.png"), false);
    for (const char* extension : {"png", "tif", "tga", "exr"}) {
        CAPTURE(extension);
        const Pixels clear =
            readPixels(renderFrame(cubeOn("[0, 0, 0, 0]"), dir / extension, std::string("f_#.") + extension), false);
        REQUIRE(clear.channels == 4);
        float largest = 0;
        int edges = 0;
        for (int y = 0; y < clear.height; ++y)
            for (int x = 0; x < clear.width; ++x) {
                const float a = clear.at(x, y, 3);
                edges += a > 0.5f && a < 254.5f ? 1 : 0;
                for (int c = 0; c < 3; ++c) largest = std::max(largest, std::abs(clear.at(x, y, c) - black.at(x, y, c)));
            }
        CHECK(edges > 40);
        CHECK(largest <= 1.0f);
    }
}
