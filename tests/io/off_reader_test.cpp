// OFF (Geomview's Object File Format): what is read, and every way a file is
// refused, each naming its line; a hostile header is refused before memory
// is taken for what it claims.
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"
#include "scene_test_support.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::test::parse;

namespace {
versor::test::Parsed off(const std::string& text, std::size_t maxTriangles = 1'000'000) {
    return parse(text, MeshFormat::Off, maxTriangles, "cube.off");
}

// The cube [-1, 1]³: vertex i has x, y, z = −1 or 1 by bits 0, 1 and 2 of i.
glm::dvec3 corner(int i) { return {2 * (i & 1) - 1, 2 * (i >> 1 & 1) - 1, 2 * (i >> 2 & 1) - 1}; }

// Its six faces, each counter-clockwise seen from outside, with the outward normal.
struct Face {
    std::array<int, 4> corners;
    glm::dvec3 normal;
};
const Face kCubeFaces[6] = {
    {{0, 4, 6, 2}, {-1, 0, 0}}, {{1, 3, 7, 5}, {1, 0, 0}},  {{0, 1, 5, 4}, {0, -1, 0}},
    {{2, 6, 7, 3}, {0, 1, 0}},  {{0, 2, 3, 1}, {0, 0, -1}}, {{4, 5, 7, 6}, {0, 0, 1}},
};

// The cube as OFF: header line 1, counts line 2, vertex i on line 3 + i, face j on line 11 + j.
std::string cubeOff() {
    std::string text = "OFF\n8 6 12\n";
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 p = corner(i);
        text += std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " " + std::to_string(int(p.z)) + "\n";
    }
    for (const Face& f : kCubeFaces)
        text += "4 " + std::to_string(f.corners[0]) + " " + std::to_string(f.corners[1]) + " " +
                std::to_string(f.corners[2]) + " " + std::to_string(f.corners[3]) + "\n";
    return text;
}

glm::dvec3 position(const Mesh& mesh, std::size_t t, std::size_t k) {
    return glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].position);
}

double area(const Mesh& mesh) {
    double sum = 0;
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
        sum += glm::length(glm::cross(position(mesh, t, 1) - position(mesh, t, 0), position(mesh, t, 2) - position(mesh, t, 0))) / 2;
    return sum;
}

const char* kSquareVertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
}  // namespace

TEST_CASE("OFF: a cube of six quads is twelve triangles, fanned from each face's first corner, drawn flat") {
    const auto r = off(cubeOff());
    INFO(r.error);
    REQUIRE(r.mesh);
    const Mesh& mesh = *r.mesh;
    versor::test::checkWellFormed(mesh);
    REQUIRE(mesh.triangleCount() == 12);
    CHECK(mesh.vertices.size() == 36);  // no normals in the file: three vertices of its own a triangle
    CHECK(mesh.flatNormalsDerived);
    CHECK_FALSE(mesh.hasVertexColors);
    CHECK(mesh.bounds.min == glm::dvec3(-1));
    CHECK(mesh.bounds.max == glm::dvec3(1));
    CHECK(area(mesh) == doctest::Approx(6 * 4));  // six faces of side 2
    // Face f's quad a b c d is the triangles (a, b, c) and (a, c, d), in file order.
    for (std::size_t f = 0; f < 6; ++f) {
        const auto& c = kCubeFaces[f].corners;
        const int expected[2][3] = {{c[0], c[1], c[2]}, {c[0], c[2], c[3]}};
        for (std::size_t half = 0; half < 2; ++half) {
            const std::size_t t = 2 * f + half;
            CAPTURE(t);
            for (std::size_t k = 0; k < 3; ++k) CHECK(position(mesh, t, k) == corner(expected[half][k]));
            for (std::size_t k = 0; k < 3; ++k)
                CHECK(glm::length(glm::dvec3(mesh.vertices[mesh.indices[3 * t + k]].normal) - kCubeFaces[f].normal) < 1e-6);
        }
    }
}

