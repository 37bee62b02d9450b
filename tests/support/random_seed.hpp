#pragma once
// The one random generator of a test executable, reseeded per test case.
#include <cstdint>
#include <random>

namespace versor::test {

inline std::mt19937_64& rng() {
    static std::mt19937_64 generator(0x5eedULL);
    return generator;
}

inline void reseed(std::uint64_t seed) { rng().seed(seed); }

}  // namespace versor::test
