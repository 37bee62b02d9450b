#pragma once
// The quaternion type and its algebra (essay §1-2).
//
// Conventions (docs/conventions.md): Hamilton product (ij = k), components
// named w + xi + yj + zk. There is deliberately no four-number constructor:
// the order of four numbers is always spelled in the factory's name
// (fromWxyz, fromXyzw), because w-first and w-last are both common and
// mixing them up is the most frequent quaternion bug there is.
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>

#include <glm/vec3.hpp>

#include "versor/quat/contract.hpp"
#include "versor/quat/detail/sinc.hpp"

namespace versor {

template <class T>
using Vector3 = glm::vec<3, T, glm::defaultp>;

template <class T>
class Quaternion {
    static_assert(std::is_floating_point_v<T>, "Quaternion needs a floating-point scalar");

public:
    using Scalar = T;

    /// The identity rotation, 1 + 0i + 0j + 0k.
    constexpr Quaternion() = default;

    static constexpr Quaternion fromWxyz(T w, T x, T y, T z) { return Quaternion(w, x, y, z); }
    static constexpr Quaternion fromXyzw(T x, T y, T z, T w) { return Quaternion(w, x, y, z); }
    /// w + v: a real part and a vector part (a pure quaternion when w == 0).
    static constexpr Quaternion fromScalarVector(T w, const Vector3<T>& v) {
        return Quaternion(w, v.x, v.y, v.z);
    }
    /// The pure quaternion xi + yj + zk that stands for the vector v (essay §1.3.1).
    static constexpr Quaternion pure(const Vector3<T>& v) { return Quaternion(T(0), v.x, v.y, v.z); }

    constexpr T w() const { return w_; }
    constexpr T x() const { return x_; }
    constexpr T y() const { return y_; }
    constexpr T z() const { return z_; }
    constexpr Vector3<T> vector() const { return {x_, y_, z_}; }

    template <class U>
    constexpr Quaternion<U> cast() const {
        return Quaternion<U>::fromWxyz(U(w_), U(x_), U(y_), U(z_));
    }

    friend constexpr bool operator==(const Quaternion&, const Quaternion&) = default;

private:
    constexpr Quaternion(T w, T x, T y, T z) : w_(w), x_(x), y_(y), z_(z) {}
    T w_ = T(1), x_ = T(0), y_ = T(0), z_ = T(0);
};

using Quatd = Quaternion<double>;
using Quatf = Quaternion<float>;

// --- Additive structure (essay §2.1, eqs. 12-13) ---------------------------

template <class T>
constexpr Quaternion<T> operator+(const Quaternion<T>& a, const Quaternion<T>& b) {
    return Quaternion<T>::fromWxyz(a.w() + b.w(), a.x() + b.x(), a.y() + b.y(), a.z() + b.z());
}
template <class T>
constexpr Quaternion<T> operator-(const Quaternion<T>& a, const Quaternion<T>& b) {
    return Quaternion<T>::fromWxyz(a.w() - b.w(), a.x() - b.x(), a.y() - b.y(), a.z() - b.z());
}
template <class T>
constexpr Quaternion<T> operator-(const Quaternion<T>& q) {
    return Quaternion<T>::fromWxyz(-q.w(), -q.x(), -q.y(), -q.z());
}
template <class T>
constexpr Quaternion<T> operator*(T s, const Quaternion<T>& q) {
    return Quaternion<T>::fromWxyz(s * q.w(), s * q.x(), s * q.y(), s * q.z());
}
template <class T>
constexpr Quaternion<T> operator*(const Quaternion<T>& q, T s) {
    return s * q;
}

// --- Hamilton product (essay eq. 31) ----------------------------------------

template <class T>
constexpr Quaternion<T> operator*(const Quaternion<T>& a, const Quaternion<T>& b) {
    return Quaternion<T>::fromWxyz(
        a.w() * b.w() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z(),
        a.w() * b.x() + a.x() * b.w() + a.y() * b.z() - a.z() * b.y(),
        a.w() * b.y() - a.x() * b.z() + a.y() * b.w() + a.z() * b.x(),
        a.w() * b.z() + a.x() * b.y() - a.y() * b.x() + a.z() * b.w());
}

// --- Conjugate, norm, dot (essay §1.3.3-1.3.4) -----------------------------

template <class T>
constexpr Quaternion<T> conjugate(const Quaternion<T>& q) {
    return Quaternion<T>::fromWxyz(q.w(), -q.x(), -q.y(), -q.z());
}
template <class T>
constexpr T dot(const Quaternion<T>& a, const Quaternion<T>& b) {
    return a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
}
template <class T>
constexpr T normSquared(const Quaternion<T>& q) {
    return dot(q, q);
}
/// |q| (essay eq. 2), computed without overflow or underflow for any finite q.
template <class T>
T norm(const Quaternion<T>& q) {
    return std::hypot(std::hypot(q.w(), q.x()), std::hypot(q.y(), q.z()));
}
template <class T>
bool isFinite(const Quaternion<T>& q) {
    return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) && std::isfinite(q.z());
}
/// |q| within `tolerance` of 1.
template <class T>
bool isUnit(const Quaternion<T>& q, T tolerance = T(64) * std::numeric_limits<T>::epsilon()) {
    return std::abs(norm(q) - T(1)) <= tolerance;
}

