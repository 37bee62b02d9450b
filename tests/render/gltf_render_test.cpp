// What glTF skins, textures and materials must show on small frames: an arm
// whose forearm a joint bends, a checker texture's squares, a cut-out and a
// blend, each where the geometry says, computed in the test.
#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gltf_fixture.hpp"
#include "render_test_support.hpp"
#include "test_files.hpp"
#include "versor/base/errors.hpp"
#include "versor/io/gltf_export.hpp"
#include "text_checks.hpp"
#include "texture_images.hpp"

using namespace versor;
using namespace versor::test;
using image::Image;

namespace {

// The orthographic front view of kOrthographicFront: world (x, y) on z = 0
// is seen at pixel (32 + 16x, 32 − 16y), y from the top.
int px(double x) { return int(std::floor(32 + 16 * x)); }
int py(double y) { return int(std::floor(32 - 16 * y)); }
bool objectAt(const Image& image, double x, double y) { return isObject(image, px(x), py(y), kBackground); }

// A TOML scene placing `asset` (written to a scratch folder with its files)
// in the orthographic front view.
scene::Scene placed(const std::string& folder, const std::string& asset, const std::string& more = "") {
    const auto dir = scratchDirectory(folder);
    { std::ofstream(dir / "asset.gltf") << asset; }
    const std::string text = std::string(kOrthographicFront) + "[[object]]\nname = \"a\"\nasset = \"asset.gltf\"\n" + more;
    auto r = io::loadSceneText(text, (dir / "scene.toml").string(), dir.string());
    std::string messages;
    for (const auto& d : r.diagnostics.all()) messages += base::format(d) + "\n";
    INFO(messages);
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

std::string loadError(const std::string& folder, const std::string& asset) {
    const auto dir = scratchDirectory(folder);
    { std::ofstream(dir / "asset.gltf") << asset; }
    const auto r = io::loadSceneFile((dir / "asset.gltf").string());
    std::string messages;
    for (const auto& d : r.diagnostics.all()) messages += base::format(d) + "\n";
    return r.scene ? "" : messages;
}

// A strip along +x from 0 to 2, 0.2 tall, in columns at x = 0, 1, 2 (two
// vertices each, y = ±0.1). Joint 0 is the root at the origin, joint 1 the
// elbow at (1, 0, 0); the columns at x = 0 follow the root, those at 1 and 2
// the elbow. The elbow turns 90° about +z over 1 s, so the forearm, from
// (1, 0) to (2, 0) at first, ends from (1, 0) to (1, 1). The mesh's own node
// is moved far away: the spec says a skinned mesh's node transform is not
// applied, so the arm is drawn where its joints are.
struct Arm {
    std::string json;
};
Arm arm(const std::string& jointsType = "UBYTE", const std::string& weightsType = "FLOAT", std::size_t jointCount = 2,
        bool inverseBind = true) {
    GltfFixture f;
    const int position = f.floats({0, -0.1f, 0, 0, 0.1f, 0, 1, -0.1f, 0, 1, 0.1f, 0, 2, -0.1f, 0, 2, 0.1f, 0}, "VEC3", true);
    const std::vector<std::uint8_t> j8 = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
    const int joints = jointsType == "UBYTE" ? f.ubytes(j8, "VEC4") : f.ushorts(std::vector<std::uint16_t>(j8.begin(), j8.end()), "VEC4");
    int weights;
    if (weightsType == "FLOAT") {
        // Not summing to 1 (2, 0, 0, 0): versor normalizes them.
        weights = f.floats({2, 0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0, 0, 0}, "VEC4");
    } else {
        std::vector<std::uint16_t> w(24, 0);
        for (std::size_t v = 0; v < 6; ++v) w[4 * v] = 65535;
        weights = weightsType == "USHORT" ? f.ushorts(w, "VEC4", true)
                                          : f.ubytes(std::vector<std::uint8_t>(24, 0), "VEC4", true);  // all zero: an error
    }
    const int indices = f.indices({0, 2, 3, 0, 3, 1, 2, 4, 5, 2, 5, 3});
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + ",\"JOINTS_0\":" + std::to_string(joints) +
           ",\"WEIGHTS_0\":" + std::to_string(weights) + "},\"indices\":" + std::to_string(indices) + ",\"material\":0}]}");
    f.materials = "{\"doubleSided\":true,\"extensions\":{\"KHR_materials_unlit\":{}}}";
    // Inverse bind matrices: the root's identity, the elbow's T(−1, 0, 0) (column-major).
    // Any further joints are the elbow again, with its matrix.
    std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (std::size_t j = 1; j < jointCount; ++j) ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1});
    const int bind = f.floats(ibm, "MAT4");
    const int times = f.floats({0, 1}, "SCALAR");
    const int turns = f.floats({0, 0, 0, 1, 0, 0, 0.70710678f, 0.70710678f}, "VEC4");
    std::string jointList = "0,1";
    for (std::size_t j = 2; j < jointCount; ++j) jointList += ",1";
    f.topLevel = "\"skins\":[{\"joints\":[" + jointList + "]" + (inverseBind ? ",\"inverseBindMatrices\":" + std::to_string(bind) : "") + "}]";
    const std::string nodes = "{\"name\":\"root\",\"children\":[1]},{\"name\":\"elbow\",\"translation\":[1,0,0]},"
                              "{\"name\":\"skinned\",\"mesh\":0,\"skin\":0,\"translation\":[50,50,0]}";
    const std::string animation = "{\"samplers\":[{\"input\":" + std::to_string(times) + ",\"output\":" + std::to_string(turns) +
                                  ",\"interpolation\":\"LINEAR\"}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":1,\"path\":\"rotation\"}}]}";
    return {f.json(nodes, animation, "{\"nodes\":[0,2]}")};
}

}  // namespace

