// The triangle budget is checked before a built-in mesh is generated, and
// built-ins are cached by the parameters that shape them.
#include <doctest/doctest.h>

#include <string>

#include "scene_test_support.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/scene/mesh.hpp"
#include "text_checks.hpp"

using namespace versor;

TEST_CASE("builtinTriangleCount is what makeBuiltinMesh makes, for every shape and several parameters") {
    for (const std::string& name : scene::builtinMeshNames())
        for (const scene::BuiltinParameters p :
             {scene::BuiltinParameters{}, scene::BuiltinParameters{0, 3, 2, 0.2}, scene::BuiltinParameters{2, 17, 5, 0.5},
              scene::BuiltinParameters{4, 64, 33, 0.9}}) {
            CAPTURE(name);
            CAPTURE(p.segments);
            CHECK(scene::builtinTriangleCount(name, p) == scene::makeBuiltinMesh(name, p).triangleCount());
            // Only what shapes the mesh is kept: the same mesh either way.
            const scene::BuiltinParameters relevant = scene::relevantParameters(name, p);
            CHECK(scene::makeBuiltinMesh(name, relevant).triangleCount() == scene::makeBuiltinMesh(name, p).triangleCount());
        }
    CHECK(scene::relevantParameters("cube", {5, 99, 7, 0.5}).segments == scene::BuiltinParameters{}.segments);
    CHECK(scene::relevantParameters("icosphere", {5, 99, 7, 0.5}).subdivisions == 5);
}

TEST_CASE("two tori whose minor radii differ in the seventh decimal get meshes of their own") {
    // 0.25 and 0.2500001 are different floats (the torus is made in float),
    // and the same "0.250000" to six decimals.
    REQUIRE(float(0.25) != float(0.2500001));
    const auto r = io::loadSceneText("[[object]]\nname = \"a\"\nmesh = { shape = \"torus\", minor_radius = 0.25 }\n"
                                     "[[object]]\nname = \"b\"\nmesh = { shape = \"torus\", minor_radius = 0.2500001 }\n",
                                     "test.toml", ".");
    REQUIRE(r.scene);
    REQUIRE(r.scene->objects.size() == 2);
    CHECK(r.scene->objects[0].mesh != r.scene->objects[1].mesh);
}

TEST_CASE("a scene over the triangle budget is refused before its meshes are generated") {
    // Thirty level-8 icospheres (1.3 million triangles each, with different
    // irrelevant parameters) once took 1.2 GB before the budget was checked.
    std::string text;
    for (int i = 0; i < 30; ++i)
        text += "[[object]]\nname = \"s" + std::to_string(i) + "\"\nmesh = { shape = \"icosphere\", subdivisions = 8, segments = " +
                std::to_string(3 + i) + " }\n";
    const auto r = io::loadSceneText(text, "test.toml", ".");
    CHECK_FALSE(r.scene);
    REQUIRE(r.diagnostics.errorCount() == 1);
    const std::string message = base::format(r.diagnostics.all()[0]);
    // 15 spheres fit in 20 million triangles; the 16th is where it is refused.
    CHECK(message.find("test.toml:48:8: error: object[15].mesh: the scene has more than 20000000 triangles") == 0);
    // One sphere far past the budget is refused without being generated.
    const auto huge = io::loadSceneText("[[object]]\nname = \"s\"\nmesh = { shape = \"sphere\", segments = 4096, rings = 4096 }\n",
                                           "test.toml", ".");
    CHECK_FALSE(huge.scene);
    CHECK_CONTAINS(test::messages(huge),
                   "the scene has more than 20000000 triangles (33546240 with this object's 33546240)");
}
