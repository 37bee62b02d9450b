// Cross-checks against GLM's double quaternions, to 1e-12.
#include <glm/gtc/quaternion.hpp>

#include "quat_test_support.hpp"
#include "versor/quat/glm.hpp"

using namespace versor;

TEST_CASE("product agrees with glm::dquat") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd a = test::randomQuaternion(), b = test::randomQuaternion();
        CHECK(test::close(fromGlm(toGlm(a) * toGlm(b)), a * b, 1e-12));
    }
}

TEST_CASE("rotation matrix agrees with glm::mat3_cast") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd q = test::randomRotation();
        CHECK(test::maxDifference(toMatrix3(q), glm::mat3_cast(toGlm(q))) <= 1e-12);
        CHECK(test::maxDifference(toMatrix4(q), glm::mat4_cast(toGlm(q))) <= 1e-12);
    }
}

TEST_CASE("slerp agrees with glm::slerp on the shortest path") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd a = test::randomRotation(), b = test::randomRotation();
        const double t = test::uniform(0, 1);
        const Quatd ours = slerp(a, b, t);
        const Quatd theirs = fromGlm(glm::slerp(toGlm(a), toGlm(b), t));
        CHECK(test::close(ours, theirs, 1e-12));
    }
}

TEST_CASE("fromAxisAngle agrees with glm::angleAxis") {
    for (int n = 0; n < 2000; ++n) {
        const Vector3<double> axis = glm::normalize(test::randomVector());
        const double angle = test::uniform(-10, 10);
        CHECK(test::close(fromAxisAngle(axis, Radians<double>(angle)), fromGlm(glm::angleAxis(angle, axis)), 1e-12));
    }
}

TEST_CASE("rotating a vector agrees with glm's quaternion-vector product") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd q = test::randomRotation();
        const Vector3<double> v = test::randomVector();
        CHECK(test::close(rotate(q, v), toGlm(q) * v, 1e-12));
    }
}
