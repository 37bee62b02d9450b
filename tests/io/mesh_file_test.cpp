// Mesh files whatever their format: the extension chooses the reader, the
// content must match it, messages never quote the file, the loader hands each
// file what is left of the scene's triangle limit, and no truncation or
// garbling of a valid file crashes a reader.
#include <fstream>
#include <random>
#include <sstream>

#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"
#include "scene_test_support.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::base::ReadPolicy;
using versor::test::Bytes;
using versor::test::parse;

namespace {
std::string fixture(const std::string& name) {
    std::ifstream in(std::string(VERSOR_TEST_DATA_DIR) + "/" + name, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

std::string binaryStlOfOneTriangle() {
    Bytes b;
    b.text(std::string(80, ' ')).u32(1).vec3(0, 0, 1).vec3(0, 0, 0).vec3(1, 0, 0).vec3(0, 1, 0).u16(0);
    return b.str();
}
}  // namespace

TEST_CASE("the extension chooses the format, in any case, and other names have none") {
    CHECK(meshFormatForExtension("a/b/cube.obj") == MeshFormat::Obj);
    CHECK(meshFormatForExtension("CUBE.STL") == MeshFormat::Stl);
    CHECK(meshFormatForExtension("x.Ply") == MeshFormat::Ply);
    CHECK(meshFormatForExtension("m123.OFF") == MeshFormat::Off);
    CHECK(meshFormatForExtension("scene.gltf") == MeshFormat::Gltf);
    CHECK(meshFormatForExtension("scene.GLB") == MeshFormat::Glb);
    for (const char* other : {"cube.fbx", "cube.3ds", "cube", "cube.obj.txt", ".obj.", "cube.ogex", "cube.hmp"})
        CHECK_FALSE(meshFormatForExtension(other));
    for (const MeshFormat f : {MeshFormat::Obj, MeshFormat::Stl, MeshFormat::Ply, MeshFormat::Off, MeshFormat::Gltf, MeshFormat::Glb})
        CHECK_FALSE(meshFormatName(f).empty());
    std::string error;
    CHECK_FALSE(readMeshFile(std::string(VERSOR_TEST_DATA_DIR) + "/triangle.stl.fbx", ReadPolicy(), 10, error));
    CHECK(error == "versor reads OBJ, STL, PLY, OFF, glTF and GLB mesh files, named .obj, .stl, .ply, .off, .gltf or .glb");
}

TEST_CASE("content that does not match its extension is refused, saying what was expected") {
    const std::string ply = fixture("square.ply"), stl = fixture("triangle.stl"), gltf = fixture("triangle.gltf");
    const std::string glb = versor::test::glb("{\"asset\": {\"version\": \"2.0\"}}");
    const struct {
        std::string bytes;
        MeshFormat format;
        std::string error;
    } cases[] = {
        {stl, MeshFormat::Ply, "test: expected a PLY file, which begins with the line \"ply\"; it looks like STL instead"},
        {"plywood\n", MeshFormat::Ply, "test: expected a PLY file, which begins with the line \"ply\""},
        {gltf, MeshFormat::Glb, "test: expected a binary glTF (GLB) file, which begins with the bytes \"glTF\"; it looks like glTF instead"},
        {glb, MeshFormat::Gltf, "test: expected glTF JSON, which begins with \"{\"; it looks like GLB instead"},
        {"hello", MeshFormat::Gltf, "test: expected glTF JSON, which begins with \"{\""},
        {ply, MeshFormat::Stl,
         "test: expected an STL file: binary, of exactly 84 + 50 bytes per triangle (this file has " + std::to_string(ply.size()) +
             " bytes, which does not match the triangle count in its header), or ASCII, beginning with \"solid\"; it looks like PLY instead"},
        {ply, MeshFormat::Obj, "test: expected OBJ text; it looks like PLY instead"},
        {binaryStlOfOneTriangle(), MeshFormat::Obj, "test: expected OBJ text; it looks like STL instead"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.error);
        const auto r = parse(c.bytes, c.format);
        CHECK_FALSE(r.mesh);
        CHECK(r.error == c.error);
    }
    // A GLB beginning with whitespace and a BOM is still JSON for .gltf.
    CHECK(parse("\xEF\xBB\xBF \n" + gltf, MeshFormat::Gltf).mesh);
}

TEST_CASE("no error message quotes the file: a secret planted in each format never appears") {
    const std::string secret = "TOKEN=hu";
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const struct {
        MeshFormat format;
        std::string bytes;
    } cases[] = {
        {MeshFormat::Obj, "v " + secret + " 0 0\n"},
        {MeshFormat::Obj, tri + "f 1 2 " + secret + "\n"},
        {MeshFormat::Obj, tri + "mtllib " + secret + "\nusemtl " + secret + "\nf 1 2 4\n"},
        {MeshFormat::Obj, tri + "o " + secret + "\ng " + secret + "\n"},
        {MeshFormat::Stl, "solid " + secret + "\nfacet normal 0 0 1\n outer loop\n vertex " + secret + "\n"},
        {MeshFormat::Stl, "solid x\n" + secret + "\n"},
        {MeshFormat::Stl, secret},
        {MeshFormat::Ply, "ply\nformat ascii 1.0\n" + secret + "\nend_header\n"},
        {MeshFormat::Ply, "ply\nformat " + secret + " 1.0\nend_header\n"},
        {MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\nproperty " + secret + " x\nend_header\n"},
        {MeshFormat::Ply, "ply\nformat ascii 1.0\nelement " + secret + " 1\nproperty float x\nend_header\n1\n"},
        {MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                          "end_header\n0 " + secret + " 0\n"},
        {MeshFormat::Ply, "ply\n" + secret},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, " + secret + "}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"x\": \"" + secret + "\n"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"" + secret + "\"}}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"accessors\": [{\"componentType\": 5126, \"count\": 1, "
                           "\"type\": \"" + secret + "\"}]}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 4, \"uri\": \"" + secret + "\"}]}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"buffers\": [{\"byteLength\": 4, \"uri\": \"data:" + secret + "\"}]}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"images\": [{\"name\": \"" + secret + "\"}]}"},
        {MeshFormat::Gltf, "{\"asset\": {\"version\": \"2.0\"}, \"extensionsRequired\": [\"" + secret + "\"]}"},
        {MeshFormat::Glb, "glTF" + secret + std::string(20, '\0')},
        {MeshFormat::Glb, versor::test::glb("{\"asset\": " + secret + "}")},
        {MeshFormat::Gltf, secret},
    };
    for (const auto& c : cases) {
        CAPTURE(c.bytes);
        const auto r = parse(c.bytes, c.format, 100, "leak." + std::string(meshFormatName(c.format)));
        CHECK_FALSE(r.mesh);
        CHECK_FALSE(r.error.empty());
        CHECK_NOT_CONTAINS(r.error, secret);
        CHECK_NOT_CONTAINS(r.error, "TOKEN");
    }
}

TEST_CASE("the loader gives each mesh file what is left of the scene's triangle limit") {
    // Fifteen objects share one file of 1,310,720 triangles (read once,
    // counted fifteen times): 19,660,800 of the 20,000,000 triangles, leaving
    // 339,200 for the last file. One PLY polygon of n + 2 corners is n
    // triangles.
    const versor::test::ScratchFolder folder("mesh-budget");
    const auto polygon = [&](std::uint32_t triangles) {
        Bytes b;
        b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
               "property float z\nelement face 1\nproperty list uint uint vertex_indices\nend_header\n");
        b.vec3(0, 0, 0).vec3(1, 0, 0).vec3(0, 1, 0).u32(triangles + 2);
        for (std::uint32_t k = 0; k < triangles + 2; ++k) b.u32(k % 3);
        return b.str();
    };
    folder.write("shared.ply", polygon(1'310'720));
    folder.write("fits.ply", polygon(339'200));
    folder.write("exceeds.ply", polygon(339'201));
    std::string shared;
    for (int i = 0; i < 15; ++i) shared += "[[object]]\nname = \"s" + std::to_string(i) + "\"\nmesh = \"shared.ply\"\n";
    const auto load = [&](const std::string& file) {
        return loadSceneText(shared + "[[object]]\nname = \"f\"\nmesh = \"" + file + "\"\n", "test.toml", folder.path().string());
    };
    const auto fits = load("fits.ply");
    INFO(versor::test::messages(fits));
    CHECK(fits.scene);
    const auto exceeds = load("exceeds.ply");
    CHECK_FALSE(exceeds.scene);
    CHECK_CONTAINS(versor::test::messages(exceeds),
                   "object[15].mesh: cannot use the mesh file: exceeds.ply: the file has more than 339200 triangles");
}

TEST_CASE("truncated and garbled fixtures of every format are refused or read, never crash") {
    const struct {
        std::string bytes;
        MeshFormat format;
    } fixtures[] = {
        {fixture("tetrahedron.obj"), MeshFormat::Obj},
        {fixture("triangle.stl"), MeshFormat::Stl},
        {binaryStlOfOneTriangle(), MeshFormat::Stl},
        {fixture("square.ply"), MeshFormat::Ply},
        {fixture("triangle.gltf"), MeshFormat::Gltf},
        {versor::test::glb(fixture("triangle.gltf")), MeshFormat::Glb},
    };
    std::mt19937_64& rng = versor::test::rng();
    for (const auto& f : fixtures) {
        CAPTURE(meshFormatName(f.format));
        REQUIRE(parse(f.bytes, f.format).mesh);  // the unharmed file reads
        for (int trial = 0; trial < 300; ++trial) {
            std::string bytes = f.bytes;
            const std::size_t cut = versor::test::uniformInt<std::size_t>(rng, 0, bytes.size());
            if (trial % 3 == 0) {
                bytes.resize(cut);
            } else {
                const int flips = trial % 3 == 1 ? 1 : 8;
                for (int k = 0; k < flips && !bytes.empty(); ++k)
                    bytes[versor::test::uniformInt<std::size_t>(rng, 0, bytes.size() - 1)] =
                        char(versor::test::uniformInt(rng, 0, 255));
            }
            const auto r = parse(bytes, f.format, 1000);
            // Either a mesh that passed every check, or a message.
            if (r.mesh) versor::test::checkWellFormed(*r.mesh);
            else CHECK_FALSE(r.error.empty());
        }
    }
}
