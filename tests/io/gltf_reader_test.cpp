// glTF and GLB: geometry in world space, accessors checked against their
// buffers, files confined to the allowed folders, images never decoded, and
// every refusal described without quoting the file.
#include <sys/stat.h>

#include <numbers>

#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"
#include "versor/io/scene_loader.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::base::ReadPolicy;
using versor::test::Bytes;
using versor::test::ScratchFolder;
namespace fs = std::filesystem;

namespace {

// A glTF document with one buffer, built accessor by accessor.
struct GltfBuilder {
    Bytes bin;
    std::vector<std::string> views, accessors, primitives, nodes, images;
    std::vector<int> roots;
    std::string members;    ///< extra top-level members, each followed by ","
    std::string bufferUri;  ///< empty: the buffer is a data: URI (or, in a GLB, the BIN chunk)

    int view(std::size_t offset, std::size_t length, std::size_t stride = 0) {
        views.push_back("{\"buffer\": 0, \"byteOffset\": " + std::to_string(offset) + ", \"byteLength\": " +
                        std::to_string(length) + (stride ? ", \"byteStride\": " + std::to_string(stride) : "") + "}");
        return int(views.size() - 1);
    }
    int accessor(int viewIndex, int componentType, std::size_t count, const std::string& type, std::size_t offset = 0) {
        accessors.push_back("{\"bufferView\": " + std::to_string(viewIndex) + ", \"byteOffset\": " + std::to_string(offset) +
                            ", \"componentType\": " + std::to_string(componentType) + ", \"count\": " + std::to_string(count) +
                            ", \"type\": \"" + type + "\"}");
        return int(accessors.size() - 1);
    }
    int positions(const std::vector<glm::vec3>& points) {
        bin.pad4();
        const std::size_t offset = bin.size();
        for (const glm::vec3& p : points) bin.vec3(p.x, p.y, p.z);
        return accessor(view(offset, 12 * points.size()), 5126, points.size(), "VEC3");
    }
    // componentType 5121 (ubyte), 5123 (ushort) or 5125 (uint).
    int indices(const std::vector<std::uint32_t>& values, int componentType = 5123) {
        bin.pad4();
        const std::size_t offset = bin.size();
        for (const std::uint32_t v : values) {
            if (componentType == 5121) bin.u8(std::uint8_t(v));
            else if (componentType == 5123) bin.u16(std::uint16_t(v));
            else bin.u32(v);
        }
        return accessor(view(offset, bin.size() - offset), componentType, values.size(), "SCALAR");
    }
    void primitive(int position, int indexAccessor = -1, int mode = 4) {
        primitives.push_back("{\"attributes\": {\"POSITION\": " + std::to_string(position) + "}" +
                             (indexAccessor >= 0 ? ", \"indices\": " + std::to_string(indexAccessor) : "") +
                             ", \"mode\": " + std::to_string(mode) + "}");
    }
    // A node (of mesh 0 when `mesh`), with extra members such as a transform.
    int node(const std::string& body = "", bool mesh = true, bool root = true) {
        std::string n = "{" + std::string(mesh ? "\"mesh\": 0" : "");
        if (!body.empty()) n += (mesh ? ", " : "") + body;
        nodes.push_back(n + "}");
        if (root) roots.push_back(int(nodes.size() - 1));
        return int(nodes.size() - 1);
    }