TEST_CASE("glTF skin: the elbow joint bends the forearm, the skinned node's own transform ignored") {
    for (const auto& [joints, weights] : {std::pair{"UBYTE", "FLOAT"}, {"USHORT", "USHORT"}}) {
        CAPTURE(joints);
        CAPTURE(weights);
        const scene::Scene s = placed("gltf-skin", arm(joints, weights).json);
        const Image straight = renderImage(s, 0);
        // At t = 0 the arm lies along +x from 0 to 2.
        for (double x : {0.2, 0.8, 1.2, 1.8}) CHECK(objectAt(straight, x, 0));
        CHECK_FALSE(objectAt(straight, 1.0, 0.6));
        CHECK_FALSE(objectAt(straight, 0.5, 0.5));
        // At t = 1 the forearm points up: from (1, 0) to (1, 1), 0.2 wide.
        const Image bent = renderImage(s, 1);
        CHECK(objectAt(bent, 0.5, 0));                   // the upper arm stays
        for (double y : {0.3, 0.6, 0.9}) CHECK(objectAt(bent, 1.0, y));
        CHECK_FALSE(objectAt(bent, 1.0, 1.2));           // past the tip
        CHECK_FALSE(objectAt(bent, 1.6, 0));             // where the forearm was
        CHECK_FALSE(objectAt(bent, 1.3, 0.6));           // beside it
        // Halfway, 45°: the tip at (1 + cos 45°, sin 45°).
        const Image half = renderImage(s, 0.5);
        CHECK(objectAt(half, 1 + 0.6 * std::cos(M_PI / 4), 0.6 * std::sin(M_PI / 4)));
        CHECK_FALSE(objectAt(half, 1.0, 0.6));
        CHECK_FALSE(objectAt(half, 1.6, 0));
        // Export would lose the skin, so it refuses the scene.
        const auto refusal = io::exportRefusal(s);
        REQUIRE(refusal);
        CHECK_CONTAINS(*refusal, "\"a/skinned\" is skinned (skins[0]); versor export does not write skins");
    }
}

TEST_CASE("glTF skin: without inverseBindMatrices each joint's bind matrix is the identity") {
    // The elbow's vertices are then placed by the elbow's world alone: T(1, 0, 0) moves
    // the forearm's columns (x = 1, 2) to x = 2, 3 at t = 0.
    const scene::Scene s = placed("gltf-skin-identity", arm("UBYTE", "FLOAT", 2, false).json);
    const Image image = renderImage(s, 0);
    CHECK(objectAt(image, 1.9, 0.0));  // beyond the bind pose's tip at 2: only with the elbow's T(1, 0, 0)
    CHECK(objectAt(image, 0.5, 0.0));  // the root's columns (0 and 1 → 0 and 2) stretch the strip
}

