#pragma once
// Numbers in messages and reports: %g-style with a given number of
// significant digits, and counts with their thousands grouped.
#include <cstdint>
#include <sstream>
#include <string>

namespace versor::base {

inline std::string significant(double v, int digits) {
    std::ostringstream out;
    out.precision(digits);
    out << v;
    return out.str();
}

/// A count with its thousands grouped: 7200 as "7,200".
inline std::string grouped(std::int64_t n) {
    std::string digits = std::to_string(n < 0 ? -n : n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return n < 0 ? "-" + out : out;
}

}  // namespace versor::base
