// Euler angles: 12 sequences x intrinsic/extrinsic, both directions, both gimbal poles.
#include "quat_test_support.hpp"

using namespace versor;
using namespace versor::literals;
using V = Vector3<double>;

namespace {
const std::array<EulerConvention, 2> kConventions = {EulerConvention::Intrinsic, EulerConvention::Extrinsic};

Quatd aboutAxis(int axis, double angle) {
    V a(0);
    a[axis] = 1;
    return fromAxisAngle(a, Radians<double>(angle));
}

/// Random angles inside the canonical ranges toEuler returns, away from the poles.
EulerAngles<double> randomCanonicalAngles(EulerOrder order) {
    const double pi = std::numbers::pi;
    const double middle = isProperEuler(order) ? test::uniform(0.01, pi - 0.01) : test::uniform(-pi / 2 + 0.01, pi / 2 - 0.01);
    return {Radians<double>(test::uniform(-pi, pi)), Radians<double>(middle), Radians<double>(test::uniform(-pi, pi))};
}
}  // namespace

TEST_CASE("names of sequences parse both ways, case-insensitively") {
    for (EulerOrder order : kAllEulerOrders) CHECK(parseEulerOrder(name(order)) == order);
    // Lower and mixed case mean extrinsic to scipy and intrinsic elsewhere: refused.
    CHECK_FALSE(parseEulerOrder("yxz"));
    CHECK_FALSE(parseEulerOrder("Yxz"));
    CHECK(parseEulerOrderIgnoringCase("yxz") == EulerOrder::YXZ);
    CHECK_FALSE(parseEulerOrder("XXY"));
    CHECK_FALSE(parseEulerOrder("XY"));
    CHECK(parseEulerConvention("Extrinsic") == EulerConvention::Extrinsic);
    CHECK_FALSE(parseEulerConvention("fixed"));
}

TEST_CASE("fromEuler: intrinsic ABC is qA qB qC, extrinsic ABC is qC qB qA") {
    for (EulerOrder order : kAllEulerOrders) {
        const auto ax = axes(order);
        const double a = test::uniform(-3, 3), b = test::uniform(-3, 3), c = test::uniform(-3, 3);
        const EulerAngles<double> angles{Radians<double>(a), Radians<double>(b), Radians<double>(c)};
        CAPTURE(order);
        CHECK(test::close(fromEuler(angles, order, EulerConvention::Intrinsic),
                          aboutAxis(ax[0], a) * aboutAxis(ax[1], b) * aboutAxis(ax[2], c), 1e-15));
        CHECK(test::close(fromEuler(angles, order, EulerConvention::Extrinsic),
                          aboutAxis(ax[2], c) * aboutAxis(ax[1], b) * aboutAxis(ax[0], a), 1e-15));
    }
}

TEST_CASE("extrinsic: the first rotation is about the fixed axis, applied first to the vector") {
    // Extrinsic XYZ (90°, 90°, 0): x first about fixed X, then fixed Y.
    const Quatd q = fromEuler<double>({90.0_deg, 90.0_deg, 0.0_deg}, EulerOrder::XYZ, EulerConvention::Extrinsic);
    // (0,1,0) --X90--> (0,0,1) --Y90--> (1,0,0)
    CHECK(test::close(rotate(q, V(0, 1, 0)), V(1, 0, 0), 1e-15));
    // Intrinsic XYZ (90°, 90°, 0): about X, then about the rotated Y (= fixed Z).
    const Quatd r = fromEuler<double>({90.0_deg, 90.0_deg, 0.0_deg}, EulerOrder::XYZ, EulerConvention::Intrinsic);
    // Equivalent to fixed Y first then fixed X: (0,1,0) --Y--> (0,1,0) --X--> (0,0,1)
    CHECK(test::close(rotate(r, V(0, 1, 0)), V(0, 0, 1), 1e-15));
}

