// Unit quaternions as rotations (essay §3). Tolerance 1e-12 unless stated:
// unit inputs, a few dozen operations, double rounding ~1e-15.
#include "quat_test_support.hpp"

using namespace versor;
using namespace versor::literals;
using V = Vector3<double>;

namespace {
// Rotations that break careless code: identity, half turns about each axis
// and a diagonal, w near 0, tiny angles, and a non-normalized axis.
struct EdgeRotation {
    const char* name;
    Quatd q;
};
std::vector<EdgeRotation> edgeRotations() {
    return {{"identity", Quatd()},
            {"pi about x", Quatd::fromWxyz(0, 1, 0, 0)},
            {"pi about y", Quatd::fromWxyz(0, 0, 1, 0)},
            {"pi about z", Quatd::fromWxyz(0, 0, 0, 1)},
            {"pi about diagonal", fromAxisAngle<double>({1, 1, 1}, 180.0_deg)},
            {"w near 0", *normalized(Quatd::fromWxyz(1e-9, 0.6, 0, 0.8))},
            {"w near 0, negative", *normalized(Quatd::fromWxyz(-1e-9, 0, 0.8, -0.6))},
            {"tiny angle", fromAxisAngle<double>({0.3, -0.4, 0.5}, Radians<double>(1e-9))},
            {"tiny angle negative", fromAxisAngle<double>({0, 0, 1}, Radians<double>(-1e-12))},
            {"minus identity", -Quatd()},
            {"essay example", Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5)}};
}
}  // namespace

TEST_CASE("axis-angle: the half-angle form of essay eq. 53, right-handed") {
    const Quatd q = fromAxisAngle<double>({0, 0, 1}, 90.0_deg);
    CHECK(test::close(q, Quatd::fromWxyz(std::sqrt(0.5), 0, 0, std::sqrt(0.5)), 1e-15));
    // +90° about +Z takes +X to +Y (counter-clockwise seen from +Z).
    CHECK(test::close(rotate(q, V(1, 0, 0)), V(0, 1, 0), 1e-15));
    CHECK(test::close(rotate(fromAxisAngle<double>({1, 0, 0}, 90.0_deg), V(0, 1, 0)), V(0, 0, 1), 1e-15));
    CHECK(test::close(rotate(fromAxisAngle<double>({0, 1, 0}, 90.0_deg), V(0, 0, 1)), V(1, 0, 0), 1e-15));
    // The axis is normalized; degrees and radians agree.
    CHECK(test::close(fromAxisAngle<double>({0, 0, 7}, 90.0_deg), q, 1e-15));
    CHECK(test::close(fromAxisAngle<double>({0, 0, 1}, Radians<double>(std::numbers::pi / 2)), q, 1e-15));
    // A whole turn is -1 (the same rotation); two turns are +1.
    CHECK(test::close(fromAxisAngle<double>({0, 1, 0}, 360.0_deg), -Quatd(), 1e-15));
    CHECK(test::close(fromAxisAngle<double>({0, 1, 0}, 720.0_deg), Quatd(), 1e-15));
    CHECK_THROWS_WITH_AS(fromAxisAngle<double>({0, 0, 0}, 1.0_deg),
                         doctest::Contains("fromAxisAngle(): direction (0, 0, 0) is zero"), ContractViolation);
}

TEST_CASE("toAxisAngle returns the angle from 0 to pi and the same answer for q and -q") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd q = test::randomRotation();
        const AxisAngle<double> aa = toAxisAngle(q);
        CHECK(aa.angle.value >= 0);
        CHECK(aa.angle.value <= std::numbers::pi);
        CHECK(glm::length(aa.axis) == doctest::Approx(1.0).epsilon(1e-14));
        CHECK(test::sameRotation(fromAxisAngle(aa.axis, aa.angle), q, 1e-12));
        const AxisAngle<double> neg = toAxisAngle(-q);
        CHECK(test::close(neg.axis, aa.axis, 1e-15));
        CHECK(neg.angle.value == aa.angle.value);
    }
    CHECK(toAxisAngle(Quatd()).angle.value == 0);
    const AxisAngle<double> tiny = toAxisAngle(fromAxisAngle<double>({0, 0, 1}, Radians<double>(1e-10)));
    CHECK(tiny.angle.value == doctest::Approx(1e-10).epsilon(1e-12));
}

