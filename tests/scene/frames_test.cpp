// Frame conventions (scene/frames.hpp): W and B are rotations built from the
// axis names, and applyFrame makes localTransform draw W · R · B · R(orient)
// at W · p (docs/conventions.md, "Frames of data"). tests/frames/frames_test.py
// checks the same against numpy through `versor sample`.
#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/frames.hpp"
#include "versor/scene/names.hpp"

using namespace versor;
using namespace versor::scene;

namespace {
const Vec3 kEast{1, 0, 0}, kUp{0, 1, 0}, kNorth{0, 0, -1};

void checkClose(const glm::dmat4& a, const glm::dmat4& b) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            CAPTURE(c);
            CAPTURE(r);
            CHECK(a[c][r] == doctest::Approx(b[c][r]).epsilon(1e-12));
        }
}
}  // namespace

TEST_CASE("each frame's W takes the data's named axes to versor's east, up and north") {
    // The data's x, y, z as written in the name, in versor's world.
    const struct {
        DataFrame frame;
        Vec3 x, y, z;
    } cases[] = {
        {DataFrame::Ned, kNorth, kEast, -kUp}, {DataFrame::Enu, kEast, kNorth, kUp}, {DataFrame::Nwu, kNorth, -kEast, kUp},
        {DataFrame::YUp, kEast, kUp, -kNorth}, {DataFrame::ZUp, kEast, kNorth, kUp},
    };
    for (const auto& c : cases) {
        CAPTURE(nameOf(c.frame));
        const glm::dmat3 w = worldFromFrame(c.frame);
        CHECK(w * Vec3(1, 0, 0) == c.x);
        CHECK(w * Vec3(0, 1, 0) == c.y);
        CHECK(w * Vec3(0, 0, 1) == c.z);
        CHECK(glm::determinant(w) == 1.0);
    }
}

TEST_CASE("each body's B takes versor's model forward, up and right to the body's named axes") {
    const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    // FRD: forward x, right y, down z; FLU: forward x, left y, up z.
    CHECK(bodyFromModel(BodyAxes::Frd) * x == x);
    CHECK(bodyFromModel(BodyAxes::Frd) * y == -z);
    CHECK(bodyFromModel(BodyAxes::Frd) * z == y);
    CHECK(bodyFromModel(BodyAxes::Flu) * x == x);
    CHECK(bodyFromModel(BodyAxes::Flu) * y == z);
    CHECK(bodyFromModel(BodyAxes::Flu) * z == -y);
    CHECK(bodyFromModel(std::nullopt) == glm::dmat3(1.0));
    CHECK(glm::determinant(bodyFromModel(BodyAxes::Frd)) == 1.0);
    CHECK(glm::determinant(bodyFromModel(BodyAxes::Flu)) == 1.0);
}

TEST_CASE("a converted object is drawn with W R B orient at W p, its pivot where W B puts it") {
    Object o;
    o.position = {1, 2, 3};
    o.pivot = {0.1, -0.2, 0.3};
    o.scale = {1, 2, 0.5};
    o.orient = fromAxisAngle(Vec3(0, 0, 1), Radians<double>(0.5));
    o.track.spin = Spin{glm::normalize(Vec3(1, 2, 3)), 0.7};
    const double t = 1.3;
    const Quatd r = evaluateRotation(o.track, t);
    const glm::dmat3 w = worldFromFrame(DataFrame::Ned), b = bodyFromModel(BodyAxes::Frd);
    // The definition, term by term: the mesh point x goes to
    // W p + W B pivot + W R B O S (x − pivot).
    glm::dmat4 want(glm::dmat3(w * toMatrix3(r) * b * toMatrix3(o.orient)) * glm::dmat3(glm::scale(glm::dmat4(1.0), o.scale)));
    want[3] = glm::dvec4(w * o.position + w * b * o.pivot - glm::dmat3(want) * o.pivot, 1.0);
    applyFrame(o, w, b);
    checkClose(localTransform(o, evaluateRotation(o.track, t), t), want);
}