TEST_CASE("OFF: comments, blank lines, counts on the keyword's line, CRLF and a count glued to the keyword read alike") {
    // The regular tetrahedron of tests/data/tetrahedron.obj, whose indices count from 1.
    const std::string vertices = "1 1 1\n-1 -1 1\n-1 1 -1\n1 -1 -1\n";
    const std::string faces = "3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
    const auto reference = parse("v 1 1 1\nv -1 -1 1\nv -1 1 -1\nv 1 -1 -1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n",
                                 MeshFormat::Obj, 100, "tetrahedron.obj");
    REQUIRE(reference.mesh);
    std::string crlf;
    for (const char c : "# written by hand\nOFF 4 4 6 # counts here\n" + vertices + faces) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const std::string variants[] = {
        "OFF\n4 4 6\n" + vertices + faces,
        "# a tetrahedron\n\n  OFF   # the keyword\n# the counts:\n\n4 4 6\n" + vertices + "\n# faces\n" + faces,
        "OFF 4 4 6\n" + vertices + faces,
        "OFF 4 4\n" + vertices + faces,  // the edge count is not used, and may be left out
        crlf,
        "OFF4 4 6\n" + vertices + faces,  // as ModelNet writes its headers
        "OFF\n4 4 6\n1 1 1 0.5 0.25\n-1 -1 1\n-1 1 -1\n1 -1 -1\n" + faces + "trailing words after the faces\n",
    };
    for (const std::string& text : variants) {
        CAPTURE(text);
        const auto r = off(text);
        INFO(r.error);
        REQUIRE(r.mesh);
        REQUIRE(r.mesh->triangleCount() == 4);
        for (std::size_t t = 0; t < 4; ++t)
            for (std::size_t k = 0; k < 3; ++k) CHECK(position(*r.mesh, t, k) == position(*reference.mesh, t, k));
        CHECK(r.mesh->bounds.min == glm::dvec3(-1));
        CHECK(r.mesh->bounds.max == glm::dvec3(1));
    }
}

TEST_CASE("OFF: a quad is two triangles, a pentagon three, and a face's colour after its indices is ignored") {
    const auto quad = off(std::string("OFF\n4 1 0\n") + kSquareVertices + "4 0 1 2 3 255 0 0\n");
    INFO(quad.error);
    REQUIRE(quad.mesh);
    CHECK(quad.mesh->triangleCount() == 2);
    CHECK(area(*quad.mesh) == doctest::Approx(1.0));
    for (std::size_t t = 0; t < 2; ++t) CHECK(glm::dvec3(versor::test::faceNormal(*quad.mesh, t)) == glm::dvec3(0, 0, 1));
    // A regular pentagon of circumradius 1: area 5/2 · sin 72°.
    std::string pentagon = "OFF\n5 1 0\n";
    for (int k = 0; k < 5; ++k) pentagon += std::to_string(std::cos(2 * std::numbers::pi * k / 5)) + " " + std::to_string(std::sin(2 * std::numbers::pi * k / 5)) + " 0\n";
    const auto five = off(pentagon + "5 0 1 2 3 4\n");
    REQUIRE(five.mesh);
    CHECK(five.mesh->triangleCount() == 3);
    CHECK(area(*five.mesh) == doctest::Approx(2.5 * std::sin(2 * std::numbers::pi / 5)).epsilon(1e-5));
}