TEST_CASE("glTF skin: past the joint limit, and weights of zero, are errors naming the skin or the vertex" * doctest::test_suite("without-gl")) {
    CHECK_CONTAINS(loadError("gltf-skin-limit", arm("UBYTE", "FLOAT", base::Limits::maxJoints + 1).json),
                   "skins[0].joints: has 257 joints; versor skins with at most 256 joints a skin");
    CHECK(loadError("gltf-skin-limit", arm("UBYTE", "FLOAT", base::Limits::maxJoints).json) == "");
    CHECK_CONTAINS(loadError("gltf-skin-zero", arm("UBYTE", "UBYTE").json), "WEIGHTS_0 vertex 0 has no weight above 0");
}

namespace {

// A PNG of `w` x `h` RGBA pixels, encoded by OpenImageIO. Many test cases
// make one, and CTest runs them side by side: each process has its own folder.
std::vector<unsigned char> png(int w, int h, const std::vector<std::uint8_t>& rgba) {
    const auto dir = scratchDirectory("gltf-png-" + std::to_string(::getpid()));
    const std::string file = (dir / "t.png").string();
    auto out = OIIO::ImageOutput::create(file);
    REQUIRE(out);
    REQUIRE(out->open(file, OIIO::ImageSpec(w, h, 4, OIIO::TypeDesc::UINT8)));
    REQUIRE(out->write_image(OIIO::TypeDesc::UINT8, rgba.data()));
    out->close();
    const std::string bytes = bytesOf(file);
    return {bytes.begin(), bytes.end()};
}

// A 4x4 checker, red where (column + row) is even, blue elsewhere.
std::vector<std::uint8_t> checker() {
    std::vector<std::uint8_t> p;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) {
            const bool red = (row + column) % 2 == 0;
            p.insert(p.end(), {std::uint8_t(red ? 255 : 0), 0, std::uint8_t(red ? 0 : 255), 255});
        }
    return p;
}

// A square from (−1, −1) to (1, 1) in z = 0 facing +z, texcoords (0, 0) at
// its top left (−1, 1) and (1, 1) at its bottom right, `material` its JSON,
// `image` its image's JSON (without the source's bytes, which `f` holds).
std::string texturedSquare(GltfFixture& f, const std::string& material, const std::string& image, const std::string& sampler) {
    const int position = f.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3", true);
    const int uv = f.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
    const int indices = f.indices({0, 1, 2, 0, 2, 3});
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + ",\"TEXCOORD_0\":" + std::to_string(uv) +
           "},\"indices\":" + std::to_string(indices) + ",\"material\":0}]}");
    f.materials = material;
    f.topLevel = "\"textures\":[{\"source\":0,\"sampler\":0}],\"samplers\":[" + sampler + "],\"images\":[" + image + "]";
    return f.json("{\"mesh\":0}", "");
}

const std::string kNearest = "{\"magFilter\":9728,\"minFilter\":9728}";
std::string unlitTextured(const std::string& extension = "") {
    return "{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0" + extension +
           "}},\"extensions\":{\"KHR_materials_unlit\":{}}}";
}

// The checker's colour expected at world (x, y) on the square, columns
// shifted by `shift` texels (a texture transform's offset).
Rgba checkerAt(double x, double y, int shift = 0) {
    const int column = (int(std::floor((x + 1) * 2)) + shift) % 4, row = int(std::floor((1 - y) * 2));
    return (row + column) % 2 == 0 ? Rgba{255, 0, 0, 255} : Rgba{0, 0, 255, 255};
}

void checkChecker(const Image& image, int shift = 0) {
    int checked = 0;
    for (double y = -0.875; y < 1; y += 0.25)
        for (double x = -0.875; x < 1; x += 0.25) {
            CAPTURE(x);
            CAPTURE(y);
            CHECK(pixel(image, px(x), py(y)) == checkerAt(x, y, shift));
            ++checked;
        }
    CHECK(checked == 64);
    CHECK(pixel(image, px(1.5), py(0)) == kBackground);
}

}  // namespace

