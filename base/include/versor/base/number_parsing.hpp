#pragma once
// Numbers read from text, correctly rounded (number_text.hpp writes them
// back: roundTripText so that they read back the same).
#include <charconv>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "versor/base/number_text.hpp"

namespace versor::base {

/// The double the whole of `text` denotes, correctly rounded, or nothing.
/// The grammar is std::from_chars's in chars_format::general: an optional
/// '-', digits with an optional point and exponent, or inf, infinity and nan
/// in any case; no '+', no space. A number beyond a double's range reads as
/// infinity of its sign, one below its smallest as zero or a subnormal (as
/// strtod rounds it; versor never changes the C locale).
inline std::optional<double> parseDouble(std::string_view text) {
    if (text.empty()) return std::nullopt;
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [stop, status] = std::from_chars(text.data(), end, value, std::chars_format::general);
    if (stop != end) return std::nullopt;
    if (status == std::errc::result_out_of_range) return std::strtod(std::string(text).c_str(), nullptr);
    if (status != std::errc()) return std::nullopt;
    return value;
}

/// `text` without the one leading '+' a number's text may have, which
/// std::from_chars does not take: "+1.5" and "+inf" lose it, "+-1", "++1"
/// and "+" keep it (and are no number).
inline std::string_view withoutLeadingPlus(std::string_view text) {
    if (text.size() >= 2 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    return text;
}

/// A number as the text formats versor reads write one: parseDouble's
/// grammar, and also one leading '+' (withoutLeadingPlus).
inline std::optional<double> parseSignedDouble(std::string_view text) { return parseDouble(withoutLeadingPlus(text)); }

}  // namespace versor::base
