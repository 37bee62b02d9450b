#pragma once
// Euler angles: all 12 axis sequences (6 Tait-Bryan such as YXZ, 6 proper
// Euler such as ZXZ), intrinsic (about the rotating axes) or extrinsic (about
// the fixed axes), in both directions.
//
// Intrinsic "ABC" with angles (a, b, c) is q = q_A(a) q_B(b) q_C(c): the
// essay's eq. (54), "order y, x, z" with q = q_y q_x q_z, is intrinsic YXZ.
// Extrinsic "ABC" applies A first about the fixed frame: q = q_C(c) q_B(b) q_A(a),
// so extrinsic ABC equals intrinsic CBA with the angles reversed.
//
// Gimbal lock rule (toEuler): when the middle angle is within 64ε of its pole
// (±90° for Tait-Bryan, 0° or 180° for proper Euler), the first and third
// rotations are about the same axis and only their sum (or difference) is
// defined. versor then sets the third angle, as the sequence is written, to 0
// and gives the whole rotation to the first. This holds at both poles.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "versor/quat/angle.hpp"
#include "versor/quat/quaternion.hpp"

namespace versor {

enum class EulerOrder : unsigned char { XYZ, XZY, YXZ, YZX, ZXY, ZYX, XYX, XZX, YXY, YZY, ZXZ, ZYZ };
enum class EulerConvention : unsigned char { Intrinsic, Extrinsic };

inline constexpr std::array<EulerOrder, 12> kAllEulerOrders = {
    EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX,
    EulerOrder::XYX, EulerOrder::XZX, EulerOrder::YXY, EulerOrder::YZY, EulerOrder::ZXZ, EulerOrder::ZYZ};

namespace detail {
inline constexpr std::array<std::string_view, 12> kEulerOrderNames = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                                                      "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

inline bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
           });
}
}  // namespace detail

/// "XYZ", "ZXZ", ... (upper case).
inline std::string_view name(EulerOrder order) { return detail::kEulerOrderNames[static_cast<std::size_t>(order)]; }
inline std::string_view name(EulerConvention convention) {
    return convention == EulerConvention::Intrinsic ? "intrinsic" : "extrinsic";
}

/// Parses a sequence name written in upper case ("ZYX"); empty for anything
/// else, lower or mixed case included (whose meaning differs between tools:
/// scipy reads "zyx" as extrinsic and "ZYX" as intrinsic, others read both as
/// intrinsic, so a lower-case name has no one meaning to guess).
inline std::optional<EulerOrder> parseEulerOrder(std::string_view text) {
    for (std::size_t i = 0; i < detail::kEulerOrderNames.size(); ++i)
        if (text == detail::kEulerOrderNames[i]) return static_cast<EulerOrder>(i);
    return std::nullopt;
}

/// The sequence a name spells in any case, for messages that name the
/// correct spelling of "zyx".
inline std::optional<EulerOrder> parseEulerOrderIgnoringCase(std::string_view text) {
    for (std::size_t i = 0; i < detail::kEulerOrderNames.size(); ++i)
        if (detail::equalsIgnoringCase(text, detail::kEulerOrderNames[i])) return static_cast<EulerOrder>(i);
    return std::nullopt;
}

inline std::optional<EulerConvention> parseEulerConvention(std::string_view text) {
    if (detail::equalsIgnoringCase(text, "intrinsic")) return EulerConvention::Intrinsic;
    if (detail::equalsIgnoringCase(text, "extrinsic")) return EulerConvention::Extrinsic;
    return std::nullopt;
}

/// The three axes of a sequence as indices 0 = X, 1 = Y, 2 = Z.
constexpr std::array<int, 3> axes(EulerOrder order) {
    constexpr std::array<std::array<int, 3>, 12> table = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0},
                                                           {2, 0, 1}, {2, 1, 0}, {0, 1, 0}, {0, 2, 0},
                                                           {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}}};
    return table[static_cast<std::size_t>(order)];
}
constexpr bool isProperEuler(EulerOrder order) { return axes(order)[0] == axes(order)[2]; }

/// Angles in the order the sequence is written: `first` about its first axis.
template <class T>
struct EulerAngles {
    Radians<T> first, second, third;
};