TEST_CASE("glTF texture: a checker's squares where the texcoords put them, from a file, a bufferView or a data: URI") {
    const std::vector<unsigned char> bytes = png(4, 4, checker());
    {
        GltfFixture f;
        const auto dir = scratchDirectory("gltf-texture-file");
        const std::string asset = texturedSquare(f, unlitTextured(), "{\"uri\":\"checker.png\"}", kNearest);
        { std::ofstream(dir / "checker.png", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size())); }
        { std::ofstream(dir / "asset.gltf") << asset; }
        const std::string text = std::string(kOrthographicFront) + "[[object]]\nname = \"a\"\nasset = \"asset.gltf\"\n";
        auto r = io::loadSceneText(text, (dir / "scene.toml").string(), dir.string());
        REQUIRE(r.scene);
        checkChecker(renderImage(*r.scene));
    }
    {
        GltfFixture f;
        const int view = f.view(bytes);
        checkChecker(renderImage(placed("gltf-texture-view", texturedSquare(f, unlitTextured(),
                                                                              "{\"bufferView\":" + std::to_string(view) + ",\"mimeType\":\"image/png\"}", kNearest))));
    }
    {
        GltfFixture f;
        checkChecker(renderImage(placed("gltf-texture-uri", texturedSquare(f, unlitTextured(),
                                                                             "{\"uri\":\"data:image/png;base64," + GltfFixture::base64(bytes) + "\"}", kNearest))));
    }
}

TEST_CASE("glTF texture: quantized positions and texcoords (KHR_mesh_quantization) draw the same squares") {
    const std::vector<unsigned char> bytes = png(4, 4, checker());
    GltfFixture f;
    // Positions as plain shorts, texcoords as normalized unsigned bytes (255 is 1).
    const int position = f.shorts({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3", false);
    const int uv = f.ubytes({0, 255, 255, 255, 255, 0, 0, 0}, "VEC2", true);
    const int indices = f.indices({0, 1, 2, 0, 2, 3});
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + ",\"TEXCOORD_0\":" + std::to_string(uv) +
           "},\"indices\":" + std::to_string(indices) + ",\"material\":0}]}");
    f.materials = unlitTextured();
    f.topLevel = "\"extensionsUsed\":[\"KHR_mesh_quantization\"],\"extensionsRequired\":[\"KHR_mesh_quantization\"],"
                 "\"textures\":[{\"source\":0,\"sampler\":0}],\"samplers\":[" + kNearest + "],\"images\":[{\"uri\":\"data:image/png;base64," +
                 GltfFixture::base64(bytes) + "\"}]";
    checkChecker(renderImage(placed("gltf-quantized", f.json("{\"mesh\":0}", ""))));
}

TEST_CASE("glTF texture: KHR_texture_transform's offset shifts the squares, and REPEAT wraps them") {
    const std::vector<unsigned char> bytes = png(4, 4, checker());
    GltfFixture f;
    const std::string uri = "{\"uri\":\"data:image/png;base64," + GltfFixture::base64(bytes) + "\"}";
    // Offset by a quarter of the texture in u: each point samples one column further on.
    const std::string asset =
        texturedSquare(f, unlitTextured(",\"extensions\":{\"KHR_texture_transform\":{\"offset\":[0.25,0]}}"), uri, kNearest);
    checkChecker(renderImage(placed("gltf-texture-transform", asset)), 1);
}

TEST_CASE("glTF texture: the texels are decoded from sRGB, and lit like any base colour") {
    // One mid-grey texel (sRGB 128) on a lit material equals the same colour given as the object's colour.
    const std::vector<unsigned char> bytes = png(1, 1, {128, 128, 128, 255});
    GltfFixture f;
    const std::string asset = texturedSquare(f, "{\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}}}",
                                             "{\"uri\":\"data:image/png;base64," + GltfFixture::base64(bytes) + "\"}", kNearest);
    const Image textured = renderImage(placed("gltf-texture-srgb", asset));
    GltfFixture g;
    const int position = g.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3", true);
    const int indices = g.indices({0, 1, 2, 0, 2, 3});
    g.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"indices\":" + std::to_string(indices) +
           ",\"material\":0}]}");
    // sRGB 128 is linear 0.21586.
    g.materials = "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0.2158605,0.2158605,0.2158605,1]}}";
    const Image plain = renderImage(placed("gltf-texture-srgb-plain", g.json("{\"mesh\":0}", "")));
    const Rgba a = pixel(textured, 32, 32), b = pixel(plain, 32, 32);
    CHECK(std::abs(a.r - b.r) <= 1);
    CHECK(a.r > 40);
    CHECK(a.r < 200);
}

