#pragma once
// Helpers shared by the quaternion tests: seeded random rotations, closeness
// checks that print both sides, and printing of GLM types.
#include <cstdint>
#include <ostream>
#include <random>

#include <doctest/doctest.h>
#include <glm/glm.hpp>

#include "random_seed.hpp"
#include "versor/quat/quat.hpp"

namespace glm {
template <length_t L, class T, qualifier Q>
std::ostream& operator<<(std::ostream& out, const vec<L, T, Q>& v) {
    out << "(";
    for (length_t i = 0; i < L; ++i) out << (i ? ", " : "") << v[i];
    return out << ")";
}
}  // namespace glm

namespace versor::test {


/// A real number in [lo, hi) from the shared generator (see random_seed.hpp).
inline double uniform(double lo, double hi) { return uniformReal(rng(), lo, hi); }

/// A rotation uniformly distributed on SO(3) (Shoemake's subgroup algorithm).
inline Quatd randomRotation() {
    const double u1 = uniform(0, 1), u2 = uniform(0, 2 * std::numbers::pi), u3 = uniform(0, 2 * std::numbers::pi);
    const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
    return Quatd::fromWxyz(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

// Draws are made in separate declarations: the order in which a call's
// arguments are evaluated is unspecified (GCC and Clang differ), a braced list's is not.
inline Quatd randomQuaternion(double scale = 3.0) {
    const double w = uniform(-scale, scale), x = uniform(-scale, scale), y = uniform(-scale, scale),
                 z = uniform(-scale, scale);
    return Quatd::fromWxyz(w, x, y, z);
}

inline Vector3<double> randomVector(double scale = 5.0) {
    return {uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)};
}

template <class T>
bool close(const Quaternion<T>& a, const Quaternion<T>& b, T tolerance) {
    return norm(a - b) <= tolerance;
}
/// Equal as orientations: q and −q.
template <class T>
bool sameRotation(const Quaternion<T>& a, const Quaternion<T>& b, T tolerance) {
    return close(a, b, tolerance) || close(a, -b, tolerance);
}
template <class T>
bool close(const Vector3<T>& a, const Vector3<T>& b, T tolerance) {
    return glm::length(a - b) <= tolerance;
}
template <class T, int C, int R>
T maxDifference(const glm::mat<C, R, T, glm::defaultp>& a, const glm::mat<C, R, T, glm::defaultp>& b) {
    T worst = 0;
    for (int c = 0; c < C; ++c)
        for (int r = 0; r < R; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

}  // namespace versor::test
