// The name tables of the scene model's enums (scene/names.hpp): complete,
// one name per value, parsed back to their value, and the words scene files
// and glTF 2.0 write.
#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include "versor/scene/names.hpp"

using namespace versor;
using namespace versor::scene;

namespace {
// Every value of an enum whose enumerators run from 0 to count - 1 has a
// name, each name once, and each parses back to its value.
template <class Enum, std::size_t N>
void checkTable(const base::NameTable<Enum, N>& table, int count) {
    REQUIRE(int(N) == count);
    std::set<std::string_view> names;
    for (int i = 0; i < count; ++i) {
        const Enum value = Enum(i);
        const std::string_view name = base::nameIn(table, value);
        CAPTURE(i);
        CHECK_FALSE(name.empty());
        CHECK(names.insert(name).second);
        CHECK(base::parseIn(table, name) == value);
    }
}
}  // namespace

TEST_CASE("every name table names each of its enum's values once and parses its names back") {
    checkTable(kInterpolations, 3);
    checkTable(kCurveInterpolations, 3);
    checkTable(kLoopModes, 4);
    checkTable(kProjections, 2);
    checkTable(kLightTypes, 2);
    checkTable(kShadings, 2);
    checkTable(kDataFrames, 5);
    checkTable(kBodyAxes, 2);
    checkTable(kCameraFollows, 2);
}

TEST_CASE("the names are the words of the scene format and of glTF 2.0") {
    // docs/scene-format.md
    CHECK(base::namesIn(kInterpolations) == std::vector<std::string>{"step", "linear", "cubic"});
    CHECK(base::namesIn(kLoopModes) == std::vector<std::string>{"hold", "repeat", "pingpong", "continue"});
    CHECK(base::namesIn(kLightTypes) == std::vector<std::string>{"directional", "ambient"});
    CHECK(base::namesIn(kShadings) == std::vector<std::string>{"smooth", "flat"});
    // glTF 2.0, 5.4 camera.type and 5.6 animation.sampler.interpolation
    CHECK(base::namesIn(kProjections) == std::vector<std::string>{"perspective", "orthographic"});
    CHECK(base::namesIn(kCurveInterpolations) == std::vector<std::string>{"STEP", "LINEAR", "CUBICSPLINE"});
    CHECK(descriptionOf(CurveInterpolation::CubicSpline) == "cubic spline");
    CHECK(descriptionOf(CurveInterpolation::Linear) == "linear");
}

TEST_CASE("a name is parsed only as written: another case, a space or a near miss is nothing") {
    CHECK(parseInterpolation("linear") == Interpolation::Linear);
    CHECK_FALSE(parseInterpolation("Linear"));
    CHECK_FALSE(parseInterpolation("linear "));
    CHECK_FALSE(parseInterpolation(""));
    CHECK_FALSE(parseLoopMode("ping-pong"));
    CHECK_FALSE(parseCurveInterpolation("linear"));
    CHECK_FALSE(parseProjection("ortho"));
}

TEST_CASE("a table's list for messages joins its names with commas and a final or") {
    CHECK(base::listIn(kLoopModes) == "hold, repeat, pingpong or continue");
    CHECK(base::listIn(kProjections, "\"") == "\"perspective\" or \"orthographic\"");
    CHECK(base::listIn(kCurveInterpolations, "\"") == "\"STEP\", \"LINEAR\" or \"CUBICSPLINE\"");
}