TEST_CASE("rotate == q r q-bar (eq. 56) == matrix, for random and edge rotations") {
    std::vector<Quatd> rotations;
    for (const auto& e : edgeRotations()) rotations.push_back(e.q);
    for (int n = 0; n < 3000; ++n) rotations.push_back(test::randomRotation());
    for (const Quatd& q : rotations) {
        const V v = test::randomVector();
        const V fast = rotate(q, v);
        CHECK(test::close(fast, sandwich(q, v), 1e-12));
        CHECK(test::close(fast, toMatrix3(q) * v, 1e-12));
        CHECK(test::close(fast, V(toMatrix4(q) * glm::dvec4(v, 1.0)), 1e-12));
        CHECK(test::close(rotate(-q, v), fast, 1e-12));  // q and -q rotate alike
        CHECK(glm::length(fast) == doctest::Approx(glm::length(v)).epsilon(1e-13));
    }
}

TEST_CASE("composition: rotate(p q, v) == rotate(p, rotate(q, v))") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd p = test::randomRotation(), q = test::randomRotation();
        const V v = test::randomVector();
        CHECK(test::close(rotate(p * q, v), rotate(p, rotate(q, v)), 1e-12));
    }
}

TEST_CASE("matrix round trip at every trace sign, and renormalization") {
    std::vector<Quatd> rotations;
    for (const auto& e : edgeRotations()) rotations.push_back(e.q);
    for (int n = 0; n < 3000; ++n) rotations.push_back(test::randomRotation());
    int negativeTrace = 0;
    for (const Quatd& q : rotations) {
        const auto m = toMatrix3(q);
        if (m[0][0] + m[1][1] + m[2][2] < 0) ++negativeTrace;
        const Quatd back = fromMatrix(m);
        CAPTURE(q);
        CHECK(isUnit(back));
        CHECK(test::sameRotation(back, q, 1e-12));
        CHECK(test::maxDifference(toMatrix3(back), m) <= 1e-12);
        const glm::dmat3 m4part(toMatrix4(q));
        CHECK(test::maxDifference(m4part, m) == 0.0);
    }
    CHECK(negativeTrace > 100);  // the hard half of the cases was exercised
    // A matrix drifted from orthonormal still gives a unit quaternion near the right one.
    const Quatd q = test::randomRotation();
    glm::dmat3 drifted = toMatrix3(q) * 1.001;
    drifted[0][1] += 1e-4;
    const Quatd near = fromMatrix(drifted);
    CHECK(isUnit(near));
    CHECK(angularDistance(near, q).value < 1e-3);
}

TEST_CASE("fromTwoVectors: the shortest rotation, including opposite and nearly opposite vectors") {
    for (int n = 0; n < 2000; ++n) {
        const V a = test::randomVector(), b = test::randomVector();
        const Quatd q = fromTwoVectors(a, b);
        CHECK(isUnit(q));
        CHECK(test::close(rotate(q, glm::normalize(a)), glm::normalize(b), 1e-12));
        // Shortest: the angle of q is the angle between the vectors.
        CHECK(toAxisAngle(q).angle.value == doctest::Approx(std::acos(glm::dot(glm::normalize(a), glm::normalize(b)))).epsilon(1e-7));
    }
    for (const V a : {V(1, 0, 0), V(0, 1, 0), V(0, 0, -3), V(1, 2, 3)}) {
        const Quatd q = fromTwoVectors(a, -a);
        CAPTURE(a);
        CHECK(isUnit(q));
        CHECK(test::close(rotate(q, glm::normalize(a)), -glm::normalize(a), 1e-12));
        CHECK(toAxisAngle(q).angle.value == doctest::Approx(std::numbers::pi));
        const V nearlyOpposite = -a + V(0, 1e-9, 1e-9);
        CHECK(test::close(rotate(fromTwoVectors(a, nearlyOpposite), glm::normalize(a)), glm::normalize(nearlyOpposite), 1e-8));
    }
    CHECK(fromTwoVectors(V(1, 2, 3), V(2, 4, 6)) == Quatd());
    CHECK_THROWS_AS(fromTwoVectors(V(0, 0, 0), V(1, 0, 0)), ContractViolation);
}

