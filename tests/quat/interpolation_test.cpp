// Interpolation of orientations.
#include "quat_test_support.hpp"

using namespace versor;
using namespace versor::literals;
using V = Vector3<double>;

TEST_CASE("slerp: exact endpoints") {
    for (int n = 0; n < 2000; ++n) {
        const Quatd a = test::randomRotation(), b = test::randomRotation();
        CHECK(slerp(a, b, 0.0) == a);
        const Quatd end = slerp(a, b, 1.0);
        CHECK((end == b || end == -b));
    }
}

TEST_CASE("slerp: constant angular rate along the shortest path") {
    for (int n = 0; n < 1000; ++n) {
        const Quatd a = test::randomRotation(), b = test::randomRotation();
        const double total = angularDistance(a, b).value;
        for (double t : {0.1, 0.25, 0.5, 0.9}) {
            const Quatd q = slerp(a, b, t);
            CHECK(isUnit(q, 1e-14));
            CHECK(angularDistance(a, q).value == doctest::Approx(t * total).epsilon(1e-9));
            CHECK(angularDistance(q, b).value == doctest::Approx((1 - t) * total).epsilon(1e-9));
        }
        CHECK(total <= std::numbers::pi + 1e-12);
    }
}

TEST_CASE("slerp: q and -q give the same path") {
    for (int n = 0; n < 500; ++n) {
        const Quatd a = test::randomRotation(), b = test::randomRotation();
        CHECK(test::close(slerp(a, b, 0.3), slerp(a, -b, 0.3), 1e-14));
    }
}

TEST_CASE("slerp: equal and nearly equal inputs give no jump and no NaN") {
    const Quatd a = test::randomRotation();
    for (double t : {0.0, 0.3, 0.5, 1.0}) {
        const Quatd q = slerp(a, a, t);
        CHECK(test::close(q, a, 1e-15));
    }
    for (double angle : {1e-6, 1e-9, 1e-12, 1e-15, 1e-300}) {
        const Quatd b = a * fromAxisAngle<double>({0, 0, 1}, Radians<double>(angle));
        for (double t : {0.25, 0.5, 0.75}) {
            const Quatd q = slerp(a, b, t);
            CAPTURE(angle);
            CHECK(isFinite(q));
            CHECK(isUnit(q, 1e-15));
            CHECK(angularDistance(a, q).value == doctest::Approx(t * angularDistance(a, b).value).epsilon(1e-6));
        }
    }
    // Float: the norm stays within 1e-6 for nearly equal inputs.
    const Quatf af = a.cast<float>(), bf = (a * fromAxisAngle<double>({1, 0, 0}, Radians<double>(1e-5))).cast<float>();
    CHECK(isUnit(slerp(af, bf, 0.5f), 1e-6f));
}

TEST_CASE("slerp: exactly opposite orientations (180 degrees) stay finite") {
    const Quatd a = Quatd(), b = fromAxisAngle<double>({0, 1, 0}, 180.0_deg);
    const Quatd half = slerp(a, b, 0.5);
    CHECK(isUnit(half));
    CHECK(angularDistance(a, half).value == doctest::Approx(std::numbers::pi / 2));
}

TEST_CASE("slerpDirect takes the long way when the quaternions say so") {
    const Quatd a = Quatd();
    const Quatd b = fromAxisAngle<double>({0, 0, 1}, 300.0_deg);  // dot < 0: the short way is -60°
    const Quatd mid = slerpDirect(a, b, 0.5);
    CHECK(test::sameRotation(mid, fromAxisAngle<double>({0, 0, 1}, 150.0_deg), 1e-14));
    const Quatd shortMid = slerp(a, b, 0.5);
    CHECK(test::sameRotation(shortMid, fromAxisAngle<double>({0, 0, 1}, -30.0_deg), 1e-14));
    CHECK(slerpDirect(a, b, 1.0) == b);
    // Antipodal quaternions: a full turn about a's local Z.
    const Quatd c = test::randomRotation();
    const Quatd q = slerpDirect(c, -c, 0.5);
    CHECK(isUnit(q));
    CHECK(angularDistance(c, q).value == doctest::Approx(std::numbers::pi));
    CHECK(test::close(slerpDirect(c, -c, 1.0), -c, 1e-15));
}

TEST_CASE("nlerp: unit, shortest path, endpoints, but not constant rate") {
    const Quatd a = Quatd(), b = fromAxisAngle<double>({1, 0, 0}, 170.0_deg);
    CHECK(nlerp(a, b, 0.0) == a);
    CHECK(test::close(nlerp(a, b, 1.0), b, 1e-15));
    CHECK(isUnit(nlerp(a, b, 0.3)));
    const double quarter = angularDistance(a, nlerp(a, b, 0.25)).value;
    CHECK(quarter < 0.25 * angularDistance(a, b).value - 0.05);  // visibly slower at the ends
    CHECK(test::close(nlerp(a, -b, 0.5), nlerp(a, b, 0.5), 1e-15));
}

