#pragma once
// Interpolation of orientations.
//
//   slerp        shortest path, constant angular rate, exact endpoints
//   slerpDirect  the arc from a to b exactly as given (may be the long way)
//   nlerp        normalized linear interpolation (cheap, not constant rate)
//   cubic*       a C1 curve through keys with arbitrary spacing in time
//   gltfCubicSpline   glTF 2.0 CUBICSPLINE: Hermite per component, normalized
//   rotationAlongAngle  an angle interpolated about a fixed axis, any number of turns
//
// None of these uses a "nearly equal, switch to lerp" threshold: the angle
// comes from atan2(|a − b|, |a + b|) and the weights from sin(x)/x, which is
// well defined and smooth down to exactly equal inputs.
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>

#include "versor/quat/angle.hpp"
#include "versor/quat/quaternion.hpp"
#include "versor/quat/rotation.hpp"

namespace versor {

namespace detail {
// Spherical interpolation along the great arc from a to b (unit, not
// antipodal): weights sin((1−t)φ)/sin φ and sin(tφ)/sin φ written through
// sinc so φ = 0 needs no special case. At t = 0 and t = 1 one weight is
// exactly 0 and the other exactly 1 (x/x == 1 in IEEE arithmetic).
template <class T>
Quaternion<T> arc(const Quaternion<T>& a, const Quaternion<T>& b, T t) {
    // Unit inputs: sqrt of the sum of squares cannot overflow, and is far
    // cheaper than norm()'s hypot.
    const Quaternion<T> d = a - b, s2 = a + b;
    const T phi = T(2) * std::atan2(std::sqrt(dot(d, d)), std::sqrt(dot(s2, s2)));
    const T s = sinc(phi);
    const T wa = (T(1) - t) * sinc((T(1) - t) * phi) / s;
    const T wb = t * sinc(t * phi) / s;
    return wa * a + wb * b;
}
}  // namespace detail

/// Spherical linear interpolation on the shortest path between unit a and b:
/// t = 0 gives a, t = 1 gives b or −b (the same orientation), and the angle
/// from a grows in proportion to t. Values of t outside [0, 1] extrapolate.
template <class T>
Quaternion<T> slerp(const Quaternion<T>& a, const Quaternion<T>& b, T t) {
    return detail::arc(a, dot(a, b) < T(0) ? -b : b, t);
}

/// Slerp along the arc from a to b as given, without choosing the shorter of
/// b and −b: when dot(a, b) < 0 this turns the long way (more than 180°).
/// When b = −a the arc is any half great circle; versor takes the one through
/// a·k, which turns a full 360° about a's local Z axis.
template <class T>
Quaternion<T> slerpDirect(const Quaternion<T>& a, const Quaternion<T>& b, T t) {
    if (norm(a + b) > std::sqrt(std::numeric_limits<T>::epsilon())) return detail::arc(a, b, t);
    const T pi = std::numbers::pi_v<T>;
    // a·k is 4D-perpendicular to a: the path a·(cos πt + k sin πt) is a full
    // turn about a's local Z axis.
    const Quaternion<T> perpendicular = a * Quaternion<T>::fromWxyz(T(0), T(0), T(0), T(1));
    return std::cos(t * pi) * a + std::sin(t * pi) * perpendicular;
}

/// Normalized lerp on the shortest path. Cheaper than slerp but its angular
/// rate is not constant (fastest in the middle).
template <class T>
Quaternion<T> nlerp(const Quaternion<T>& a, const Quaternion<T>& b, T t) {
    const Quaternion<T> near = dot(a, b) < T(0) ? -b : b;
    const Quaternion<T> mixed = (T(1) - t) * a + t * near;
    const auto unit = normalized(mixed);
    return unit ? *unit : a;  // only for exactly antipodal a and b at t = ½, where nothing is shorter
}

/// The rotation about a fixed unit axis by an angle interpolated linearly from
/// `from` to `to`: unlike slerp between two keys, this expresses any number
/// of whole turns (0° to 720° is two turns, not no motion).
template <class T>
Quaternion<T> rotationAlongAngle(const Vector3<T>& axis, std::type_identity_t<Radians<T>> from,
                                 std::type_identity_t<Radians<T>> to, std::type_identity_t<T> t) {
    return fromAxisAngle(axis, Radians<T>(from.value + (to.value - from.value) * t));
}

// --- C1 cubic through keys ----------------------------------------------------
//
// Each segment is a cumulative cubic Bézier curve on the rotation group
// (Kim, Kim & Shin, "A General Construction Scheme for Unit Quaternion
// Curves with Simple High Order Derivatives", SIGGRAPH 1995):
//   q(s) = q0 · exp(ω1 B1(s)) · exp(ω2 B2(s)) · exp(ω3 B3(s)),
//   B1 = 1 − (1−s)³, B2 = 3s² − 2s³, B3 = s³.
// Its angular velocity at s = 0 is 6ω1/Δt and at s = 1 is 6ω3/Δt (body
// frame), so picking ω1, ω3 from the desired velocities at the keys makes the
// curve C1 across keys for any spacing in time.

/// Body-frame angular velocity (rotation vector per unit time) of the
/// shortest arc from a to b traversed in time dt. The same vector in a's and
/// b's frames, since the arc's axis is fixed by the arc itself.
template <class T>
Vector3<T> arcVelocity(const Quaternion<T>& a, const Quaternion<T>& b, T dt) {
    Quaternion<T> relative = conjugate(a) * b;
    if (relative.w() < T(0)) relative = -relative;
    return (T(2) / dt) * log(relative).vector();
}

/// Catmull-Rom velocity at a key between two others, for uneven spacing: the
/// derivative at the middle point of the parabola through the three keys.
template <class T>
Vector3<T> catmullRomVelocity(const Quaternion<T>& previous, const Quaternion<T>& key,
                              const Quaternion<T>& next, T dtPrevious, T dtNext) {
    const Vector3<T> in = arcVelocity(previous, key, dtPrevious);
    const Vector3<T> out = arcVelocity(key, next, dtNext);
    return (dtNext * in + dtPrevious * out) / (dtPrevious + dtNext);
}

/// The cubic segment from q0 (angular velocity v0) to q1 (angular velocity
/// v1) over a duration dt, at s in [0, 1]. Gives q0 at s = 0 and ±q1 at s = 1.
template <class T>
Quaternion<T> cubicSegment(const Quaternion<T>& q0, const Vector3<T>& v0, const Quaternion<T>& q1,
                           const Vector3<T>& v1, T dt, T s) {
    const Vector3<T> w1 = (dt / T(6)) * v0;
    const Vector3<T> w3 = (dt / T(6)) * v1;
    const Quaternion<T> c1 = q0 * exp(Quaternion<T>::pure(w1));
    const Quaternion<T> c2 = q1 * exp(Quaternion<T>::pure(-w3));
    Quaternion<T> middle = conjugate(c1) * c2;
    if (middle.w() < T(0)) middle = -middle;
    const Vector3<T> w2 = log(middle).vector();
    const T u = T(1) - s;
    const T b1 = T(1) - u * u * u, b2 = s * s * (T(3) - T(2) * s), b3 = s * s * s;
    const Quaternion<T> q = q0 * exp(Quaternion<T>::pure(b1 * w1)) * exp(Quaternion<T>::pure(b2 * w2)) *
                            exp(Quaternion<T>::pure(b3 * w3));
    return *normalized(q);  // a product of unit quaternions: only rounding to remove
}

/// glTF 2.0 CUBICSPLINE for rotations (Specification, Appendix C):
/// v(s) = (2s³−3s²+1)v_k + t_d(s³−2s²+s)b_k + (−2s³+3s²)v_{k+1} + t_d(s³−s²)a_{k+1}
/// per component, then normalized. `outTangent` is b_k, `inTangent` a_{k+1},
/// `dt` is t_d. Empty when the result has no direction (malformed tangents).
template <class T>
[[nodiscard]] std::optional<Quaternion<T>> gltfCubicSpline(const Quaternion<T>& value, const Quaternion<T>& outTangent,
                                                           const Quaternion<T>& nextValue,
                                                           const Quaternion<T>& nextInTangent, T dt, T s) {
    const T s2 = s * s, s3 = s2 * s;
    const T h00 = T(2) * s3 - T(3) * s2 + T(1);
    const T h10 = s3 - T(2) * s2 + s;
    const T h01 = T(-2) * s3 + T(3) * s2;
    const T h11 = s3 - s2;
    return normalized(h00 * value + (dt * h10) * outTangent + h01 * nextValue + (dt * h11) * nextInTangent);
}

}  // namespace versor
