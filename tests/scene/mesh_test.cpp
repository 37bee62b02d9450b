// Built-in meshes: sizes, counts, unit normals, and outward winding.
#include "scene_test_support.hpp"
#include "versor/scene/mesh.hpp"

using namespace versor::scene;

TEST_CASE("every built-in mesh has unit normals and triangles wound counter-clockwise from outside") {
    for (const std::string& name : builtinMeshNames()) {
        CAPTURE(name);
        const Mesh m = makeBuiltinMesh(name);
        REQUIRE(m.triangleCount() > 0);
        CHECK(m.indices.size() % 3 == 0);
        int agreeing = 0;
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
            const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
            if (glm::dot(face, a.normal + b.normal + c.normal) > 0) ++agreeing;
        }
        CHECK(agreeing == int(m.triangleCount()));
        for (const Vertex& v : m.vertices) CHECK(glm::length(v.normal) == doctest::Approx(1.0).epsilon(1e-5));
    }
}

TEST_CASE("convex built-ins face away from their centre") {
    for (const std::string name : {"cube", "sphere", "icosphere", "cylinder", "cone"}) {
        CAPTURE(name);
        const Mesh m = makeBuiltinMesh(name);
        const glm::vec3 centre(m.bounds.center());
        for (std::size_t t = 0; t < m.indices.size(); t += 3) {
            const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]], &c = m.vertices[m.indices[t + 2]];
            const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
            CHECK(glm::dot(face, (a.position + b.position + c.position) / 3.0f - centre) > 0);
        }
    }
}

TEST_CASE("built-in sizes: the cube spans -1..1 so (1,1,1) is a corner, and the arrow points along +X") {
    const Mesh cube = makeBuiltinMesh("cube");
    CHECK(cube.bounds.min == glm::dvec3(-1));
    CHECK(cube.bounds.max == glm::dvec3(1));
    CHECK(cube.triangleCount() == 12);
    const Mesh arrow = makeBuiltinMesh("arrow");
    CHECK(arrow.bounds.min.x == doctest::Approx(0));
    CHECK(arrow.bounds.max.x == doctest::Approx(1));
    CHECK(arrow.bounds.max.y < 0.2);
    const Mesh axes = makeBuiltinMesh("axes");
    CHECK(axes.hasVertexColors);
    CHECK(axes.bounds.max.x == doctest::Approx(1));
    CHECK(axes.bounds.max.y == doctest::Approx(1));
    CHECK(axes.bounds.max.z == doctest::Approx(1));
    const Mesh plane = makeBuiltinMesh("plane");
    CHECK(plane.vertices[0].normal == glm::vec3(0, 1, 0));
}

TEST_CASE("icosphere subdivision levels give 20·4^n triangles on the unit sphere") {
    for (int level = 0; level <= 6; ++level) {
        BuiltinParameters p;
        p.subdivisions = level;
        const Mesh m = makeBuiltinMesh("icosphere", p);
        CHECK(m.triangleCount() == std::size_t(20) << (2 * level));
        for (const Vertex& v : m.vertices) CHECK(glm::length(v.position) == doctest::Approx(1.0).epsilon(1e-6));
    }
}
