#pragma once
// Numbers in messages and reports: %g-style with a given number of
// significant digits.
#include <sstream>
#include <string>

namespace versor::regression::detail {

inline std::string significant(double v, int digits) {
    std::ostringstream out;
    out.precision(digits);
    out << v;
    return out.str();
}

}  // namespace versor::regression::detail
