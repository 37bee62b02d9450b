#pragma once
// Numbers in messages and reports: the text of a double that reads back as
// itself (the one way a message prints a value it compares or refuses),
// %g-style figures with a given number of significant digits for measures
// people read, a measured figure beside the limit it is judged by, and
// counts with their thousands grouped.
#include <charconv>
#include <cstdint>
#include <sstream>
#include <string>
#include <system_error>

namespace versor::base {

/// The shortest text that base::parseDouble (number_parsing.hpp) reads back
/// as exactly `v` ("1", "1.0000000000000002", "1e-300", "inf", "nan"): two
/// different doubles never print the same, so a message such as "1 s is not
/// after 1 s" cannot hide two different times. std::to_string, %f and %g
/// (even %.9g) round, and do.
inline std::string roundTripText(double v) {
    char buffer[64];
    const auto [end, status] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return status == std::errc() ? std::string(buffer, end) : std::string("?");
}

inline std::string significant(double v, int digits) {
    std::ostringstream out;
    out.precision(digits);
    out << v;
    return out.str();
}

/// A measured figure and the limit it was judged by, for a message that
/// prints both ("the mean error 0.00103 is above 0.001").
struct FiguresBeside {
    std::string measured, limit;
};

/// `measured` and `limit`, each with `digits` significant digits, or with as
/// many more as it takes for the two texts to differ when the numbers do (at
/// 17 digits every double has a text of its own). Rounding both to the same
/// digits keeps their order, so a figure that fails its limit can never read
/// as the limit itself ("0.001 is above 0.001"), and one that passes never
/// reads as above it, while a figure well clear of its limit stays short.
inline FiguresBeside figuresBeside(double measured, double limit, int digits) {
    FiguresBeside out{significant(measured, digits), significant(limit, digits)};
    for (int d = digits + 1; d <= 17 && out.measured == out.limit && !(measured == limit); ++d)
        out = {significant(measured, d), significant(limit, d)};
    return out;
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
