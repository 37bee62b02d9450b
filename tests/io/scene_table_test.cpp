// A scene built as a TOML table (Python's Scene.build) loads by the scene
// file's rules, with its messages; a mesh given as arrays is checked as a
// mesh file's is.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "versor/io/mesh_formats.hpp"
#include "versor/io/scene_table.hpp"

using namespace versor;

namespace {
const std::vector<double> kTetra{1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1};
const std::vector<std::int64_t> kTetraTriangles{0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2};
}  // namespace

TEST_CASE("a table built in code gets the messages of the same scene written as text") {
    const std::string text = "[[object]]\nname = \"a\"\nkeys = [{ time = 0.0, axis = [0, 1, 0], angle = \"ninety\" }]\n";
    const auto fromText = io::loadSceneText(text, "a.toml", ".");
    REQUIRE(fromText.diagnostics.hasErrors());
    // The same table made in code, as the Python module makes it: its values have no source.
    const toml::table built{{"object", toml::array{toml::table{
                                           {"name", "a"},
                                           {"keys", toml::array{toml::table{{"time", 0.0}, {"axis", toml::array{0, 1, 0}}, {"angle", "ninety"}}}},
                                       }}}};
    const auto fromTable = io::loadSceneTable(built, "a", ".", {}, {});
    REQUIRE(fromTable.diagnostics.hasErrors());
    REQUIRE(fromTable.diagnostics.all().size() == fromText.diagnostics.all().size());
    for (std::size_t i = 0; i < fromText.diagnostics.all().size(); ++i) {
        const base::Diagnostic &a = fromText.diagnostics.all()[i], &b = fromTable.diagnostics.all()[i];
        CHECK(b.path == a.path);
        CHECK(b.message == a.message);
        CHECK(b.where.file == "a");
        CHECK(b.where.line == 0);  // a built table has no lines
    }
}

TEST_CASE("a built scene's source is its table as TOML, so a render's stamp changes with it") {
    const auto table = toml::parse("[[object]]\nname = \"a\"\nmesh = \"cube\"\n");
    const auto loaded = io::loadSceneTable(table, "a", ".", {}, {});
    REQUIRE(loaded.scene);
    CHECK(loaded.scene->name == "a");
    CHECK(toml::parse(loaded.scene->source) == table);
}

TEST_CASE("a mesh as arrays is drawn flat and named by the mesh key") {
    const auto table = toml::parse("[[object]]\nname = \"t\"\nmesh = \"arrays\"\n");
    const auto loaded = io::loadSceneTable(table, "s", ".", {}, {{"arrays", {kTetra, kTetraTriangles}}});
    REQUIRE(loaded.scene);
    const scene::Mesh& mesh = *loaded.scene->objects[0].mesh;
    CHECK(mesh.triangleCount() == 4);
    CHECK(mesh.vertices.size() == 12);  // each triangle its own three, with its face's normal
    CHECK(mesh.bounds.min == glm::dvec3(-1));
    CHECK(mesh.bounds.max == glm::dvec3(1));
    // Triangle 0 is (1,1,1), (1,-1,-1), (-1,1,-1): its normal is (1,1,-1)/sqrt(3) by the cross product.
    const double third = 1 / std::sqrt(3.0);
    CHECK(mesh.vertices[0].normal.x == doctest::Approx(third));
    CHECK(mesh.vertices[0].normal.y == doctest::Approx(third));
    CHECK(mesh.vertices[0].normal.z == doctest::Approx(-third));
}

TEST_CASE("arrays that are not a mesh are refused with the mesh files' words") {
    std::string error;
    const auto badIndex = [&](std::vector<std::int64_t> triangles) {
        error.clear();
        CHECK_FALSE(io::meshFromArrays(kTetra, triangles, "the arrays", 100, error));
        return error;
    };
    CHECK(badIndex({0, 1, 4}) == "the arrays: triangle 0 uses a vertex past the 4 vertices");
    CHECK(badIndex({0, 1, 2, 0, -1, 2}) == "the arrays: triangle 1 uses the vertex -1; vertices count from 0");
    CHECK(badIndex({0, 1, std::numeric_limits<std::int64_t>::max()}) == "the arrays: triangle 0 uses a vertex past the 4 vertices");
    CHECK(badIndex({}) == "the arrays: the file has no triangles");
    std::vector<double> far = kTetra;
    far[7] = 1e300;  // no float holds it
    CHECK_FALSE(io::meshFromArrays(far, kTetraTriangles, "the arrays", 100, error));
    CHECK(error == "the arrays: vertex 2 is not finite");
    far[7] = std::nan("");
    CHECK_FALSE(io::meshFromArrays(far, kTetraTriangles, "the arrays", 100, error));
    CHECK(error == "the arrays: vertex 2 is not finite");
    // The budget is checked before memory is taken: a thousand triangles where one is allowed.
    CHECK_FALSE(io::meshFromArrays(kTetra, std::vector<std::int64_t>(3000, 0), "the arrays", 1, error));
    CHECK(error == "the arrays: the file has more than 1 triangles, the most this mesh may have");
}