TEST_CASE("NOFF keeps the file's normals, made unit, and COFF gives vertex colours, 0 to 1 or 0 to 255") {
    const auto normals = off("NOFF\n3 1 0\n0 0 0 0 0 2\n1 0 0 0 0 2\n0 1 0 0 0 nan\n3 0 1 2\n");
    INFO(normals.error);
    REQUIRE(normals.mesh);
    CHECK_FALSE(normals.mesh->flatNormalsDerived);
    REQUIRE(normals.mesh->vertices.size() == 3);
    // The third normal is not finite: it is computed from the one triangle, whose winding faces +z.
    for (const Vertex& v : normals.mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));

    // RGBA after xyz; alpha is not used. Colours as floats from 0 to 1 ...
    const auto unit = off("COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 0.5 0 1\n0 1 0 0 0 1 0.5\n3 0 1 2\n");
    INFO(unit.error);
    REQUIRE(unit.mesh);
    CHECK(unit.mesh->hasVertexColors);
    // ... and as MeshLab writes them, from 0 to 255 (a component above 1 says so).
    const auto bytes = off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 51 0 255\n0 1 0 0 0 255 128\n3 0 1 2\n");
    REQUIRE(bytes.mesh);
    // Flat: triangle 0's corners are vertices 0, 1, 2 in order.
    const glm::vec3 expectedUnit[3] = {{1, 0, 0}, {0, 0.5f, 0}, {0, 0, 1}};
    const glm::vec3 expectedBytes[3] = {{1, 0, 0}, {0, 0.2f, 0}, {0, 0, 1}};
    for (std::size_t k = 0; k < 3; ++k) {
        CHECK(glm::length(unit.mesh->vertices[unit.mesh->indices[k]].color - expectedUnit[k]) < 1e-6f);
        CHECK(glm::length(bytes.mesh->vertices[bytes.mesh->indices[k]].color - expectedBytes[k]) < 1e-6f);
    }
    // CNOFF: normals, then colours (the manual's order); ST first adds texture coordinates, not used.
    const auto both = off("STCNOFF\n3 1 0\n0 0 0 0 0 1 1 0 0 1 0 0\n1 0 0 0 0 1 1 0 0 1 1 0\n0 1 0 0 0 1 1 0 0 1 0 1\n3 0 1 2\n");
    INFO(both.error);
    REQUIRE(both.mesh);
    CHECK(both.mesh->hasVertexColors);
    CHECK_FALSE(both.mesh->flatNormalsDerived);
    for (const Vertex& v : both.mesh->vertices) {
        CHECK(v.color == glm::vec3(1, 0, 0));
        CHECK(v.normal == glm::vec3(0, 0, 1));
    }
}

