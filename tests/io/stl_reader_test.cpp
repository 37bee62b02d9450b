// STL, binary and ASCII: the size rule that tells them apart, flat normals
// from the winding, and every way a file is refused.
#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::base::ReadPolicy;
using versor::test::Bytes;
using versor::test::parse;

namespace {
versor::test::Parsed stl(const std::string& bytes, std::size_t maxTriangles = 1'000'000) {
    return parse(bytes, MeshFormat::Stl, maxTriangles, "part.stl");
}

// A binary STL of the given triangles (three corners each), with a stored
// normal that is deliberately wrong: versor computes its own.
std::string binaryStl(const std::vector<std::array<glm::vec3, 3>>& triangles, const std::string& header = "binary") {
    Bytes b;
    std::string comment = header;
    comment.resize(80, ' ');
    b.text(comment).u32(std::uint32_t(triangles.size()));
    for (const auto& t : triangles) {
        b.vec3(0, 0, -7);
        for (const glm::vec3& p : t) b.vec3(p.x, p.y, p.z);
        b.u16(0);
    }
    return b.str();
}

const std::vector<std::array<glm::vec3, 3>> kSquare = {
    {glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(2, 2, 0)},
    {glm::vec3(0, 0, 0), glm::vec3(2, 2, 0), glm::vec3(0, 2, 0)},
};

std::string asciiFacet(const std::string& a, const std::string& b, const std::string& c) {
    return "facet normal 0 0 1\n outer loop\n  vertex " + a + "\n  vertex " + b + "\n  vertex " + c +
           "\n endloop\nendfacet\n";
}
}  // namespace

TEST_CASE("STL: the ASCII fixture gives one triangle facing +z") {
    std::string error;
    const auto mesh = readMeshFile(std::string(VERSOR_TEST_DATA_DIR) + "/triangle.stl", ReadPolicy(), 10, error);
    INFO(error);
    REQUIRE(mesh);
    CHECK(mesh->triangleCount() == 1);
    versor::test::checkWellFormed(*mesh);
    for (const Vertex& v : mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
    CHECK(mesh->bounds.max == glm::dvec3(1, 1, 0));
}

TEST_CASE("STL: binary files give flat normals from the winding, whatever normal they store") {
    const auto r = stl(binaryStl(kSquare));
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 2);
    CHECK(r.mesh->vertices.size() == 6);
    versor::test::checkWellFormed(*r.mesh);
    for (const Vertex& v : r.mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
    CHECK(r.mesh->bounds.min == glm::dvec3(0));
    CHECK(r.mesh->bounds.max == glm::dvec3(2, 2, 0));
}

TEST_CASE("STL: a binary file whose header begins with solid is binary, by its size") {
    const auto r = stl(binaryStl(kSquare, "solid but binary"));
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 2);
}

TEST_CASE("STL: ASCII with several solids, upper-case keywords and CRLF line ends") {
    const std::string text = "SOLID a\r\n" + asciiFacet("0 0 0", "1 0 0", "0 1 0") + "ENDSOLID a\r\nsolid b\n" +
                             asciiFacet("0 0 1", "1 0 1", "0 1 1") + "endsolid b\n";
    const auto r = stl(text);
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 2);
    CHECK(r.mesh->bounds.max == glm::dvec3(1, 1, 1));
}

TEST_CASE("STL: NaN or infinity in a later vertex names that vertex") {
    std::vector<std::array<glm::vec3, 3>> triangles = kSquare;
    triangles[1][2].y = std::nanf("");
    CHECK(stl(binaryStl(triangles)).error == "part.stl: vertex 5 (corner 2 of triangle 1) is not finite");
    triangles[1][2].y = INFINITY;
    CHECK(stl(binaryStl(triangles)).error == "part.stl: vertex 5 (corner 2 of triangle 1) is not finite");
    const std::string text = "solid s\n" + asciiFacet("0 0 0", "1 0 0", "0 1 0") + asciiFacet("0 0 0", "1 nan 0", "0 1 0") +
                             "endsolid s\n";
    CHECK(stl(text).error == "part.stl:12: vertex 4 is not finite");
}

TEST_CASE("STL: a binary header that counts more triangles than the file holds is neither form") {
    // STL has no indices; its one count is the header's.
    std::string bytes = binaryStl(kSquare);
    bytes[80] = 3;
    const auto r = stl(bytes);
    CHECK_FALSE(r.mesh);
    CHECK(r.error == "part.stl: expected an STL file: binary, of exactly 84 + 50 bytes per triangle (this file has 184 "
                     "bytes, which does not match the triangle count in its header), or ASCII, beginning with \"solid\"");
}

TEST_CASE("STL: truncated files are refused") {
    const std::string binary = binaryStl(kSquare);
    CHECK_CONTAINS(stl(binary.substr(0, binary.size() - 10)).error, "does not match the triangle count in its header");
    CHECK_CONTAINS(stl(binary.substr(0, 40)).error, "is too short for the header");
    // Truncated, with a header that begins with "solid": read as ASCII, and said to be neither.
    const std::string solidBinary = binaryStl(kSquare, "solid x");
    CHECK_CONTAINS(stl(solidBinary.substr(0, solidBinary.size() - 1)).error,
                   "(as ASCII; as binary STL, its size is not 84 + 50 bytes per triangle its header declares)");
    const std::string text = "solid s\n" + asciiFacet("0 0 0", "1 0 0", "0 1 0") + "endsolid s\n";
    CHECK(stl(text.substr(0, text.find("endloop"))).error == "part.stl:7: expected \"endloop\" before the end of the file");
    CHECK(stl(text.substr(0, text.find("0 1 0") + 3)).error ==
          "part.stl:6: expected the coordinates of vertex 2 before the end of the file");
    CHECK(stl(text.substr(0, text.find("endsolid"))).error == "part.stl:9: expected \"endsolid\" before the end of the file");
}

TEST_CASE("STL: ASCII grammar errors name the line and what was expected") {
    CHECK(stl("solid s\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0\n  vertex 0 1 0\n").error ==
          "part.stl:6: vertex 1: expected three numbers x y z");
    CHECK(stl("solid s\nfacet normal 0 0 1\n inner loop\n").error == "part.stl:3: expected \"outer\"");
    CHECK(stl("solid s\nfacets\n").error == "part.stl:2: expected \"facet\" or \"endsolid\"");
}

TEST_CASE("STL: the triangle budget is checked before the triangles are read") {
    CHECK(stl(binaryStl(kSquare), 2).mesh);
    CHECK(stl(binaryStl(kSquare), 1).error == "part.stl: the file has more than 1 triangles, the most this mesh may have");
    // ASCII: at the facet that would exceed it.
    const std::string text = "solid s\n" + asciiFacet("0 0 0", "1 0 0", "0 1 0") + asciiFacet("0 0 0", "1 0 0", "0 1 0") +
                             "endsolid s\n";
    CHECK(stl(text, 2).mesh);
    CHECK(stl(text, 1).error == "part.stl:10: the file has more than 1 triangles, the most this mesh may have");
}
