// Every [[light]] a scene declares lights the picture; past the limit, the
// scene is refused rather than drawn with some lights missing.
#include <string>

#include "render_test_support.hpp"
#include "text_checks.hpp"

using namespace versor::test;

namespace {
std::string cubeLitBy(int darkLights, const std::string& lastLight) {
    std::string text = std::string(kOrthographicFront) + "[[object]]\nname = \"c\"\nmesh = \"cube\"\ncolor = [0.9, 0.9, 0.9]\n";
    for (int i = 0; i < darkLights; ++i) text += "[[light]]\ndirection = [0, 0, -1]\nintensity = 0\n";
    return text + "[[light]]\n" + lastLight;
}
}  // namespace

TEST_CASE("the last of many lights still lights the object") {
    for (int dark : {0, 8, 20, 63}) {
        CAPTURE(dark);
        // Only the last light shines, straight at the cube's front face.
        const auto lit = pixel(renderText(cubeLitBy(dark, "direction = [0, 0, -1]\nintensity = 1\n")), 32, 32);
        const auto unlit = pixel(renderText(cubeLitBy(dark, "direction = [0, 0, -1]\nintensity = 0\n")), 32, 32);
        CHECK(unlit == Rgba{0, 0, 0, 255});
        CHECK(lit.r > 200);
        CHECK(lit.g > 200);
        CHECK(lit.b > 200);
    }
}

TEST_CASE("more lights than the limit is an error naming the limit" * doctest::test_suite("without-gl")) {
    const auto r = versor::io::loadSceneText(cubeLitBy(64, "direction = [0, 0, -1]\n"), "test.toml", ".");
    CHECK_FALSE(r.scene);
    REQUIRE(r.diagnostics.errorCount() == 1);
    const std::string message = versor::base::format(r.diagnostics.all()[0]);
    CHECK(message.find("test.toml:") == 0);
    CHECK_CONTAINS(message, "light: at most 64 lights in a scene, found 65");
}