    static std::string join(const std::vector<std::string>& parts) {
        std::string out;
        for (const std::string& p : parts) out += (out.empty() ? "" : ", ") + p;
        return out;
    }
    std::string json(bool inGlb = false) const {
        std::string rootList;
        for (const int r : roots) rootList += (rootList.empty() ? "" : ", ") + std::to_string(r);
        Bytes padded = bin;
        padded.pad4();
        std::string buffer = "{\"byteLength\": " + std::to_string(padded.size());
        if (!bufferUri.empty()) buffer += ", \"uri\": \"" + bufferUri + "\"";
        else if (!inGlb) buffer += ", \"uri\": \"data:application/octet-stream;base64," + versor::test::base64(padded.str()) + "\"";
        buffer += "}";
        return "{" + members + "\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [" + rootList +
               "]}], \"nodes\": [" + join(nodes) + "], \"meshes\": [{\"primitives\": [" + join(primitives) +
               "]}], \"buffers\": [" + buffer + "], \"bufferViews\": [" + join(views) + "], \"accessors\": [" +
               join(accessors) + "]" + (images.empty() ? "" : ", \"images\": [" + join(images) + "]") + "}";
    }
    std::string glb() const {
        Bytes padded = bin;
        padded.pad4();
        return versor::test::glb(json(true), padded.str());
    }
};

const std::vector<glm::vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

// The unit square in z = 0 as two indexed triangles, in one node at the origin.
GltfBuilder square() {
    GltfBuilder g;
    const int p = g.positions(kSquare);
    g.primitive(p, g.indices({0, 1, 2, 0, 2, 3}));
    g.node();
    return g;
}

versor::test::Parsed gltf(const std::string& json, std::size_t maxTriangles = 1'000'000) {
    return versor::test::parse(json, MeshFormat::Gltf, maxTriangles, "test.gltf");
}

// Reads a mesh file that may read from `allowed` only.
versor::test::Parsed readConfined(const fs::path& file, const fs::path& allowed) {
    ReadPolicy policy;
    REQUIRE(policy.allow(allowed).ok());
    versor::test::Parsed out;
    out.mesh = readMeshFile(file, policy, 1000, out.error);
    return out;
}
}  // namespace

TEST_CASE("glTF: the fixture triangle, its buffer a data: URI, gets a computed normal") {
    std::string error;
    const auto mesh = readMeshFile(std::string(VERSOR_TEST_DATA_DIR) + "/triangle.gltf", ReadPolicy(), 10, error);
    INFO(error);
    REQUIRE(mesh);
    CHECK(mesh->triangleCount() == 1);
    versor::test::checkWellFormed(*mesh);
    for (const Vertex& v : mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
}

TEST_CASE("glTF: node transforms apply down the hierarchy, and a mirroring node keeps triangles facing out") {
    GltfBuilder g;
    const int p = g.positions(kSquare);
    g.primitive(p, g.indices({0, 1, 2, 0, 2, 3}));
    const double s = std::sin(std::numbers::pi / 4), c = std::cos(std::numbers::pi / 4);
    // Parent: translate by (10, 0, 0); child: scale 2, then rotate 90 degrees about z.
    const int child = g.node("\"scale\": [2, 2, 2], \"rotation\": [0, 0, " + std::to_string(s) + ", " + std::to_string(c) + "]",
                             true, false);
    g.node("\"translation\": [10, 0, 0], \"children\": [" + std::to_string(child) + "]", false);
    // A mirror in x, as a column-major matrix, moved to z = 5.
    g.node("\"matrix\": [-1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 5, 1]");
    const auto r = gltf(g.json());
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 4);
    versor::test::checkWellFormed(*r.mesh);
    // The rotated, scaled, moved square covers x 8..10, y 0..2 at z = 0; the mirrored one x -1..0 at z = 5.
    CHECK(r.mesh->bounds.min.x == doctest::Approx(-1));
    CHECK(r.mesh->bounds.max.x == doctest::Approx(10));
    CHECK(r.mesh->bounds.max.y == doctest::Approx(2));
    CHECK(r.mesh->bounds.max.z == doctest::Approx(5));
    for (std::size_t t = 0; t < r.mesh->triangleCount(); ++t) {
        CAPTURE(t);
        const glm::vec3 n = versor::test::faceNormal(*r.mesh, t);
        CHECK(n.z == doctest::Approx(1));  // the mirror flipped the winding back
        for (int k = 0; k < 3; ++k) CHECK(glm::dot(r.mesh->vertices[r.mesh->indices[3 * t + std::size_t(k)]].normal, n) > 0.99f);
    }
    const glm::vec3 corner = r.mesh->vertices[r.mesh->indices[1]].position;  // (1, 0, 0) of the child's square
    CHECK(corner.x == doctest::Approx(10));
    CHECK(corner.y == doctest::Approx(2));
}