TEST_CASE("OFF: every malformed file is refused with its line and what was expected") {
    const std::string square = std::string(kSquareVertices);
    // Comment lines that only add bytes, so that a count the file cannot
    // hold is not what refuses it first.
    const std::string padding = "# " + std::string(80, '.') + "\n";
    const struct {
        std::string text;
        std::string error;
    } cases[] = {
        {"4OFF\n4 1 0\n", "cube.off:1: 4OFF and nOFF (vertices of other than three coordinates) are not read; expected OFF, COFF, NOFF or CNOFF"},
        {"nOFF\n3\n4 1 0\n", "cube.off:1: 4OFF and nOFF (vertices of other than three coordinates) are not read; expected OFF, COFF, NOFF or CNOFF"},
        {"OFF BINARY\n4 1 0\n", "cube.off:1: binary OFF is not read; expected OFF text"},
        {"OFF\n", "cube.off:1: the file ends before the counts: vertices, faces and edges"},
        {"OFF\n# no counts\n\n", "cube.off:3: the file ends before the counts: vertices, faces and edges"},
        {"OFF 4\n" + square, "cube.off:1: expected the counts \"VERTICES FACES EDGES\", whole numbers of at least 0 (EDGES may be left out)"},
        {"OFF\n4 x 0\n" + square, "cube.off:2: expected the counts \"VERTICES FACES EDGES\", whole numbers of at least 0 (EDGES may be left out)"},
        {"OFF\n4 -1 0\n" + square, "cube.off:2: expected the counts \"VERTICES FACES EDGES\", whole numbers of at least 0 (EDGES may be left out)"},
        {"OFF\n4 1 0 7\n" + square, "cube.off:2: expected the counts \"VERTICES FACES EDGES\", whole numbers of at least 0 (EDGES may be left out)"},
        // Truncated: the counts more than the bytes left can hold, or (padded) the lines run out.
        {"OFF\n4 1 0\n0 0 0\n1 0 0\n", "cube.off:2: the counts declare more vertices and faces than the rest of the file can hold"},
        {"OFF\n4 1 0\n0 0 0\n1 0 0\n" + padding, "cube.off:5: the file ends after 2 of the 4 vertices the counts declare"},
        {"OFF\n4 2 0\n" + square + "3 0 1 2\n" + padding, "cube.off:8: the file ends after 1 of the 2 faces the counts declare"},
        {"OFF\n4 1 0\n" + square + "3 0 1 4\n", "cube.off:7: face 0 uses vertex 4, outside the 4 vertices (OFF indices count from 0)"},
        {"OFF\n4 1 0\n" + square + "3 0 -1 2\n", "cube.off:7: face 0 uses vertex -1, outside the 4 vertices (OFF indices count from 0)"},
        {"OFF\n4 2 0\n" + square + "3 0 1 2\n2 0 1\n" + padding, "cube.off:8: face 1 has 2 vertices; a face needs at least 3"},
        {"OFF\n4 1 0\n" + square + "0\n" + padding, "cube.off:7: face 0 has 0 vertices; a face needs at least 3"},
        {"OFF\n4 1 0\n" + square + "4 0 1 2\n", "cube.off:7: face 0: expected 4 vertex indices, found 3"},
        {"OFF\n4 1 0\n" + square + "3 0 1 two\n", "cube.off:7: face 0: expected whole numbers as its vertex indices"},
        {"OFF\n4 1 0\n" + square + "3 0 1 2.0\n", "cube.off:7: face 0: expected whole numbers as its vertex indices"},
        {"OFF\n4 1 0\n" + square + "three 0 1 2\n", "cube.off:7: face 0: expected its number of vertices, then their indices"},
        {"OFF\n4 1 0\n0 0 0\n1 zero 0\n1 1 0\n0 1 0\n3 0 1 2\n", "cube.off:4: vertex 1: expected the numbers x y z"},
        {"OFF\n4 1 0\n0 0 0\n1 0\n1 1 0\n0 1 0\n3 0 1 2\n" + padding, "cube.off:4: vertex 1: expected the numbers x y z"},
        {"OFF\n4 1 0\n0 0 0\n1 nan 0\n1 1 0\n0 1 0\n3 0 1 2\n", "cube.off:4: vertex 1 is not finite"},
        {"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1e39 0\n0 1 0\n3 0 1 2\n", "cube.off:5: vertex 2 is not finite"},
        {"NOFF\n4 1 0\n" + square + "3 0 1 2\n" + padding, "cube.off:3: vertex 0: expected the numbers x y z nx ny nz"},
        {"COFF\n4 1 0\n" + square + "3 0 1 2\n" + padding, "cube.off:3: vertex 0: expected the numbers x y z r g b"},
        {"CNOFF\n1 1 0\n0 0 0 0 0 1 1 0\n" + padding, "cube.off:3: vertex 0: expected the numbers x y z nx ny nz r g b"},
        {"COFF\n3 1 0\n0 0 0 inf 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n", "cube.off:3: vertex 0 has a colour that is not finite"},
        {"OFF\n0 0 0\n", "cube.off: the file has no triangles"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        const auto r = off(c.text);
        CHECK_FALSE(r.mesh);
        CHECK(r.error == c.error);
    }
}

TEST_CASE("OFF: content of another format is refused by its first word, and OFF text is recognised elsewhere") {
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n";
    CHECK(off(ply).error == "cube.off: expected an OFF file, which begins with the keyword OFF; it looks like PLY instead");
    CHECK(off("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").error == "cube.off: expected an OFF file, which begins with the keyword OFF");
    // The prefixes come in the manual's order, in upper case (n is a dimension, N normals).
    for (const char* word : {"NCOFF", "off", "OFFICE", "XOFF", "COFFEE", "SOFF"}) {
        CAPTURE(word);
        CHECK(off(std::string(word) + "\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").error ==
              "cube.off: expected an OFF file, which begins with the keyword OFF");
    }
    // A .obj or .ply holding OFF text: the hint names OFF, even after comments.
    const std::string text = "# from a tool\n\nOFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    CHECK(parse(text, MeshFormat::Obj, 100, "x.obj").error == "x.obj: expected OBJ text; it looks like OFF instead");
    CHECK(parse(text, MeshFormat::Ply, 100, "x.ply").error ==
          "x.ply: expected a PLY file, which begins with the line \"ply\"; it looks like OFF instead");
    CHECK(meshFormatForExtension("models/m123.off") == MeshFormat::Off);
    CHECK(meshFormatForExtension("M123.OFF") == MeshFormat::Off);
    CHECK(meshFormatName(MeshFormat::Off) == "OFF");
}

TEST_CASE("OFF: counts past the triangle budget, or past what the file can hold, are refused before memory is taken") {
    // Two billion faces claimed by a file of a few bytes: refused at the
    // counts, never reserved (which would fail for memory instead).
    CHECK(off("OFF 3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", 1000).error ==
          "cube.off:1: the file has more than 1000 triangles, the most this mesh may have");
    CHECK(off("OFF 2000000000 1 0\n0 0 0\n", 1000).error ==
          "cube.off:1: the file has more than 3000 vertices, three for each triangle this mesh may have");
    // With a budget that allows them, the bytes do not.
    CHECK(off("OFF 3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", std::size_t(1) << 40).error ==
          "cube.off:1: the counts declare more vertices and faces than the rest of the file can hold");
    CHECK(off("OFF 1000000000 1 0\n0 0 0\n", SIZE_MAX).error ==
          "cube.off:1: the counts declare more vertices and faces than the rest of the file can hold");
    CHECK(off("OFF 3 9223372036854775807 0\n0 0 0\n", SIZE_MAX).error ==
          "cube.off:1: the counts declare more vertices and faces than the rest of the file can hold");
    // One face of a billion corners is a billion triangles, refused before its indices are read.
    const std::string square = std::string("OFF\n4 2 0\n") + kSquareVertices;
    CHECK(off(square + "1000000000 0 1 2\n3 0 1 2\n", 1000).error ==
          "cube.off:7: the file has more than 1000 triangles, the most this mesh may have");
    // The budget counts every face: 2 + 2 triangles of a budget of 3.
    CHECK(off(square + "4 0 1 2 3\n4 0 1 2 3\n", 3).error ==
          "cube.off:8: the file has more than 3 triangles, the most this mesh may have");
    CHECK(off(square + "4 0 1 2 3\n4 0 1 2 3\n", 4).mesh);
}

TEST_CASE("OFF: a scene names a .off mesh, which loads through the format table") {
    const versor::test::ScratchFolder folder("off-scene");
    folder.write("cube.off", cubeOff());
    folder.write("misnamed.off", "ply\nformat ascii 1.0\nelement vertex 0\nend_header\n");
    const auto good = loadSceneText("[[object]]\nname = \"cube\"\nmesh = \"cube.off\"\n", "test.toml", folder.path().string());
    INFO(versor::test::messages(good));
    REQUIRE(good.scene);
    const Mesh& mesh = *good.scene->objects[0].mesh;
    CHECK(mesh.triangleCount() == 12);
    CHECK(mesh.bounds.min == glm::dvec3(-1));
    CHECK(mesh.bounds.max == glm::dvec3(1));
    const auto bad = loadSceneText("[[object]]\nname = \"m\"\nmesh = \"misnamed.off\"\n", "test.toml", folder.path().string());
    CHECK_FALSE(bad.scene);
    CHECK_CONTAINS(versor::test::messages(bad),
                   "object[0].mesh: cannot use the mesh file: misnamed.off: expected an OFF file, which begins with the keyword OFF; "
                   "it looks like PLY instead");
}

TEST_CASE("OFF: truncated and garbled cubes are refused or read, never crash") {
    const std::string cube = cubeOff();
    std::mt19937_64& rng = versor::test::rng();
    for (int trial = 0; trial < 600; ++trial) {
        std::string bytes = cube;
        if (trial % 3 == 0) {
            bytes.resize(versor::test::uniformInt<std::size_t>(rng, 0, bytes.size()));
        } else {
            const int flips = trial % 3 == 1 ? 1 : 8;
            for (int k = 0; k < flips; ++k)
                bytes[versor::test::uniformInt<std::size_t>(rng, 0, bytes.size() - 1)] = char(versor::test::uniformInt(rng, 0, 255));
        }
        const auto r = off(bytes, 1000);
        if (r.mesh) versor::test::checkWellFormed(*r.mesh);
        else CHECK_FALSE(r.error.empty());
    }
}
