// The essay's worked examples, exactly (with its two errata corrected).
#include "quat_test_support.hpp"

using namespace versor;
using namespace versor::literals;

TEST_CASE("essay eq. 4: the norm of 2+3i-4j+5k is 3*sqrt(6)") {
    const Quatd q = Quatd::fromWxyz(2, 3, -4, 5);
    CHECK(norm(q) == doctest::Approx(3 * std::sqrt(6.0)).epsilon(1e-15));
    CHECK(normSquared(q) == 54.0);
}

TEST_CASE("essay eq. 5 (corrected): the unit quaternion keeps the minus sign of the j term") {
    const auto u = normalized(Quatd::fromWxyz(2, 3, -4, 5));
    REQUIRE(u);
    const double n = 3 * std::sqrt(6.0);
    CHECK(u->w() == doctest::Approx(2 / n).epsilon(1e-15));
    CHECK(u->x() == doctest::Approx(3 / n).epsilon(1e-15));
    CHECK(u->y() == doctest::Approx(-4 / n).epsilon(1e-15));  // the essay prints +4/(3√6)
    CHECK(u->z() == doctest::Approx(5 / n).epsilon(1e-15));
    CHECK(norm(*u) == doctest::Approx(1.0).epsilon(1e-15));  // eq. 6
}

TEST_CASE("essay eq. 8: q times its conjugate is 1 for a unit q, in both orders") {
    for (int i = 0; i < 1000; ++i) {
        const Quatd q = test::randomRotation();
        CHECK(test::close(q * conjugate(q), Quatd(), 1e-15));
        CHECK(test::close(conjugate(q) * q, Quatd(), 1e-15));
    }
}

TEST_CASE("essay eq. 21: Hamilton's table i^2 = j^2 = k^2 = ijk = -1, ij = k, jk = i, ki = j") {
    const Quatd one, i = Quatd::fromWxyz(0, 1, 0, 0), j = Quatd::fromWxyz(0, 0, 1, 0),
                     k = Quatd::fromWxyz(0, 0, 0, 1);
    CHECK(i * i == -one);
    CHECK(j * j == -one);
    CHECK(k * k == -one);
    CHECK(i * j * k == -one);
    CHECK(i * j == k);
    CHECK(j * i == -k);
    CHECK(j * k == i);
    CHECK(k * j == -i);
    CHECK(k * i == j);
    CHECK(i * k == -j);
}

TEST_CASE("essay eq. 31: the product formula, component by component") {
    for (int n = 0; n < 1000; ++n) {
        const Quatd p = test::randomQuaternion(), q = test::randomQuaternion();
        const double a1 = p.w(), b1 = p.x(), c1 = p.y(), d1 = p.z();
        const double a2 = q.w(), b2 = q.x(), c2 = q.y(), d2 = q.z();
        const Quatd r = p * q;
        CHECK(r.w() == doctest::Approx(a1 * a2 - b1 * b2 - c1 * c2 - d1 * d2).epsilon(1e-14));
        CHECK(r.x() == doctest::Approx(a1 * b2 + a2 * b1 + c1 * d2 - c2 * d1).epsilon(1e-14));
        CHECK(r.y() == doctest::Approx(a1 * c2 - b1 * d2 + a2 * c1 + b2 * d1).epsilon(1e-14));
        CHECK(r.z() == doctest::Approx(a1 * d2 + b1 * c2 - b2 * c1 + a2 * d1).epsilon(1e-14));
    }
}

TEST_CASE("essay eqs. 33-39: the norm of a product is the product of the norms") {
    for (int n = 0; n < 1000; ++n) {
        const Quatd p = test::randomQuaternion(), q = test::randomQuaternion();
        CHECK(norm(p * q) == doctest::Approx(norm(p) * norm(q)).epsilon(1e-14));
    }
}

TEST_CASE("essay eq. 54: Euler YXZ (45, 90, -45 degrees), q = qy qx qz, is 1/2 + 1/2 i + 1/2 j - 1/2 k") {
    const Quatd q = fromEuler<double>({45.0_deg, 90.0_deg, -45.0_deg}, EulerOrder::YXZ, EulerConvention::Intrinsic);
    CHECK(test::close(q, Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5), 1e-15));
    // The same product written out as the essay does.
    const Quatd qy = fromAxisAngle<double>({0, 1, 0}, 45.0_deg);
    const Quatd qx = fromAxisAngle<double>({1, 0, 0}, 90.0_deg);
    const Quatd qz = fromAxisAngle<double>({0, 0, 1}, -45.0_deg);
    CHECK(test::close(qy * qx * qz, q, 1e-15));
}

TEST_CASE("essay eq. 56: q = 1/2 + 1/2 i + 1/2 j - 1/2 k rotates (1,1,1) to (1,-1,-1)") {
    const Quatd q = Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5);
    const Vector3<double> r{1, 1, 1}, expected{1, -1, -1};
    CHECK(rotate(q, r) == expected);  // exact: every intermediate is a small dyadic number
    CHECK(sandwich(q, r) == expected);
    CHECK(toMatrix3(q) * r == expected);
    // The expanded formula of eq. 56 itself.
    const double a = q.w(), b = q.x(), c = q.y(), d = q.z(), x = 1, y = 1, z = 1;
    const Vector3<double> formula{(a * a + b * b - c * c - d * d) * x + 2 * (b * c - a * d) * y + 2 * (a * c + b * d) * z,
                                  2 * (a * d + b * c) * x + (a * a - b * b + c * c - d * d) * y + 2 * (c * d - a * b) * z,
                                  2 * (b * d - a * c) * x + 2 * (a * b + c * d) * y + (a * a - b * b - c * c + d * d) * z};
    CHECK(formula == expected);
}

TEST_CASE("essay eq. 55 (corrected): frame k of n between identity and q is q^(k/n), a rotation, not a scaling") {
    const Quatd q = Quatd::fromWxyz(0.5, 0.5, 0.5, -0.5);
    const Vector3<double> r0{1, 1, 1};
    const int n = 8;
    for (int k = 0; k <= n; ++k) {
        const double t = double(k) / n;
        const Quatd frame = slerp(Quatd(), q, t);
        CHECK(test::close(frame, pow(q, t), 1e-14));
        const Vector3<double> rk = rotate(frame, r0);
        // A rotation keeps the length; the essay's (k/n)·q r q̄ would shrink it to (k/n)·√3.
        CHECK(glm::length(rk) == doctest::Approx(std::sqrt(3.0)).epsilon(1e-14));
        CHECK(angularDistance(Quatd(), frame).value == doctest::Approx(t * angularDistance(Quatd(), q).value).epsilon(1e-13));
    }
    CHECK(test::close(rotate(slerp(Quatd(), q, 1.0), r0), Vector3<double>(1, -1, -1), 1e-15));
}