TEST_CASE("glTF: triangles, strips and fans with indices of every unsigned type or none, points and lines skipped") {
    GltfBuilder g;
    const int six = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    g.primitive(six);  // two triangles, no indices
    const int grid = g.positions({{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}});
    g.primitive(grid, g.indices({0, 1, 2, 3}, 5121), 5);  // a strip of two
    const int fan = g.positions({{0, 0, 2}, {1, 0, 2}, {2, 1, 2}, {1, 2, 2}, {0, 1, 2}});
    g.primitive(fan, g.indices({0, 1, 2, 3, 4}, 5125), 6);  // a fan of three
    g.primitive(fan, -1, 0);                                // points
    g.primitive(fan, -1, 1);                                // lines
    g.node();
    const auto r = gltf(g.json());
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 7);
    versor::test::checkWellFormed(*r.mesh);
    for (std::size_t t = 0; t < 7; ++t) {
        CAPTURE(t);
        CHECK(versor::test::faceNormal(*r.mesh, t).z == doctest::Approx(1));
    }
    CHECK(r.mesh->bounds.max == glm::dvec3(2, 2, 2));
}

TEST_CASE("glTF: a GLB reads its buffer from the BIN chunk") {
    const auto r = versor::test::parse(square().glb(), MeshFormat::Glb, 100, "test.glb");
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 2);
    versor::test::checkWellFormed(*r.mesh);
    CHECK(r.mesh->bounds.max == glm::dvec3(1, 1, 0));
}

TEST_CASE("glTF: NaN in a later vertex names it") {
    GltfBuilder g;
    const int p = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, std::nanf(""), 0}});
    g.primitive(p, g.indices({0, 1, 2, 1, 3, 4}));
    g.node();
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0: POSITION vertex 4 is not finite");
    // Finite in the file but not once scaled into a float.
    GltfBuilder big = square();
    big.nodes[0] = "{\"mesh\": 0, \"scale\": [1e300, 1, 1]}";
    CHECK(gltf(big.json()).error == "test.gltf: mesh 0 primitive 0: POSITION vertex 1 is not finite once its node's transform is applied");
}

TEST_CASE("glTF: an index past the vertex count is refused") {
    GltfBuilder g;
    const int p = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    g.primitive(p, g.indices({0, 1, 2, 0, 2, 3}, 5125));
    g.node();
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0: index 5 is past the 3 vertices of POSITION");
}

TEST_CASE("glTF: truncated files are refused") {
    const std::string json = square().json();
    const auto cut = gltf(json.substr(0, json.size() / 2));
    CHECK_FALSE(cut.mesh);
    CHECK_CONTAINS(cut.error, ": not valid JSON");
    CHECK(cut.error.rfind("test.gltf:1:", 0) == 0);
    const std::string binary = square().glb();
    CHECK(versor::test::parse(binary.substr(0, binary.size() - 8), MeshFormat::Glb).error ==
          "test: the GLB header declares more bytes than the file has (is it truncated?)");
    CHECK(versor::test::parse(binary.substr(0, 16), MeshFormat::Glb).error == "test: too short for a GLB header and its JSON chunk");
}

TEST_CASE("glTF: a GLB's chunks must lie within its length") {
    std::string bytes = square().glb();
    // The BIN chunk's length, at 20 + JSON length, made 8 bytes too long: the
    // bound tinygltf itself checks would let it read past the end.
    const std::size_t jsonLength = std::uint8_t(bytes[12]) | std::uint8_t(bytes[13]) << 8;
    bytes[20 + jsonLength] = char(std::uint8_t(bytes[20 + jsonLength]) + 8);
    CHECK(versor::test::parse(bytes, MeshFormat::Glb).error == "test: the BIN chunk runs past the end of the GLB container");
    std::string version = square().glb();
    version[4] = 1;
    CHECK(versor::test::parse(version, MeshFormat::Glb).error ==
          "test: a GLB container of a version other than 2; versor reads glTF 2.0");
}

