#pragma once
#include <cmath>

namespace versor::detail {

// sin(x)/x. sin(x)/x itself is accurate to an ulp for every x != 0 (there is
// no cancellation); only x == 0 needs care, and below 1e-4 the two-term series
// is exact in double (the next term, x^4/120, is below 1e-18).
template <class T>
constexpr T sinc(T x) {
    if (std::abs(x) < T(1e-4)) return T(1) - x * x / T(6);
    return std::sin(x) / x;
}

}  // namespace versor::detail