TEST_CASE("rotationAlongAngle expresses whole turns that slerp between two keys cannot") {
    const V axis(0, 1, 0);
    // 0° to 720°: at t = 1/8 it has turned 90°, at t = 1/2 a whole turn.
    CHECK(test::sameRotation(rotationAlongAngle(axis, 0.0_deg, 720.0_deg, 0.125), fromAxisAngle(axis, 90.0_deg), 1e-15));
    CHECK(test::sameRotation(rotationAlongAngle(axis, 0.0_deg, 720.0_deg, 0.5), Quatd(), 1e-15));
    // slerp between the end keys sees no motion at all.
    const Quatd endKey = fromAxisAngle(axis, 720.0_deg);
    CHECK(angularDistance(slerp(Quatd(), endKey, 0.125), Quatd()).value < 1e-12);
}

TEST_CASE("cubic through keys: passes through keys and is C1 in angular velocity at every key") {
    // Five keys at uneven times.
    const std::vector<double> times = {0.0, 0.7, 1.0, 2.5, 3.0};
    std::vector<Quatd> keys;
    for (std::size_t i = 0; i < times.size(); ++i) keys.push_back(test::randomRotation());
    std::vector<V> velocities(keys.size());
    velocities.front() = arcVelocity(keys[0], keys[1], times[1] - times[0]);
    velocities.back() = arcVelocity(keys[3], keys[4], times[4] - times[3]);
    for (std::size_t i = 1; i + 1 < keys.size(); ++i)
        velocities[i] = catmullRomVelocity(keys[i - 1], keys[i], keys[i + 1], times[i] - times[i - 1], times[i + 1] - times[i]);
    const auto evaluate = [&](double t) {
        std::size_t k = 0;
        while (k + 2 < times.size() && t >= times[k + 1]) ++k;
        const double dt = times[k + 1] - times[k];
        return cubicSegment(keys[k], velocities[k], keys[k + 1], velocities[k + 1], dt, (t - times[k]) / dt);
    };
    // Body angular velocity by central difference: 2 log(q(t)^-1 q(t+h)) / h.
    const auto velocity = [&](double t, double h) { return arcVelocity(evaluate(t), evaluate(t + h), h); };
    for (std::size_t i = 0; i < keys.size(); ++i) CHECK(test::sameRotation(evaluate(times[i]), keys[i], 1e-12));
    for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const double h = 1e-7;  // one-sided differences: error ~ h·|angular acceleration|, ~1e-5 here
        const V before = velocity(times[i] - 2 * h, h), after = velocity(times[i] + h, h);
        CAPTURE(i);
        CAPTURE(before);
        CAPTURE(after);
        CAPTURE(velocities[i]);
        CHECK(test::close(before, after, 1e-4));
        CHECK(test::close(after, velocities[i], 1e-4));
    }
    for (double t = 0; t < 3.0; t += 0.01) CHECK(isUnit(evaluate(t), 1e-13));
}

TEST_CASE("cubic segment with zero velocities eases in and out along the arc") {
    const Quatd a = Quatd(), b = fromAxisAngle<double>({0, 0, 1}, 90.0_deg);
    const Quatd mid = cubicSegment(a, V(0), b, V(0), 1.0, 0.5);
    CHECK(test::sameRotation(mid, slerp(a, b, 0.5), 1e-12));
    CHECK(angularDistance(a, cubicSegment(a, V(0), b, V(0), 1.0, 0.1)).value < 0.1 * angularDistance(a, b).value);
}

TEST_CASE("glTF CUBICSPLINE: Hermite per component, then normalized") {
    const Quatd v0 = test::randomRotation(), v1 = test::randomRotation();
    const Quatd b0 = test::randomQuaternion(0.5), a1 = test::randomQuaternion(0.5);
    const double td = 0.8;
    CHECK(test::close(*gltfCubicSpline(v0, b0, v1, a1, td, 0.0), v0, 1e-15));
    CHECK(test::close(*gltfCubicSpline(v0, b0, v1, a1, td, 1.0), v1, 1e-15));
    const double s = 0.3;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s, h01 = -2 * s * s * s + 3 * s * s,
                 h11 = s * s * s - s * s;
    const Quatd raw = h00 * v0 + (td * h10) * b0 + h01 * v1 + (td * h11) * a1;
    CHECK(test::close(*gltfCubicSpline(v0, b0, v1, a1, td, s), *normalized(raw), 1e-15));
    // Zero tangents between identical keys: the key itself.
    const Quatd zero = Quatd::fromWxyz(0, 0, 0, 0);
    CHECK(test::close(*gltfCubicSpline(v0, zero, v0, zero, td, 0.5), v0, 1e-15));
    // Tangents that cancel the values leave no direction: reported, not hidden.
    CHECK_FALSE(gltfCubicSpline(v0, zero, -v0, zero, 1.0, 0.5));
}
