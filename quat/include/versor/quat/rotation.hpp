#pragma once
// Unit quaternions as rotations (essay §3): construction from axis and angle,
// from matrices, from two vectors and look-at; rotating vectors; matrices;
// axis-angle; angular distance; swing-twist.
//
// Rotations are active, in a right-handed frame, acting on column vectors:
// rotate(q, v) = q v q̄, and the matrix of q multiplies v from the left.
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "versor/quat/angle.hpp"
#include "versor/quat/quaternion.hpp"

namespace versor {

namespace detail {
template <class T>
T length(const Vector3<T>& v) {
    return std::hypot(v.x, v.y, v.z);
}
template <class T>
Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
T dot3(const Vector3<T>& a, const Vector3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
bool isFinite3(const Vector3<T>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
template <class T>
Vector3<T> requireNonZeroDirection(const Vector3<T>& v, const char* function) {
    const T n = length(v);
    if (!isFinite3(v) || !(n > T(0)))
        contractViolation(function, ": direction (", v.x, ", ", v.y, ", ", v.z, ") is zero or not finite");
    return v / n;
}
/// A unit vector perpendicular to the unit vector v: v crossed with the
/// coordinate axis it is least aligned with, so the cross is never small.
template <class T>
Vector3<T> anyPerpendicular(const Vector3<T>& v) {
    const T ax = std::abs(v.x), ay = std::abs(v.y), az = std::abs(v.z);
    const Vector3<T> axis = (ax <= ay && ax <= az) ? Vector3<T>(1, 0, 0)
                            : (ay <= az)           ? Vector3<T>(0, 1, 0)
                                                   : Vector3<T>(0, 0, 1);
    const Vector3<T> p = cross(v, axis);
    return p / length(p);
}
}  // namespace detail

// --- Axis and angle (essay eq. 53) ------------------------------------------

/// cos(θ/2) + â sin(θ/2): the rotation by `angle` (any value, several turns
/// included: the quaternion then records the angle modulo 4π) about `axis`,
/// counter-clockwise when the axis points at the viewer.
/// Contract: the axis is finite and non-zero; it is normalized here.
template <class T>
Quaternion<T> fromAxisAngle(const Vector3<T>& axis, std::type_identity_t<Radians<T>> angle) {
    const Vector3<T> unit = detail::requireNonZeroDirection(axis, "fromAxisAngle()");
    const T half = angle.value / T(2);
    return Quaternion<T>::fromScalarVector(std::cos(half), std::sin(half) * unit);
}

template <class T>
struct AxisAngle {
    Vector3<T> axis;   ///< unit length
    Radians<T> angle;  ///< in [0, π]
};

/// The axis and angle of a unit quaternion, the angle in [0, π] (q and −q give
/// the same answer). The identity has no axis; +X is returned for it.
template <class T>
AxisAngle<T> toAxisAngle(const Quaternion<T>& q) {
    const Quaternion<T> h = q.w() < T(0) ? -q : q;
    const Vector3<T> v = h.vector();
    const T vn = detail::length(v);
    if (vn == T(0)) return {Vector3<T>(1, 0, 0), Radians<T>(T(0))};
    return {v / vn, Radians<T>(T(2) * std::atan2(vn, h.w()))};
}

// --- Rotating vectors (essay §3.4.3) -----------------------------------------

/// q r q̄ computed literally with two Hamilton products (essay eq. 56). Kept
/// as the reference the fast form is tested against.
template <class T>
Vector3<T> sandwich(const Quaternion<T>& q, const Vector3<T>& r) {
    return (q * Quaternion<T>::pure(r) * conjugate(q)).vector();
}

/// Rotates v by the unit quaternion q: v + 2w(u×v) + 2u×(u×v), equal to
/// q v q̄ for |q| = 1 in 15 multiplications instead of 32.
template <class T>
Vector3<T> rotate(const Quaternion<T>& q, const Vector3<T>& v) {
    const Vector3<T> u = q.vector();
    const Vector3<T> t = T(2) * detail::cross(u, v);
    return v + q.w() * t + detail::cross(u, t);
}

// --- Matrices ----------------------------------------------------------------

/// The rotation matrix of a unit quaternion (GLM layout: m[column][row]).
template <class T>
glm::mat<3, 3, T, glm::defaultp> toMatrix3(const Quaternion<T>& q) {
    const T w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const T xx = x * x, yy = y * y, zz = z * z;
    const T xy = x * y, xz = x * z, yz = y * z, wx = w * x, wy = w * y, wz = w * z;
    glm::mat<3, 3, T, glm::defaultp> m;
    m[0] = {T(1) - T(2) * (yy + zz), T(2) * (xy + wz), T(2) * (xz - wy)};
    m[1] = {T(2) * (xy - wz), T(1) - T(2) * (xx + zz), T(2) * (yz + wx)};
    m[2] = {T(2) * (xz + wy), T(2) * (yz - wx), T(1) - T(2) * (xx + yy)};
    return m;
}

template <class T>
glm::mat<4, 4, T, glm::defaultp> toMatrix4(const Quaternion<T>& q) {
    return glm::mat<4, 4, T, glm::defaultp>(toMatrix3(q));
}

/// The unit quaternion of a rotation matrix, by Shepperd's method: the
/// division always goes through the largest of 1+trace and the three
/// 1+2m_ii-trace, so no branch divides by a small number whatever the trace's
/// sign. The result is renormalized, so a matrix that has drifted slightly
/// from orthonormal still gives a unit quaternion.
/// Contract: the matrix is finite (a rotation, up to rounding).
template <class T>
Quaternion<T> fromMatrix(const glm::mat<3, 3, T, glm::defaultp>& m) {
    // m[c][r] is row r, column c.
    const T m00 = m[0][0], m11 = m[1][1], m22 = m[2][2];
    const T trace = m00 + m11 + m22;
    Quaternion<T> q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const T s = T(2) * std::sqrt(std::max(T(0), T(1) + trace));
        q = Quaternion<T>::fromWxyz(s / T(4), (m[1][2] - m[2][1]) / s, (m[2][0] - m[0][2]) / s,
                                    (m[0][1] - m[1][0]) / s);
    } else if (m00 >= m11 && m00 >= m22) {
        const T s = T(2) * std::sqrt(std::max(T(0), T(1) + m00 - m11 - m22));
        q = Quaternion<T>::fromWxyz((m[1][2] - m[2][1]) / s, s / T(4), (m[1][0] + m[0][1]) / s,
                                    (m[2][0] + m[0][2]) / s);
    } else if (m11 >= m22) {
        const T s = T(2) * std::sqrt(std::max(T(0), T(1) + m11 - m00 - m22));
        q = Quaternion<T>::fromWxyz((m[2][0] - m[0][2]) / s, (m[1][0] + m[0][1]) / s, s / T(4),
                                    (m[2][1] + m[1][2]) / s);
    } else {
        const T s = T(2) * std::sqrt(std::max(T(0), T(1) + m22 - m00 - m11));
        q = Quaternion<T>::fromWxyz((m[0][1] - m[1][0]) / s, (m[2][0] + m[0][2]) / s,
                                    (m[2][1] + m[1][2]) / s, s / T(4));
    }
    const auto unit = normalized(q);
    if (!unit) detail::contractViolation("fromMatrix(): matrix is not a finite rotation");
    return *unit;
}

// --- From two vectors, look-at -----------------------------------------------

/// The shortest rotation taking the direction of `from` to the direction of
/// `to`. Built from the half-way vector h: q = (from·h, from×h), which stays
/// accurate down to nearly opposite vectors. When |from + to| is below √ε the
/// vectors are opposite to working precision and the result is the half turn
/// about an axis perpendicular to `from` (any such axis is a shortest rotation).
/// Contract: both vectors are finite and non-zero.
template <class T>
Quaternion<T> fromTwoVectors(const Vector3<T>& from, const Vector3<T>& to) {
    const Vector3<T> a = detail::requireNonZeroDirection(from, "fromTwoVectors()");
    const Vector3<T> b = detail::requireNonZeroDirection(to, "fromTwoVectors()");
    const Vector3<T> sum = a + b;
    const T sumLength = detail::length(sum);
    if (sumLength < std::sqrt(std::numeric_limits<T>::epsilon()))
        return Quaternion<T>::pure(detail::anyPerpendicular(a));
    const Vector3<T> h = sum / sumLength;
    return *normalized(Quaternion<T>::fromScalarVector(detail::dot3(a, h), detail::cross(a, h)));
}

/// The orientation of a camera (or any object) whose local −Z axis points
/// along `direction` and whose local +Y axis is as close to `up` as possible
/// (OpenGL's camera convention). When `up` is parallel to `direction` there
/// is no such plane; the coordinate axis least aligned with `direction` is
/// used as up instead, so the result is always a valid rotation.
/// Contract: both vectors are finite and non-zero.
template <class T>
Quaternion<T> lookAt(const Vector3<T>& direction, const Vector3<T>& up) {
    const Vector3<T> forward = detail::requireNonZeroDirection(direction, "lookAt()");
    const Vector3<T> upUnit = detail::requireNonZeroDirection(up, "lookAt()");
    const Vector3<T> back = -forward;
    Vector3<T> right = detail::cross(upUnit, back);
    T rightLength = detail::length(right);
    if (rightLength < std::sqrt(std::numeric_limits<T>::epsilon())) {
        right = detail::cross(detail::anyPerpendicular(back), back);
        rightLength = detail::length(right);
    }
    right /= rightLength;
    const Vector3<T> trueUp = detail::cross(back, right);
    glm::mat<3, 3, T, glm::defaultp> basis;
    basis[0] = right;
    basis[1] = trueUp;
    basis[2] = back;
    return fromMatrix(basis);
}

// --- Distances and decompositions --------------------------------------------

/// The angle of the rotation that takes orientation a to orientation b, in
/// [0, π], for unit a and b; q and −q are the same orientation. Computed as
/// 4·atan2(|a − b|, |a + b|) on the nearer of b and −b, which keeps full
/// precision for tiny angles where acos(|a·b|) loses half the digits.
template <class T>
Radians<T> angularDistance(const Quaternion<T>& a, const Quaternion<T>& b) {
    const Quaternion<T> near = dot(a, b) < T(0) ? -b : b;
    return Radians<T>(T(4) * std::atan2(norm(a - near), norm(a + near)));
}

template <class T>
struct SwingTwist {
    Quaternion<T> swing;  ///< rotation about an axis perpendicular to the twist axis
    Quaternion<T> twist;  ///< rotation about the twist axis
};

/// Splits a unit q into q = swing · twist, twist about `axis` and swing about
/// an axis perpendicular to it. When q turns `axis` by exactly π the twist is
/// undefined; it is then the identity and the swing is q.
/// Contract: the axis is finite and non-zero.
template <class T>
SwingTwist<T> swingTwist(const Quaternion<T>& q, const Vector3<T>& axis) {
    const Vector3<T> unit = detail::requireNonZeroDirection(axis, "swingTwist()");
    const Vector3<T> projected = detail::dot3(q.vector(), unit) * unit;
    const Quaternion<T> raw = Quaternion<T>::fromScalarVector(q.w(), projected);
    const T rawNorm = norm(raw);
    if (rawNorm < std::numeric_limits<T>::epsilon()) return {q, Quaternion<T>()};
    const Quaternion<T> twist = (T(1) / rawNorm) * raw;
    return {q * conjugate(twist), twist};
}

}  // namespace versor