/// q / |q| (essay eq. 5, with the sign of every component kept).
///
/// Policy: a quaternion that has no direction (norm zero, or too small to
/// divide by: below the smallest normal number) or that is not finite has no
/// unit quaternion. The result is then empty and the caller must decide what
/// that means; versor never substitutes the identity silently.
template <class T>
[[nodiscard]] std::optional<Quaternion<T>> normalized(const Quaternion<T>& q) {
    if (!isFinite(q)) return std::nullopt;
    const T n = norm(q);
    if (!(n >= std::numeric_limits<T>::min())) return std::nullopt;
    return Quaternion<T>::fromWxyz(q.w() / n, q.x() / n, q.y() / n, q.z() / n);
}

/// q⁻¹ = q̄ / |q|², empty for the zero or a non-finite quaternion.
/// For a unit quaternion prefer conjugate(), which is exact.
template <class T>
[[nodiscard]] std::optional<Quaternion<T>> inverse(const Quaternion<T>& q) {
    if (!isFinite(q)) return std::nullopt;
    const T n2 = normSquared(q);
    if (!(n2 >= std::numeric_limits<T>::min()) || !std::isfinite(n2)) return std::nullopt;
    return (T(1) / n2) * conjugate(q);
}

// --- exp, log, pow -----------------------------------------------------------

/// e^q = e^w (cos|v| + v̂ sin|v|), continuous through v = 0.
template <class T>
Quaternion<T> exp(const Quaternion<T>& q) {
    const Vector3<T> v = q.vector();
    const T angle = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const T scale = std::exp(q.w());
    return Quaternion<T>::fromScalarVector(scale * std::cos(angle), (scale * detail::sinc(angle)) * v);
}

/// ln q = ln|q| + v̂ atan2(|v|, w), the principal logarithm (vector part's
/// length in [0, π]). For a negative real q the vector part is π·i.
/// Contract: q is non-zero and finite.
template <class T>
Quaternion<T> log(const Quaternion<T>& q) {
    const T n = norm(q);
    if (!(n > T(0)) || !isFinite(q)) detail::contractViolation("log(): quaternion must be finite and non-zero");
    const Vector3<T> v = q.vector();
    const T vn = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (vn == T(0)) {
        if (q.w() > T(0)) return Quaternion<T>::fromWxyz(std::log(n), T(0), T(0), T(0));
        return Quaternion<T>::fromWxyz(std::log(n), std::numbers::pi_v<T>, T(0), T(0));
    }
    const T angle = std::atan2(vn, q.w());
    return Quaternion<T>::fromScalarVector(std::log(n), (angle / vn) * v);
}

/// q^t = exp(t ln q). For a unit q this is the rotation by t times q's angle
/// about q's axis: the frame k of n between the identity and q is q^(k/n)
/// (the correction to the essay's eq. 55).
template <class T>
Quaternion<T> pow(const Quaternion<T>& q, T t) {
    return exp(t * log(q));
}

}  // namespace versor