TEST_CASE("a texture that does not decode is bad input naming the image and the file, not the decoder's own name" *
          doctest::test_suite("without-gl")) {
    scene::TextureImage image;
    image.path = "images[3]";
    image.file = "asset.gltf";
    image.bytes = {'G', 'I', 'F', '8', '9', 'a'};
    const auto gif = render::decodeTextureImage(image);
    REQUIRE_FALSE(gif);
    CHECK(gif.error().isBadInput());
    CHECK(gif.error().message == "asset.gltf: images[3]: not a PNG or JPEG image, the formats versor decodes for textures");
    image.bytes = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};  // cut short in its header
    const auto cut = render::decodeTextureImage(image);
    REQUIRE_FALSE(cut);
    CHECK(cut.error().isBadInput());
    CHECK(cut.error().message.rfind("asset.gltf: images[3]: ", 0) == 0);
    CHECK(cut.error().message.find("texture.png") == std::string::npos);
    image.bytes = png(2, 1, {255, 0, 0, 255, 0, 0, 255, 255});
    const auto decoded = render::decodeTextureImage(image);
    REQUIRE(decoded);
    CHECK(decoded->width == 2);
    CHECK(decoded->rgba == std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255});
}

TEST_CASE("glTF texture: an image that does not decode is an error naming the image and the file") {
    GltfFixture f;
    const std::vector<unsigned char> junk = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
    const std::string asset = texturedSquare(f, unlitTextured(), "{\"uri\":\"data:image/png;base64," + GltfFixture::base64(junk) + "\"}", kNearest);
    const scene::Scene s = placed("gltf-texture-bad", asset);
    try {
        renderImage(s);
        FAIL("a PNG that does not decode was drawn");
    } catch (const base::UnsupportedRequest& e) {
        const std::string what = e.what();
        CAPTURE(what);
        CHECK_CONTAINS(what, "asset.gltf: images[0]: ");
    }
    // A real PNG wider than versor decodes: refused from its header, before its pixels.
    GltfFixture wide;
    const std::string tooWide = texturedSquare(wide, unlitTextured(),
                                               "{\"uri\":\"data:image/png;base64," +
                                                   GltfFixture::base64(png(8193, 1, std::vector<std::uint8_t>(8193 * 4, 255))) + "\"}",
                                               kNearest);
    try {
        renderImage(placed("gltf-texture-wide", tooWide));
        FAIL("a texture wider than 8192 pixels was drawn");
    } catch (const base::UnsupportedRequest& e) {
        const std::string what = e.what();
        CAPTURE(what);
        CHECK_CONTAINS(what, "asset.gltf: images[0]: it claims 8193x1 pixels");
        CHECK_CONTAINS(what, "versor decodes textures of at most 8192 pixels a side");
    }
    GltfFixture g;
    CHECK_CONTAINS(loadError("gltf-texture-missing", texturedSquare(g, unlitTextured(), "{\"uri\":\"missing.png\"}", kNearest)),
                   "images[0]: no image bytes could be read");
}