TEST_CASE("glTF: the triangle budget counts every instance of a mesh") {
    CHECK(gltf(square().json(), 2).mesh);
    CHECK(gltf(square().json(), 1).error == "test.gltf: the file has more than 1 triangles, the most this mesh may have");
    GltfBuilder three = square();
    three.node("\"translation\": [2, 0, 0]");
    three.node("\"translation\": [4, 0, 0]");
    const auto ok = gltf(three.json(), 6);
    INFO(ok.error);
    REQUIRE(ok.mesh);
    CHECK(ok.mesh->triangleCount() == 6);
    CHECK(ok.mesh->bounds.max.x == doctest::Approx(5));
    CHECK(gltf(three.json(), 5).error == "test.gltf: the file has more than 5 triangles, the most this mesh may have");
}

TEST_CASE("glTF: many instances of a small mesh are all placed") {
    // 300,000 instances: once quadratic (an exact reservation per instance
    // copied the mesh each time, 72 s); the cost is measured by hand, not
    // asserted here, since a timed test is a flaky one.
    GltfBuilder g;
    const int p = g.positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    g.primitive(p, g.indices({0, 1, 2}));
    for (int i = 0; i < 300'000; ++i) g.node();
    const auto r = gltf(g.json());
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 300'000);
}

TEST_CASE("glTF: a buffer uri that leads outside the allowed folder is refused") {
    const ScratchFolder root("gltf-confine");
    const fs::path sceneFolder = root.path() / "scene";
    GltfBuilder g = square();
    Bytes data = g.bin;
    data.pad4();
    root.write("outside.bin", data.str());
    root.write("scene/inside.bin", data.str());
    fs::create_symlink("../outside.bin", sceneFolder / "link.bin");
    const std::string refused = "mesh.gltf: buffer 0: its uri leads outside the folders this scene may read (" +
                                sceneFolder.string() + "); pass --allow-read DIR to allow another folder";
    for (const std::string& uri : std::vector<std::string>{"../outside.bin", (root.path() / "outside.bin").string(), "link.bin",
                                                           "%2e%2e/outside.bin", "../missing.bin", "/etc/passwd"}) {
        CAPTURE(uri);
        g.bufferUri = uri;
        const auto r = readConfined(root.write("scene/mesh.gltf", g.json()), sceneFolder);
        CHECK_FALSE(r.mesh);
        CHECK(r.error == refused);
    }
    // Inside, it is read; outside, once the folder is allowed too.
    g.bufferUri = "inside.bin";
    const auto inside = readConfined(root.write("scene/mesh.gltf", g.json()), sceneFolder);
    INFO(inside.error);
    CHECK(inside.mesh);
    g.bufferUri = "../outside.bin";
    const auto allowed = readConfined(root.write("scene/mesh.gltf", g.json()), root.path());
    INFO(allowed.error);
    CHECK(allowed.mesh);
    // Missing, or not a regular file.
    g.bufferUri = "missing.bin";
    CHECK(readConfined(root.write("scene/mesh.gltf", g.json()), sceneFolder).error ==
          "mesh.gltf: buffer 0: the file its uri names does not exist");
    REQUIRE(::mkfifo((sceneFolder / "pipe.bin").c_str(), 0600) == 0);
    g.bufferUri = "pipe.bin";
    CHECK(readConfined(root.write("scene/mesh.gltf", g.json()), sceneFolder).error ==
          "mesh.gltf: buffer 0: its file is not a regular file (a device, pipe or socket)");
    // Parsed from bytes with no folder to read from: no file at all.
    g.bufferUri = "inside.bin";
    CHECK(gltf(g.json()).error == "test.gltf: buffer 0: its uri names a file, and this mesh may read no other file");
}

TEST_CASE("glTF: an image uri outside the allowed folder is refused too, and no image is ever decoded") {
    const ScratchFolder root("gltf-images");
    root.write("secret.png", "not an image");
    GltfBuilder g = square();
    g.images = {"{\"uri\": \"data:image/png;base64,AAAAAAAA\"}", "{\"bufferView\": 0, \"mimeType\": \"image/png\"}",
                "{\"uri\": \"missing.png\"}"};
    // Undecodable images, embedded, in a bufferView, or missing: the geometry loads.
    const auto fine = readConfined(root.write("scene/mesh.gltf", g.json()), root.path() / "scene");
    INFO(fine.error);
    CHECK(fine.mesh);
    g.images.push_back("{\"uri\": \"../secret.png\"}");
    CHECK(readConfined(root.write("scene/mesh.gltf", g.json()), root.path() / "scene").error ==
          "mesh.gltf: image 3: its uri leads outside the folders this scene may read (" + (root.path() / "scene").string() +
              "); pass --allow-read DIR to allow another folder");
}

TEST_CASE("glTF: a scene's mesh that is a symlink out of the scene's folder is refused by the loader") {
    const ScratchFolder root("gltf-symlink");
    root.write("outside/real.gltf", square().json());
    fs::create_directories(root.path() / "scene");
    fs::create_symlink("../outside/real.gltf", root.path() / "scene" / "link.gltf");
    const auto r = loadSceneText("[[object]]\nname = \"m\"\nmesh = \"link.gltf\"\n", "test.toml", (root.path() / "scene").string());
    CHECK_FALSE(r.scene);
    REQUIRE(r.diagnostics.errorCount() == 1);
    CHECK_CONTAINS(format(r.diagnostics.all()[0]), "link.gltf is " + (root.path() / "outside" / "real.gltf").string() +
                                                       ", outside the folders this scene may read");
}

TEST_CASE("glTF: data: URI buffers decode, and a wrong one is refused") {
    GltfBuilder g = square();
    CHECK(gltf(g.json()).mesh);
    std::string json = g.json();
    const std::size_t data = json.find("base64,") + 7;
    json.replace(data, 8, "");  // six bytes short of byteLength
    CHECK(gltf(json).error == "test.gltf: buffer 0: its data: URI is not base64 of byteLength bytes");
}

TEST_CASE("glTF: accessors and bufferViews must lie within their buffer") {
    GltfBuilder g = square();
    g.accessors[0] = "{\"bufferView\": 0, \"componentType\": 5126, \"count\": 5, \"type\": \"VEC3\"}";
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0 POSITION (accessor 0) runs past the end of its bufferView");
    g.accessors[0] = "{\"bufferView\": 0, \"byteOffset\": 4, \"componentType\": 5126, \"count\": 4, \"type\": \"VEC3\"}";
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0 POSITION (accessor 0) runs past the end of its bufferView");
    g = square();
    g.views[0] = "{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": 4096}";
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0 POSITION (accessor 0): its bufferView runs past the end of its buffer");
    g = square();
    g.views[0] = "{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": 48, \"byteStride\": 8}";
    CHECK(gltf(g.json()).error ==
          "test.gltf: mesh 0 primitive 0 POSITION (accessor 0): its bufferView's byteStride is smaller than an element");
    g = square();
    g.accessors[0] = "{\"bufferView\": 0, \"componentType\": 5126, \"count\": 4, \"type\": \"VEC2\"}";
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0 POSITION (accessor 0) must be VEC3");
    g = square();
    g.accessors[1] = "{\"bufferView\": 1, \"componentType\": 5122, \"count\": 6, \"type\": \"SCALAR\"}";
    CHECK(gltf(g.json()).error == "test.gltf: mesh 0 primitive 0 indices must be unsigned bytes, shorts or ints");
    g = square();
    g.accessors[1] = "{\"bufferView\": 1, \"componentType\": 5123, \"count\": 6, \"type\": \"SCALAR\", "
                     "\"sparse\": {\"count\": 1, \"indices\": {\"bufferView\": 1, \"componentType\": 5123}, \"values\": {\"bufferView\": 1}}}";
    // Sparse: index 0 replaced by the first index (itself), so the same square; a count past the accessor's is an error.
    CHECK(gltf(g.json()).mesh);
    g.accessors[1] = "{\"bufferView\": 1, \"componentType\": 5123, \"count\": 6, \"type\": \"SCALAR\", "
                     "\"sparse\": {\"count\": 7, \"indices\": {\"bufferView\": 1, \"componentType\": 5123}, \"values\": {\"bufferView\": 1}}}";
    CHECK(gltf(g.json()).error ==
          "test.gltf: mesh 0 primitive 0 indices (accessor 1): its sparse count must be 1 to the accessor's count, 6");
    // An interleaved bufferView with a stride: read element by element.
    GltfBuilder interleaved;
    for (const glm::vec3& p : kSquare) interleaved.bin.vec3(p.x, p.y, p.z).f32(7);  // a fourth float each
    interleaved.accessor(interleaved.view(0, 64, 16), 5126, 4, "VEC3");
    interleaved.primitive(0, interleaved.indices({0, 1, 2, 0, 2, 3}));
    interleaved.node();
    const auto r = gltf(interleaved.json());
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->bounds.max == glm::dvec3(1, 1, 0));
}