TEST_CASE("extrinsic ABC equals intrinsic CBA with the angles reversed") {
    for (EulerOrder order : kAllEulerOrders) {
        const auto ax = axes(order);
        const char reversedName[4] = {"XYZ"[ax[2]], "XYZ"[ax[1]], "XYZ"[ax[0]], 0};
        const EulerOrder reversed = *parseEulerOrder(reversedName);
        const EulerAngles<double> angles = randomCanonicalAngles(order);
        CHECK(test::close(fromEuler(angles, order, EulerConvention::Extrinsic),
                          fromEuler<double>({angles.third, angles.second, angles.first}, reversed, EulerConvention::Intrinsic),
                          1e-15));
    }
}

TEST_CASE("Euler round trips for all 24 conventions, both directions") {
    for (EulerOrder order : kAllEulerOrders)
        for (EulerConvention convention : kConventions) {
            CAPTURE(order);
            CAPTURE(convention);
            for (int n = 0; n < 500; ++n) {
                // angles -> quaternion -> angles reproduces canonical angles.
                const EulerAngles<double> angles = randomCanonicalAngles(order);
                const EulerAngles<double> back = toEuler(fromEuler(angles, order, convention), order, convention);
                CHECK(back.first.value == doctest::Approx(angles.first.value).epsilon(1e-9));
                CHECK(back.second.value == doctest::Approx(angles.second.value).epsilon(1e-9));
                CHECK(back.third.value == doctest::Approx(angles.third.value).epsilon(1e-9));
                // quaternion -> angles -> quaternion reproduces the rotation.
                const Quatd q = test::randomRotation();
                CHECK(test::sameRotation(fromEuler(toEuler(q, order, convention), order, convention), q, 1e-12));
            }
        }
}

TEST_CASE("gimbal lock at both poles: the third angle is 0 and the first carries the rotation") {
    const double pi = std::numbers::pi;
    for (EulerOrder order : kAllEulerOrders)
        for (EulerConvention convention : kConventions) {
            const std::array<double, 2> poles = isProperEuler(order) ? std::array<double, 2>{0.0, pi}
                                                                     : std::array<double, 2>{pi / 2, -pi / 2};
            for (double pole : poles)
                for (int n = 0; n < 200; ++n) {
                    CAPTURE(order);
                    CAPTURE(convention);
                    CAPTURE(pole);
                    const EulerAngles<double> locked{Radians<double>(test::uniform(-pi, pi)), Radians<double>(pole),
                                                     Radians<double>(test::uniform(-pi, pi))};
                    const Quatd q = fromEuler(locked, order, convention);
                    const EulerAngles<double> back = toEuler(q, order, convention);
                    CHECK(back.third.value == 0.0);
                    CHECK(back.second.value == doctest::Approx(pole).epsilon(1e-7));
                    CHECK(std::isfinite(back.first.value));
                    CHECK(test::sameRotation(fromEuler(back, order, convention), q, 1e-7));
                }
        }
}

TEST_CASE("toEuler ranges: outer angles within plus or minus pi, middle in its half range") {
    const double pi = std::numbers::pi;
    for (EulerOrder order : kAllEulerOrders)
        for (EulerConvention convention : kConventions)
            for (int n = 0; n < 300; ++n) {
                const EulerAngles<double> e = toEuler(test::randomRotation(), order, convention);
                CHECK(e.first.value > -pi);
                CHECK(e.first.value <= pi);
                CHECK(e.third.value > -pi);
                CHECK(e.third.value <= pi);
                if (isProperEuler(order)) {
                    CHECK(e.second.value >= 0);
                    CHECK(e.second.value <= pi);
                } else {
                    CHECK(e.second.value >= -pi / 2);
                    CHECK(e.second.value <= pi / 2);
                }
            }
}

TEST_CASE("float Euler conversion round trips") {
    const Quatf q = fromEuler<float>({Radians<float>(0.3f), Radians<float>(-0.7f), Radians<float>(2.0f)}, EulerOrder::ZXZ);
    const EulerAngles<float> e = toEuler(q, EulerOrder::ZXZ);
    CHECK(test::sameRotation(fromEuler(e, EulerOrder::ZXZ), q, 1e-6f));
}