TEST_CASE("glTF materials: MASK cuts out the texels below alphaCutoff, BLEND mixes over what is behind") {
    // A 2x2 texture whose top-left texel is transparent: MASK cuts out the square's top-left quarter.
    const std::vector<unsigned char> bytes = png(2, 2, {255, 255, 255, 0, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255, 255});
    GltfFixture f;
    const std::string asset = texturedSquare(
        f, "{\"alphaMode\":\"MASK\",\"alphaCutoff\":0.5,\"pbrMetallicRoughness\":{\"baseColorTexture\":{\"index\":0}},\"extensions\":{\"KHR_materials_unlit\":{}}}",
        "{\"uri\":\"data:image/png;base64," + GltfFixture::base64(bytes) + "\"}", kNearest);
    const Image masked = renderImage(placed("gltf-mask", asset));
    CHECK_FALSE(objectAt(masked, -0.5, 0.5));  // the cut-out
    CHECK(objectAt(masked, 0.5, 0.5));
    CHECK(objectAt(masked, -0.5, -0.5));
    CHECK(objectAt(masked, 0.5, -0.5));

    // A half-transparent red square in front of an opaque blue one (listed
    // first, so it is drawn after only because it blends): the frame holds
    // half of each, in the frame's sRGB values.
    GltfFixture g;
    const int front = g.floats({-1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1}, "VEC3", true);
    const int back = g.floats({0, -1, 0, 2, -1, 0, 2, 1, 0, 0, 1, 0}, "VEC3", true);
    const int indices = g.indices({0, 1, 2, 0, 2, 3});
    g.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(front) + "},\"indices\":" + std::to_string(indices) + ",\"material\":0}]}");
    g.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(back) + "},\"indices\":" + std::to_string(indices) + ",\"material\":1}]}");
    g.materials = "{\"alphaMode\":\"BLEND\",\"pbrMetallicRoughness\":{\"baseColorFactor\":[1,0,0,0.5]},\"extensions\":{\"KHR_materials_unlit\":{}}},"
                  "{\"pbrMetallicRoughness\":{\"baseColorFactor\":[0,0,1,1]},\"extensions\":{\"KHR_materials_unlit\":{}}}";
    const Image blended = renderImage(placed("gltf-blend", g.json("{\"mesh\":0},{\"mesh\":1}", "", "{\"nodes\":[0,1]}")));
    const Rgba both = pixel(blended, px(0.5), py(0)), redOnly = pixel(blended, px(-0.5), py(0)), blueOnly = pixel(blended, px(1.5), py(0));
    CHECK(std::abs(both.r - 128) <= 2);
    CHECK(std::abs(both.b - 128) <= 2);
    CHECK(both.g == 0);
    CHECK(std::abs(redOnly.r - (255 + 51) / 2) <= 2);   // half red over the background (51, 102, 153)
    CHECK(std::abs(redOnly.b - 153 / 2) <= 2);
    CHECK(blueOnly == Rgba{0, 0, 255, 255});
}

TEST_CASE("glTF materials: a single-sided square seen from behind is culled, a double-sided one is drawn") {
    for (const bool doubleSided : {false, true}) {
        GltfFixture f;
        // Wound clockwise as seen from +z: its front faces −z, away from the camera.
        const int position = f.floats({-1, -1, 0, -1, 1, 0, 1, 1, 0, 1, -1, 0}, "VEC3", true);
        const int indices = f.indices({0, 1, 2, 0, 2, 3});
        f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"indices\":" + std::to_string(indices) +
               ",\"material\":0}]}");
        f.materials = std::string("{\"doubleSided\":") + (doubleSided ? "true" : "false") + "}";
        CHECK(objectAt(renderImage(placed("gltf-sides", f.json("{\"mesh\":0}", ""))), 0, 0) == doubleSided);
    }
}