namespace detail {
template <class T>
Quaternion<T> elementaryRotation(int axis, T angle) {
    const T c = std::cos(angle / T(2)), s = std::sin(angle / T(2));
    switch (axis) {
        case 0: return Quaternion<T>::fromWxyz(c, s, T(0), T(0));
        case 1: return Quaternion<T>::fromWxyz(c, T(0), s, T(0));
        default: return Quaternion<T>::fromWxyz(c, T(0), T(0), s);
    }
}
template <class T>
T wrapAngle(T a) {  // into (−π, π]
    const T pi = std::numbers::pi_v<T>;
    a = std::remainder(a, T(2) * pi);
    return a <= -pi ? a + T(2) * pi : a;
}

// Extrinsic sequence i, j, k (i applied first): angles of q = q_k(t3) q_j(t2) q_i(t1).
// Bernardes & Viollet, "Quaternion to Euler angles conversion: A direct,
// general and computationally efficient method", PLoS ONE 17(11), 2022:
// rotate the quaternion so that every sequence becomes a proper one, then
// read the middle angle from two half-norms and the outer ones from atan2s.
// `zeroFirst` picks which outer angle becomes 0 at gimbal lock.
template <class T>
std::array<T, 3> extrinsicAngles(const Quaternion<T>& q, std::array<int, 3> seq, bool zeroFirst) {
    const T pi = std::numbers::pi_v<T>;
    const int i = seq[0], j = seq[1];
    const bool proper = seq[0] == seq[2];
    const int k = proper ? 3 - i - j : seq[2];
    const T sign = ((i == 0 && j == 1) || (i == 1 && j == 2) || (i == 2 && j == 0)) ? T(1) : T(-1);
    const std::array<T, 3> v = {q.x(), q.y(), q.z()};
    T a, b, c, d;
    if (proper) {
        a = q.w(), b = v[i], c = v[j], d = v[k] * sign;
    } else {
        a = q.w() - v[j], b = v[i] + v[k] * sign, c = v[j] + q.w(), d = v[k] * sign - v[i];
    }
    T t2 = T(2) * std::atan2(std::hypot(c, d), std::hypot(a, b));
    const T plus = std::atan2(b, a), minus = std::atan2(d, c);
    // A wider tolerance would zero a real (if small) third angle and cost
    // accuracy of the order of the tolerance; this one only catches the poles.
    const T tolerance = T(64) * std::numeric_limits<T>::epsilon();
    T t1, t3;
    if (t2 < tolerance) {  // only t1 + t3 is defined
        t1 = zeroFirst ? T(0) : T(2) * plus;
        t3 = zeroFirst ? T(2) * plus : T(0);
    } else if (t2 > pi - tolerance) {  // only t3 - t1 is defined
        t1 = zeroFirst ? T(0) : T(-2) * minus;
        t3 = zeroFirst ? T(2) * minus : T(0);
    } else {
        t1 = plus - minus;
        t3 = plus + minus;
    }
    if (!proper) {
        t3 *= sign;
        t2 -= pi / T(2);
    }
    return {wrapAngle(t1), t2, wrapAngle(t3)};
}
}  // namespace detail

template <class T>
Quaternion<T> fromEuler(const EulerAngles<T>& angles, EulerOrder order,
                        EulerConvention convention = EulerConvention::Intrinsic) {
    const auto ax = axes(order);
    const Quaternion<T> q1 = detail::elementaryRotation(ax[0], angles.first.value);
    const Quaternion<T> q2 = detail::elementaryRotation(ax[1], angles.second.value);
    const Quaternion<T> q3 = detail::elementaryRotation(ax[2], angles.third.value);
    return convention == EulerConvention::Intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
}

/// Angles of a unit quaternion: first and third in (−π, π]; the middle one in
/// [−π/2, π/2] (Tait-Bryan) or [0, π] (proper Euler). See the gimbal rule above.
template <class T>
EulerAngles<T> toEuler(const Quaternion<T>& q, EulerOrder order,
                       EulerConvention convention = EulerConvention::Intrinsic) {
    const auto ax = axes(order);
    if (convention == EulerConvention::Extrinsic) {
        const auto t = detail::extrinsicAngles(q, ax, false);
        return {Radians<T>(t[0]), Radians<T>(t[1]), Radians<T>(t[2])};
    }
    // Intrinsic ABC (a, b, c) is extrinsic CBA (c, b, a); the written third
    // angle c is then the extrinsic first.
    const auto t = detail::extrinsicAngles(q, {ax[2], ax[1], ax[0]}, true);
    return {Radians<T>(t[2]), Radians<T>(t[1]), Radians<T>(t[0])};
}

}  // namespace versor
