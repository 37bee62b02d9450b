// PLY in its three encodings: what is read, what is skipped, and every count
// a hostile header can declare.

#include "mesh_test_support.hpp"
#include "quat_test_support.hpp"

using namespace versor::scene;
using namespace versor::io;
using versor::base::ReadPolicy;
using versor::test::Bytes;
using versor::test::parse;

namespace {
enum class Encoding { Ascii, Little, Big };

const char* formatLine(Encoding e) {
    return e == Encoding::Ascii ? "format ascii 1.0\n" : e == Encoding::Little ? "format binary_little_endian 1.0\n"
                                                                             : "format binary_big_endian 1.0\n";
}

versor::test::Parsed ply(const std::string& bytes, std::size_t maxTriangles = 1'000'000) {
    return parse(bytes, MeshFormat::Ply, maxTriangles, "square.ply");
}

// The unit square in z = 0 as two triangles, its corners red, green, blue and
// white. Header lines 1 to 13; in ascii, vertex i is on line 14 + i and face
// j on line 18 + j.
std::string squarePly(Encoding e, int badIndex = -1, float badY = 0) {
    std::string header = std::string("ply\n") + formatLine(e) +
                         "comment written by a test\nelement vertex 4\nproperty float x\nproperty float y\n"
                         "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
                         "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
    const float xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const int colour[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
    const int faces[2][3] = {{0, 1, 2}, {0, 2, badIndex >= 0 ? badIndex : 3}};
    if (e == Encoding::Ascii) {
        std::string body;
        for (int v = 0; v < 4; ++v) {
            const std::string y = v == 2 && badY != 0 ? (std::isnan(badY) ? "nan" : "inf") : std::to_string(xy[v][1]);
            body += std::to_string(xy[v][0]) + " " + y + " 0 " + std::to_string(colour[v][0]) + " " +
                    std::to_string(colour[v][1]) + " " + std::to_string(colour[v][2]) + "\n";
        }
        for (const auto& f : faces) body += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
        return header + body;
    }
    Bytes b(e == Encoding::Big);
    b.text(header);
    for (int v = 0; v < 4; ++v)
        b.vec3(xy[v][0], v == 2 && badY != 0 ? badY : xy[v][1], 0)
            .u8(std::uint8_t(colour[v][0]))
            .u8(std::uint8_t(colour[v][1]))
            .u8(std::uint8_t(colour[v][2]));
    for (const auto& f : faces) b.u8(3).i32(f[0]).i32(f[1]).i32(f[2]);
    return b.str();
}

const Encoding kEncodings[] = {Encoding::Ascii, Encoding::Little, Encoding::Big};
const char* kNames[] = {"ascii", "binary_little_endian", "binary_big_endian"};
}  // namespace

TEST_CASE("PLY: the same square in ascii and both binary byte orders reads alike, with its vertex colours") {
    for (int i = 0; i < 3; ++i) {
        CAPTURE(kNames[i]);
        const auto r = ply(squarePly(kEncodings[i]));
        INFO(r.error);
        REQUIRE(r.mesh);
        CHECK(r.mesh->triangleCount() == 2);
        CHECK(r.mesh->vertices.size() == 6);  // no normals in the file: flat, three vertices a triangle
        CHECK(r.mesh->flatNormalsDerived);
        versor::test::checkWellFormed(*r.mesh);
        for (const Vertex& v : r.mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
        CHECK(r.mesh->hasVertexColors);
        CHECK(r.mesh->vertices[0].color == glm::vec3(1, 0, 0));
        CHECK(r.mesh->vertices[2].color == glm::vec3(0, 0, 1));
        CHECK(r.mesh->bounds.max == glm::dvec3(1, 1, 0));
    }
    std::string error;
    const auto fixture = readMeshFile(std::string(VERSOR_TEST_DATA_DIR) + "/square.ply", ReadPolicy(), 10, error);
    INFO(error);
    REQUIRE(fixture);
    CHECK(fixture->triangleCount() == 2);
    CHECK_FALSE(fixture->hasVertexColors);
}

TEST_CASE("PLY: coordinates of any scalar type, other properties and elements skipped, polygons fanned, normals kept") {
    // Big-endian: x double, y short, z uchar, with a float and a float list
    // between them; an element of edges between vertices and faces; an empty
    // element that declares a huge count; faces with a flag before a ushort
    // list of uint indices.
    Bytes b(true);
    b.text("ply\nformat binary_big_endian 1.0\nelement vertex 5\nproperty double x\nproperty float confidence\n"
           "property short y\nproperty list uchar float extra\nproperty uchar z\n"
           "property float nx\nproperty float ny\nproperty float nz\n"
           "element edge 1\nproperty int vertex1\nproperty int vertex2\nelement nothing 99999999999\n"
           "element face 1\nproperty uchar flags\nproperty list ushort uint vertex_index\nend_header\n");
    const int corners[5][2] = {{0, 0}, {2, 0}, {3, 2}, {1, 3}, {-1, 2}};  // a convex pentagon in z = 1
    for (const auto& c : corners) {
        b.f64(c[0]).f32(0.5f).i16(std::int16_t(c[1])).u8(2).f32(9).f32(9).u8(1);
        b.f32(0).f32(0).f32(5);  // unnormalized +z
    }
    b.i32(0).i32(1);
    b.u8(7).u16(5).u32(0).u32(1).u32(2).u32(3).u32(4);
    const auto r = ply(b.str());
    INFO(r.error);
    REQUIRE(r.mesh);
    CHECK(r.mesh->triangleCount() == 3);
    versor::test::checkWellFormed(*r.mesh);
    for (const Vertex& v : r.mesh->vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
    CHECK_FALSE(r.mesh->hasVertexColors);
    CHECK(r.mesh->bounds.min == glm::dvec3(-1, 0, 1));
    CHECK(r.mesh->bounds.max == glm::dvec3(3, 3, 1));
    for (std::size_t t = 0; t < 3; ++t) CHECK(versor::test::faceNormal(*r.mesh, t) == glm::vec3(0, 0, 1));
}

TEST_CASE("PLY: NaN or infinity in a later vertex names it, and its line in ascii") {
    CHECK(ply(squarePly(Encoding::Ascii, -1, NAN)).error == "square.ply:16: vertex 2 is not finite");
    CHECK(ply(squarePly(Encoding::Ascii, -1, INFINITY)).error == "square.ply:16: vertex 2 is not finite");
    CHECK(ply(squarePly(Encoding::Little, -1, NAN)).error == "square.ply: vertex 2 is not finite");
    CHECK(ply(squarePly(Encoding::Big, -1, INFINITY)).error == "square.ply: vertex 2 is not finite");
}

TEST_CASE("PLY: an index past the declared vertices, or below 0, is refused") {
    CHECK(ply(squarePly(Encoding::Ascii, 4)).error == "square.ply:19: face 1 uses a vertex past the 4 vertices the header declares");
    CHECK(ply(squarePly(Encoding::Little, 4)).error == "square.ply: face 1 uses a vertex past the 4 vertices the header declares");
    CHECK(ply(squarePly(Encoding::Big, 1000000)).error == "square.ply: face 1 uses a vertex past the 4 vertices the header declares");
    // int is signed: -1 would be UINT32_MAX if read as unsigned.
    std::string negative = squarePly(Encoding::Little);
    negative.replace(negative.size() - 4, 4, std::string("\xff\xff\xff\xff", 4));
    CHECK(ply(negative).error == "square.ply: face 1 uses a vertex index below 0");
}

TEST_CASE("PLY: truncated data is refused before or where it runs out") {
    for (int i = 0; i < 3; ++i) {
        CAPTURE(kNames[i]);
        const std::string whole = squarePly(kEncodings[i]);
        const std::size_t dataStart = whole.find("end_header\n") + 11;
        // Cut within the vertices: the header's counts no longer fit.
        CHECK(ply(whole.substr(0, dataStart + 10)).error ==
              "square.ply:4: the element declared here has more entries than the rest of the file can hold");
        // Cut within the last face: its list no longer fits the bytes left.
        const auto r = ply(whole.substr(0, whole.size() - 3));
        CHECK_FALSE(r.mesh);
        CHECK(r.error == (i == 0 ? "square.ply:19: face 1 has a list longer than the rest of the file can hold"
                                 : "square.ply: face 1 has a list longer than the rest of the file can hold"));
    }
    // Ascii cut within vertex 3, padded with spaces so the counts still fit:
    // the values run out.
    const std::string whole = squarePly(Encoding::Ascii);
    const std::size_t lastVertex = whole.find("0.000000 1.000000 0 255 255 255");
    REQUIRE(lastVertex != std::string::npos);
    CHECK(ply(whole.substr(0, lastVertex + 9) + std::string(40, ' ')).error == "square.ply:17: the file ends inside vertex 3");
}

TEST_CASE("PLY: a header without end_header is refused promptly, however long the file") {
    CHECK(ply("ply\nformat ascii 1.0\nelement vertex 0\n").error ==
          "square.ply:4: the header ends without an end_header line");
    std::string endless = "ply\nformat ascii 1.0\n";
    while (endless.size() < (16u << 20)) endless += "comment this header never ends\n";
    // Only the first 64 KiB are looked at, which the message says.
    const auto r = ply(endless);
    CHECK_CONTAINS(r.error, "no end_header line within the first 65536 bytes; a PLY header may be at most that long");
}

TEST_CASE("PLY: counts larger than the file are refused before anything is allocated for them") {
    const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                               "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
    Bytes b;
    b.text(header).vec3(0, 0, 0).vec3(1, 0, 0).vec3(0, 1, 0).u32(0xFFFFFFFFu).i32(0).i32(1).i32(2);
    CHECK(ply(b.str()).error == "square.ply: face 0 has a list longer than the rest of the file can hold");
    const std::string ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 1\nproperty list uint int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                              "4000000000 0 1 2\n";
    CHECK(ply(ascii).error == "square.ply:13: face 0 has a list longer than the rest of the file can hold");
    const std::string huge = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n";
    CHECK(ply(huge + std::string(120, '\0'), 2'000'000'000).error ==
          "square.ply:3: the element declared here has more entries than the rest of the file can hold");
    CHECK(ply("ply\nformat ascii 1.0\nelement vertex 99999999999999999999\nend_header\n").error ==
          "square.ply:3: expected \"element NAME COUNT\" with a whole COUNT of at least 0");
    CHECK(ply("ply\nformat ascii 1.0\nelement vertex -4\nend_header\n").error ==
          "square.ply:3: expected \"element NAME COUNT\" with a whole COUNT of at least 0");
}

TEST_CASE("PLY: header mistakes name their line and what was expected") {
    const auto bad = [](const std::string& lines) { return ply("ply\nformat ascii 1.0\n" + lines + "end_header\n").error; };
    CHECK(bad("element vertex 1\nproperty float x\nproperty float y\nproperty bigfloat z\n") ==
          "square.ply:6: expected \"property TYPE NAME\" with a PLY type (char, uchar, short, ushort, int, uint, float, double)");
    CHECK(bad("property float x\n") == "square.ply:3: a property before any element");
    CHECK(bad("element vertex 1\nproperty float x\nproperty float y\n") ==
          "square.ply:3: the vertex element needs the properties x, y and z");
    CHECK(bad("elephant vertex 1\n") == "square.ply:3: expected a header line: format, element, property, comment or end_header");
    CHECK(bad("element face 1\nproperty list float int vertex_indices\n") == "square.ply:4: a list's count must be of an integer type");
    CHECK(bad("element vertex 0\nproperty float x\nproperty float y\nproperty float z\nproperty ushort red\n"
              "property ushort green\nproperty ushort blue\n") ==
          "square.ply:3: vertex colours must be uchar (0 to 255) or float (0 to 1)");
    CHECK(ply("ply\nformat binary_middle_endian 1.0\nend_header\n").error ==
          "square.ply:2: expected the format ascii, binary_little_endian or binary_big_endian");
    CHECK(ply("ply\nelement vertex 0\nend_header\n").error == "square.ply:3: the header has no format line before end_header");
}

TEST_CASE("PLY: the triangle budget is checked at each face") {
    CHECK(ply(squarePly(Encoding::Little), 2).mesh);
    // Three vertices and the same triangle twice: the second face exceeds a budget of one.
    const std::string twice = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                              "3 0 1 2\n3 0 1 2\n";
    CHECK(ply(twice, 2).mesh);
    CHECK(ply(twice, 1).error == "square.ply:14: the file has more than 1 triangles, the most this mesh may have");
    // More vertices than three per allowed triangle: refused at the header.
    CHECK(ply(squarePly(Encoding::Big), 1).error ==
          "square.ply:4: the file has more than 3 vertices, three for each triangle this mesh may have");
    // One polygon of many corners is many triangles.
    Bytes b;
    b.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uint uint vertex_indices\nend_header\n");
    b.vec3(0, 0, 0).vec3(1, 0, 0).vec3(0, 1, 0).u32(1002);
    for (int k = 0; k < 1002; ++k) b.u32(std::uint32_t(k % 3));
    CHECK(ply(b.str(), 1000).mesh);
    CHECK(ply(b.str(), 999).error == "square.ply: the file has more than 999 triangles, the most this mesh may have");
}