TEST_CASE("lookAt: -Z goes along the direction and +Y towards up, with a fallback for parallel up") {
    for (int n = 0; n < 1000; ++n) {
        const V dir = test::randomVector(), up = test::randomVector();
        const Quatd q = lookAt(dir, up);
        CHECK(isUnit(q));
        CHECK(test::close(rotate(q, V(0, 0, -1)), glm::normalize(dir), 1e-12));
        const V localUp = rotate(q, V(0, 1, 0));
        CHECK(std::abs(glm::dot(localUp, glm::normalize(dir))) < 1e-12);
        // +Y lies in the plane of dir and up, on up's side.
        CHECK(glm::dot(localUp, up - glm::dot(up, glm::normalize(dir)) * glm::normalize(dir)) > 0);
    }
    CHECK(test::close(lookAt(V(0, 0, -1), V(0, 1, 0)), Quatd(), 1e-15));
    for (const V dir : {V(0, 1, 0), V(0, -1, 0), V(0, -5, 0)}) {
        const Quatd q = lookAt(dir, V(0, 1, 0));
        CHECK(isUnit(q));
        CHECK(test::close(rotate(q, V(0, 0, -1)), glm::normalize(dir), 1e-12));
        CHECK(std::isfinite(q.w()));
    }
}

TEST_CASE("angularDistance is the angle between orientations, 0 to pi, exact for tiny angles") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd a = test::randomRotation(), b = test::randomRotation();
        const double d = angularDistance(a, b).value;
        CHECK(d >= 0);
        CHECK(d <= std::numbers::pi + 1e-15);
        CHECK(d == doctest::Approx(toAxisAngle(conjugate(a) * b).angle.value).epsilon(1e-10));
        CHECK(angularDistance(a, -b).value == doctest::Approx(d).epsilon(1e-14));
    }
    const Quatd a = test::randomRotation();
    CHECK(angularDistance(a, a * fromAxisAngle<double>({0, 1, 0}, Radians<double>(1e-9))).value ==
          doctest::Approx(1e-9).epsilon(1e-6));
    CHECK(angularDistance(a, a).value == 0);
}

TEST_CASE("swing-twist: swing * twist == q, twist about the axis, swing perpendicular to it") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd q = test::randomRotation();
        const V axis = glm::normalize(test::randomVector());
        const SwingTwist<double> st = swingTwist(q, axis);
        CHECK(test::close(st.swing * st.twist, q, 1e-12));
        CHECK(glm::length(glm::cross(st.twist.vector(), axis)) < 1e-12);
        CHECK(std::abs(glm::dot(st.swing.vector(), axis)) < 1e-12);
        CHECK(isUnit(st.swing));
        CHECK(isUnit(st.twist));
    }
    // A half turn that flips the axis has no twist.
    const Quatd flip = fromAxisAngle<double>({1, 0, 0}, 180.0_deg);
    const SwingTwist<double> st = swingTwist(flip, V(0, 0, 1));
    CHECK(st.twist == Quatd());
    CHECK(st.swing == flip);
    // A pure twist is all twist.
    const Quatd pureTwist = fromAxisAngle<double>({0, 0, 1}, 70.0_deg);
    CHECK(test::close(swingTwist(pureTwist, V(0, 0, 2)).twist, pureTwist, 1e-15));
}

TEST_CASE("edge rotations survive every conversion") {
    for (const auto& edge : edgeRotations()) {
        const std::string edgeName = edge.name;
        CAPTURE(edgeName);
        CHECK(isUnit(edge.q));
        CHECK(test::sameRotation(fromMatrix(toMatrix3(edge.q)), edge.q, 1e-12));
        const AxisAngle<double> aa = toAxisAngle(edge.q);
        CHECK(test::sameRotation(fromAxisAngle(aa.axis, aa.angle), edge.q, 1e-12));
        for (EulerOrder order : kAllEulerOrders)
            for (EulerConvention c : {EulerConvention::Intrinsic, EulerConvention::Extrinsic}) {
                CAPTURE(order);
                CAPTURE(c);
                CHECK(test::sameRotation(fromEuler(toEuler(edge.q, order, c), order, c), edge.q, 1e-12));
            }
    }
}
