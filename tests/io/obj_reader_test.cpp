// OBJ through tinyobjloader: what is read, and every way a file is refused,
// each naming its line.
#include <sys/inotify.h>

#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::base::ReadPolicy;
using versor::test::parse;

namespace {
versor::test::Parsed obj(const std::string& text, std::size_t maxTriangles = 1'000'000) {
    return parse(text, MeshFormat::Obj, maxTriangles, "cube.obj");
}
const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
}  // namespace

TEST_CASE("OBJ: a tetrahedron without normals is drawn flat: each corner has its face's normal, following the winding") {
    std::string error;
    const ReadPolicy none;
    const auto mesh = readMeshFile(std::string(VERSOR_TEST_DATA_DIR) + "/tetrahedron.obj", none, 100, error);
    INFO(error);
    REQUIRE(mesh);
    CHECK(mesh->triangleCount() == 4);
    CHECK(mesh->vertices.size() == 12);  // three of its own a triangle
    CHECK(mesh->flatNormalsDerived);
    CHECK(mesh->bounds.min == glm::dvec3(-1));
    CHECK(mesh->bounds.max == glm::dvec3(1));
    versor::test::checkWellFormed(*mesh);
    // The fixture's faces are wound clockwise seen from outside, so each
    // face's normal, (b − a) × (c − a) made unit, points in: along −centroid.
    for (std::size_t t = 0; t < mesh->triangleCount(); ++t) {
        const glm::dvec3 a(mesh->vertices[mesh->indices[3 * t]].position), b(mesh->vertices[mesh->indices[3 * t + 1]].position),
            c(mesh->vertices[mesh->indices[3 * t + 2]].position);
        const glm::dvec3 face = glm::normalize(glm::cross(b - a, c - a));
        CHECK(glm::dot(face, -glm::normalize(a + b + c)) == doctest::Approx(1).epsilon(1e-6));
        for (int k = 0; k < 3; ++k) CHECK(glm::length(glm::dvec3(mesh->vertices[mesh->indices[3 * t + std::size_t(k)]].normal) - face) < 1e-6);
    }
}

TEST_CASE("PLY: a pyramid without normals is flat too, and a file with normals keeps them") {
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n";
    const std::string faces = "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                              "3 0 2 1\n3 0 3 2\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n";
    const auto r = parse(header + faces, MeshFormat::Ply, 1000, "pyramid.ply");
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->flatNormalsDerived);
    CHECK(r.mesh->vertices.size() == 18);
    for (std::size_t t = 0; t < r.mesh->triangleCount(); ++t) {
        const glm::dvec3 a(r.mesh->vertices[3 * t].position), b(r.mesh->vertices[3 * t + 1].position), c(r.mesh->vertices[3 * t + 2].position);
        const glm::dvec3 face = glm::normalize(glm::cross(b - a, c - a));
        for (std::size_t k = 0; k < 3; ++k) CHECK(glm::length(glm::dvec3(r.mesh->vertices[3 * t + k].normal) - face) < 1e-6);
    }
    // The base's two triangles both face -z.
    CHECK(glm::length(glm::dvec3(r.mesh->vertices[0].normal) - glm::dvec3(0, 0, -1)) < 1e-6);
    // An OBJ with normals is read as written.
    const auto smooth = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n");
    REQUIRE(smooth.mesh);
    CHECK_FALSE(smooth.mesh->flatNormalsDerived);
    CHECK(smooth.mesh->vertices.size() == 3);
}

TEST_CASE("OBJ: quads are fanned, file normals are kept per corner, relative indices count back") {
    // A unit square in z = 0 as one quad with normal +z (written unnormalized),
    // then the same square again with relative indices and no normals.
    const auto r = obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 2\n"
                       "f 1//1 2//1 3//1 4//1\n"
                       "f -4 -3 -2 -1\n");
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 4);
    CHECK(r.mesh->vertices.size() == 8);  // (position, normal) pairs: 4 with the normal, 4 without
    versor::test::checkWellFormed(*r.mesh);
    for (const Vertex& v : r.mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
    CHECK(r.mesh->bounds.max == glm::dvec3(1, 1, 0));
}

TEST_CASE("OBJ: CRLF and lone CR line ends count as lines in messages") {
    CHECK(obj("v 0 0 0\r\nv 1 0 0\r\nv 0 nan 0\r\nf 1 2 3\r\n").error == "cube.obj:3: vertex 2 is not finite");
    CHECK(obj("v 0 0 0\rv 1 0 0\rv 0 nan 0\rf 1 2 3\r").error == "cube.obj:3: vertex 2 is not finite");
    CHECK(obj("# c\n\n\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").error ==
          "cube.obj:7: a face uses a vertex past the 3 vertices of the file");
}