TEST_CASE("glTF: a required extension versor does not support is an error naming it") {
    GltfBuilder g = square();
    g.members = "\"extensionsRequired\": [\"KHR_materials_unlit\", \"KHR_draco_mesh_compression\"], ";
    CHECK(gltf(g.json()).error ==
          "test.gltf: the file requires the extension \"KHR_draco_mesh_compression\", which versor does not support");
    g.members = "\"extensionsRequired\": [\"TOKEN=hu\"], ";
    CHECK(gltf(g.json()).error == "test.gltf: the file requires the extension whose name is not an identifier, which versor does not support");
    g.members = "\"extensionsUsed\": [\"EXT_anything\"], \"extensionsRequired\": [\"KHR_mesh_quantization\", \"KHR_texture_transform\"], ";
    CHECK(gltf(g.json()).mesh);
}

TEST_CASE("glTF: hostile structure is refused: deep nesting, node cycles, shared children, missing parts") {
    GltfBuilder g = square();
    g.members = "\"extras\": " + std::string(10000, '[') + std::string(10000, ']') + ", ";
    CHECK(gltf(g.json()).error == "test.gltf:1: the JSON nests deeper than 64 levels");
    g = square();
    g.nodes = {"{\"mesh\": 0, \"children\": [1]}", "{\"children\": [0]}"};
    CHECK(gltf(g.json()).error == "test.gltf: node 0 is reached twice: glTF nodes must form trees");
    g.nodes = {"{\"children\": [1, 2]}", "{\"children\": [3]}", "{\"children\": [3]}", "{\"mesh\": 0}"};
    CHECK(gltf(g.json()).error == "test.gltf: node 3 is reached twice: glTF nodes must form trees");
    g.nodes = {"{\"mesh\": 4}"};
    CHECK(gltf(g.json()).error == "test.gltf: node 0 names a mesh that does not exist");
    g.nodes = {"{\"mesh\": 0, \"rotation\": [0, 0, 0, 0]}"};
    CHECK(gltf(g.json()).error == "test.gltf: node 0: rotation must be a quaternion x, y, z, w of non-zero finite length");
    g.nodes = {"{\"mesh\": 0, \"matrix\": [1, 0, 0]}"};
    CHECK(gltf(g.json()).error == "test.gltf: node 0: matrix must be 16 finite numbers");
    g = square();
    g.roots = {7};
    CHECK(gltf(g.json()).error == "test.gltf: a scene or node names node 7, which does not exist");
    CHECK(gltf("{\"asset\": {\"version\": \"1.0\"}}").error == "test.gltf: asset.version is not 2.x; versor reads glTF 2.0");
    CHECK(gltf("{\"scenes\": []}").error == "test.gltf: the JSON has no \"asset\" object with a \"version\"");
    CHECK(gltf("{\"asset\": {\"version\": \"2.0\"}}").error == "test.gltf: the file has no triangles");
}
