#pragma once
// The one random generator of a test executable, reseeded per test case, and
// the ways a test draws numbers from it.
//
// A seed must name the same inputs wherever the tests are built. The standard
// fixes std::mt19937_64's output sequence ([rand.predef]: the 10000th output
// from the default seed is 9981545732273789042), so the engine stays. It does
// not fix std::uniform_int_distribution, std::uniform_real_distribution or
// std::hash: each standard library has its own algorithm, and libstdc++ and
// libc++ draw different numbers from the same engine state. So tests draw only
// through the functions below, which map the engine's 64-bit outputs to a range
// by a fixed recipe written next to each, and a case's seed is FNV-1a of its
// name rather than std::hash of it.
#include <concepts>
#include <cstdint>
#include <limits>
#include <random>
#include <string_view>

namespace versor::test {

inline std::mt19937_64& rng() {
    static std::mt19937_64 generator(0x5eedULL);
    return generator;
}

inline void reseed(std::uint64_t seed) { rng().seed(seed); }

/// The seed of the test case named `name`: 64-bit FNV-1a of its bytes
/// (offset basis 0xcbf29ce484222325, prime 0x100000001b3).
constexpr std::uint64_t seedOf(std::string_view name) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : name) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return h;
}

/// An engine whose every output is a full 64-bit word, as mt19937_64's is.
template <class E>
concept Engine64 = requires(E& e) {
    { e() } -> std::same_as<std::uint64_t>;
} && E::min() == 0 && E::max() == std::numeric_limits<std::uint64_t>::max();

namespace detail {
/// The high and low 64 bits of the 128-bit product a * b, in portable C++.
constexpr void multiply64(std::uint64_t a, std::uint64_t b, std::uint64_t& high, std::uint64_t& low) {
    const std::uint64_t aLo = a & 0xffffffffU, aHi = a >> 32, bLo = b & 0xffffffffU, bHi = b >> 32;
    const std::uint64_t p0 = aLo * bLo, p1 = aLo * bHi, p2 = aHi * bLo, p3 = aHi * bHi;
    const std::uint64_t middle = (p0 >> 32) + (p1 & 0xffffffffU) + (p2 & 0xffffffffU);
    low = (middle << 32) | (p0 & 0xffffffffU);
    high = p3 + (p1 >> 32) + (p2 >> 32) + (middle >> 32);
}
}  // namespace detail

/// A whole number uniformly in [0, n), n > 0, by Lemire's multiply-shift with
/// rejection ("Fast Random Integer Generation in an Interval", 2019): for an
/// output x, the 128-bit product x * n is formed; its low word below
/// 2^64 mod n means x falls in the uneven remainder and the next output is
/// taken; otherwise the high word, floor(x * n / 2^64), is the number.
template <Engine64 E>
std::uint64_t uniformBelow(E& engine, std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
        std::uint64_t high = 0, low = 0;
        detail::multiply64(engine(), n, high, low);
        if (low >= threshold) return high;
    }
}

/// A whole number uniformly in [lo, hi], lo <= hi: lo + uniformBelow(hi - lo + 1),
/// or one output as it is when the range holds all 2^64 values.
template <std::integral T, Engine64 E>
T uniformInt(E& engine, T lo, T hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi) - static_cast<std::uint64_t>(lo);
    const std::uint64_t offset = span == std::numeric_limits<std::uint64_t>::max() ? engine() : uniformBelow(engine, span + 1);
    return static_cast<T>(static_cast<std::uint64_t>(lo) + offset);
}

/// A real number in [lo, hi): one output x gives u = (x >> 11) * 2^-53, one
/// of the 2^53 evenly spaced doubles in [0, 1), and the number is
/// lo + (hi - lo) * u, rounded as IEEE doubles round (the tests build with
/// -ffp-contract=off, so no fused multiply-add changes it). Rounding can give
/// hi itself when hi - lo is not a power of two.
template <Engine64 E>
double uniformReal(E& engine, double lo, double hi) {
    const double u = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
}

}  // namespace versor::test
