#pragma once
// Typed angles: a function that takes Radians<T> cannot be handed degrees by
// mistake. Degrees convert to Radians implicitly (the conversion is exact in
// intent), never the other way round without saying so.
#include <numbers>

namespace versor {

template <class T>
struct Radians {
    T value{};
    constexpr Radians() = default;
    constexpr explicit Radians(T radians) : value(radians) {}
};

template <class T>
struct Degrees {
    T value{};
    constexpr Degrees() = default;
    constexpr explicit Degrees(T degrees) : value(degrees) {}
    constexpr operator Radians<T>() const {  // NOLINT: implicit on purpose
        return Radians<T>(value * (std::numbers::pi_v<T> / T(180)));
    }
};

template <class T>
constexpr Radians<T> operator-(Radians<T> a) {
    return Radians<T>(-a.value);
}
template <class T>
constexpr Degrees<T> operator-(Degrees<T> a) {
    return Degrees<T>(-a.value);
}

template <class T>
constexpr Degrees<T> toDegrees(Radians<T> angle) {
    return Degrees<T>(angle.value * (T(180) / std::numbers::pi_v<T>));
}

namespace literals {
constexpr Degrees<double> operator""_deg(long double d) { return Degrees<double>(static_cast<double>(d)); }
constexpr Degrees<double> operator""_deg(unsigned long long d) { return Degrees<double>(static_cast<double>(d)); }
constexpr Radians<double> operator""_rad(long double r) { return Radians<double>(static_cast<double>(r)); }
}  // namespace literals

}  // namespace versor