TEST_CASE("OBJ: NaN, infinity or a non-number in any vertex is an error at its line") {
    const std::string later = std::string(kTriangle) + "v 2 2 2\nv 3 3 3\nv 4 inf 4\nf 1 2 3\n";
    CHECK(obj(later).error == "cube.obj:6: vertex 5 is not finite");
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n").error == "cube.obj:3: vertex 2 is not finite");
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1e39 0\nf 1 2 3\n").error == "cube.obj:3: vertex 2 is not finite");  // beyond a float
    // tinyobjloader alone reads these as 0.
    CHECK(obj("v 0 0 0\nv 1 abc 0\nv 0 1 0\nf 1 2 3\n").error == "cube.obj:2: vertex 1: expected three numbers x y z");
    CHECK(obj("v 0 0 0\nv 1 0x10 0\nv 0 1 0\nf 1 2 3\n").error == "cube.obj:2: vertex 1: expected three numbers x y z");
    CHECK(obj("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n").error == "cube.obj:2: vertex 1: expected three coordinates x y z");
    // Written forms that are numbers: a sign, no leading digit, an exponent, a fourth (w) coordinate.
    const auto ok = obj("v +0 -.5 1e-3\nv 1. 0 0 1\nv 0 1E+0 0\nf 1 2 3\n");
    INFO(ok.error);
    CHECK(ok.mesh);
}

TEST_CASE("OBJ: an index past the vertices, zero, or reaching before the first is refused at its line") {
    CHECK(obj(std::string(kTriangle) + "f 1 2 3\nf 1 2 9\n").error ==
          "cube.obj:5: a face uses a vertex past the 3 vertices of the file");
    CHECK(obj(std::string(kTriangle) + "f 0 1 2\n").error == "cube.obj:4: face 0: a vertex index of 0; OBJ indices count from 1");
    CHECK(obj(std::string(kTriangle) + "f -1 -2 -4\n").error ==
          "cube.obj:4: face 0: a relative vertex index reaches before the first vertex");
    // atoi would wrap this to a valid-looking index.
    CHECK(obj(std::string(kTriangle) + "f 1 2 99999999999\n").error ==
          "cube.obj:4: face 0: expected a whole number as each corner's vertex index");
    CHECK(obj(std::string(kTriangle) + "f 1 2 3x\n").error ==
          "cube.obj:4: face 0: expected a whole number as each corner's vertex index");
    CHECK(obj(std::string(kTriangle) + "vn 0 0 1\nf 1//1 2//1 3//2\n").error ==
          "cube.obj:5: a face uses a normal past the 1 normals of the file");
    // A face may name a vertex defined after it.
    const auto forward = obj("v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n");
    INFO(forward.error);
    CHECK(forward.mesh);
}

TEST_CASE("OBJ: a truncated file is refused where it stops, or has no triangles") {
    const std::string whole = std::string(kTriangle) + "f 1 2 3\n";
    CHECK(obj(whole.substr(0, whole.find("v 0 1 0") + 5)).error == "cube.obj:3: vertex 2: expected three coordinates x y z");
    CHECK(obj(whole.substr(0, whole.find("f 1 2 3"))).error == "cube.obj: the file has no triangles");
    CHECK(obj("").error == "cube.obj: the file has no triangles");
}

TEST_CASE("OBJ: binary content is not OBJ text") {
    const auto r = obj(std::string("v 0 0 0\n\0\x01\x02", 11));
    CHECK_FALSE(r.mesh);
    CHECK(r.error == "cube.obj: expected OBJ text, without NUL bytes (this file holds binary data)");
}

TEST_CASE("OBJ: the triangle budget stops a file at the face that would exceed it") {
    const std::string quads = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 3 4\n";
    CHECK(obj(quads, 4).mesh);
    CHECK(obj(quads, 3).error == "cube.obj:6: the file has more than 3 triangles, the most this mesh may have");
    CHECK(obj(quads, 0).error == "cube.obj:5: the file has more than 0 triangles, the most this mesh may have");
    // One face of a million corners is refused before tinyobjloader holds its corners.
    std::string huge = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf";
    for (int k = 0; k < 1'000'000; ++k) huge += k % 2 ? " 2" : " 3";
    CHECK(obj(huge + "\n", 1000).error == "cube.obj:4: the file has more than 1000 triangles, the most this mesh may have");
    // Vertices beyond three per allowed triangle are refused as they are read.
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\n", 1).error ==
          "cube.obj:4: the file has more than 3 vertices, three for each triangle this mesh may have");
}

TEST_CASE("OBJ: mtllib never opens the material file") {
    const versor::test::ScratchFolder folder("obj-mtllib");
    const auto material = folder.write("materials.mtl", "newmtl red\nKd 1 0 0\n");
    const auto mesh = folder.write("cube.obj", "mtllib materials.mtl\nmtllib /etc/passwd\nusemtl red\n" + std::string(kTriangle) +
                                                   "f 1 2 3\n");
    const int watch = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    REQUIRE(watch >= 0);
    REQUIRE(inotify_add_watch(watch, material.c_str(), IN_OPEN | IN_ACCESS) >= 0);
    const auto opened = [&] {
        char events[4096];
        return ::read(watch, events, sizeof events) > 0;
    };
    // The watch works: opening the file is seen.
    std::ifstream(material).get();
    CHECK(opened());

    ReadPolicy policy;
    REQUIRE(policy.allow(folder.path()).ok());
    std::string error;
    const auto read = readMeshFile(mesh, policy, 100, error);
    INFO(error);
    CHECK(read);
    CHECK_FALSE(opened());
    ::close(watch);
}