TEST_CASE("glTF morph targets: the weights channel moves the square's top edge up by its target") {
    GltfFixture f;
    // A square from (−1, −1) to (1, 0); its target lifts the top edge by 1.
    const int position = f.floats({-1, -1, 0, 1, -1, 0, 1, 0, 0, -1, 0, 0}, "VEC3", true);
    const int lift = f.floats({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
    const int indices = f.indices({0, 1, 2, 0, 2, 3});
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "},\"indices\":" + std::to_string(indices) +
           ",\"targets\":[{\"POSITION\":" + std::to_string(lift) + "}],\"material\":0}]}");
    f.materials = "{\"doubleSided\":true}";
    const int times = f.floats({0, 1}, "SCALAR");
    const int weights = f.floats({0, 1}, "SCALAR");
    const std::string asset = f.json("{\"mesh\":0}", "{\"samplers\":[{\"input\":" + std::to_string(times) + ",\"output\":" +
                                                         std::to_string(weights) + "}],\"channels\":[{\"sampler\":0,\"target\":{\"node\":0,\"path\":\"weights\"}}]}");
    const scene::Scene s = placed("gltf-morph", asset);
    const Image base = renderImage(s, 0), half = renderImage(s, 0.5), full = renderImage(s, 1);
    for (const Image* image : {&base, &half, &full}) CHECK(objectAt(*image, 0, -0.5));
    CHECK_FALSE(objectAt(base, 0, 0.3));
    CHECK(objectAt(half, 0, 0.3));       // the top edge at 0.5
    CHECK_FALSE(objectAt(half, 0, 0.7));
    CHECK(objectAt(full, 0, 0.9));       // at 1
    CHECK_FALSE(objectAt(full, 0, 1.2));
}

namespace {
// The unit square facing the camera, unlit, textured with the PNG `bytes`
// through the glTF sampler `sampler` (its JSON object), at texcoords `uv`
// for its corners (-1,-1), (1,-1), (1,1), (-1,1); drawn as scene `name`.
Image texturedSquare(const std::string& name, const std::vector<float>& uv, const std::vector<unsigned char>& bytes,
                     const std::string& sampler) {
    GltfFixture f;
    const int position = f.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3", true);
    const int texcoords = f.floats(uv, "VEC2");
    const int indices = f.indices({0, 1, 2, 0, 2, 3});
    f.mesh("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + ",\"TEXCOORD_0\":" +
           std::to_string(texcoords) + "},\"indices\":" + std::to_string(indices) + ",\"material\":0}]}");
    f.materials = unlitTextured();
    f.topLevel = "\"textures\":[{\"source\":0,\"sampler\":0}],\"samplers\":[" + sampler +
                 "],\"images\":[{\"uri\":\"data:image/png;base64," + GltfFixture::base64(bytes) + "\"}]";
    return renderImage(placed(name, f.json("{\"mesh\":0}", "")));
}
}  // namespace

TEST_CASE("glTF texture: the sampler's wrap modes repeat, mirror or clamp texcoords beyond 0 to 1") {
    // A 4x1 image of four colours; the square's u runs 0 to 2, so its right
    // half samples u in 1..2: the image again (REPEAT), reversed
    // (MIRRORED_REPEAT) or its last column (CLAMP_TO_EDGE).
    const std::vector<std::uint8_t> strip = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    const Rgba colours[4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
    const std::vector<unsigned char> bytes = png(4, 1, strip);
    for (const int wrap : {10497, 33648, 33071}) {
        CAPTURE(wrap);
        const Image image = texturedSquare("gltf-wrap", {0, 1, 2, 1, 2, 0, 0, 0}, bytes,
                                           "{\"magFilter\":9728,\"minFilter\":9728,\"wrapS\":" + std::to_string(wrap) + "}");
        for (int texel = 0; texel < 8; ++texel) {
            CAPTURE(texel);
            const double x = -1 + 0.25 * texel + 0.125;  // the middle of texel-wide column `texel` (u = texel / 4 + 1/8)
            const int expected = texel < 4 ? texel : wrap == 10497 ? texel - 4 : wrap == 33648 ? 7 - texel : 3;
            CHECK(pixel(image, px(x), py(0)) == colours[expected]);
        }
    }
}

TEST_CASE("glTF texture: a mipmapped minification filter averages a fine checker, NEAREST does not") {
    // A 64x64 checker of single-texel red and blue squares, repeated 8 times
    // across the 32-pixel square: 16 texels a pixel. With mipmaps every
    // pixel is a mix of red and blue; without, each is one texel's colour.
    std::vector<std::uint8_t> fine;
    for (int row = 0; row < 64; ++row)
        for (int column = 0; column < 64; ++column) {
            const bool red = (row + column) % 2 == 0;
            fine.insert(fine.end(), {std::uint8_t(red ? 255 : 0), 0, std::uint8_t(red ? 0 : 255), 255});
        }
    const std::vector<unsigned char> bytes = png(64, 64, fine);
    for (const int minFilter : {9984, 9728}) {  // NEAREST_MIPMAP_NEAREST, NEAREST
        CAPTURE(minFilter);
        const Image image = texturedSquare("gltf-mipmap", {0, 8, 8, 8, 8, 0, 0, 0}, bytes,
                                           "{\"magFilter\":9728,\"minFilter\":" + std::to_string(minFilter) + "}");
        int mixed = 0, pure = 0;
        for (int y = py(0.9); y <= py(-0.9); ++y)
            for (int x = px(-0.9); x <= px(0.9); ++x) {
                const Rgba p = pixel(image, x, y);
                if (p.r > 60 && p.r < 220 && p.b > 60 && p.b < 220) ++mixed;
                if ((p.r == 255 && p.b == 0) || (p.r == 0 && p.b == 255)) ++pure;
            }
        if (minFilter == 9984) {
            CHECK(mixed > 700);
            CHECK(pure == 0);
        } else {
            CHECK(mixed == 0);
            CHECK(pure > 700);
        }
    }
}
