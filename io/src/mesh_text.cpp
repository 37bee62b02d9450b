// Tokens and numbers of the text mesh formats (ASCII STL, ascii PLY, and the
// checks on OBJ lines). std::from_chars is locale-independent and never reads
// past the token, which strtod cannot promise.
#include <charconv>
#include <cmath>
#include <limits>

#include "src/mesh_readers.hpp"
#include "versor/base/number_parsing.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

// Beyond a double's range: infinity, refused later as not finite, or zero.
std::optional<double> parseReal(std::string_view token) { return base::parseSignedDouble(token); }

std::optional<std::int64_t> parseInteger(std::string_view token) {
    token = base::withoutLeadingPlus(token);
    if (token.empty()) return std::nullopt;
    std::int64_t value = 0;
    const char* end = token.data() + token.size();
    const auto [stop, status] = std::from_chars(token.data(), end, value);
    if (stop != end || status != std::errc()) return std::nullopt;
    return value;
}

bool toFiniteFloat(double value, float& out) {
    if (!std::isfinite(value) || std::abs(value) > double(std::numeric_limits<float>::max())) return false;
    out = float(value);
    return true;
}

bool sameWord(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; };
        if (lower(a[i]) != lower(b[i])) return false;
    }
    return true;
}

std::string_view TextCursor::next() {
    while (at_ < text_.size() && isSpace(text_[at_])) {
        const char c = text_[at_++];
        // "\r\n" is one line end: count it at its '\n'.
        if (c == '\n' || (c == '\r' && (at_ >= text_.size() || text_[at_] != '\n'))) ++line_;
    }
    tokenLine_ = line_;
    const std::size_t start = at_;
    while (at_ < text_.size() && !isSpace(text_[at_])) ++at_;
    return text_.substr(start, at_ - start);
}

void TextCursor::skipLine() {
    while (at_ < text_.size() && text_[at_] != '\n' && text_[at_] != '\r') ++at_;
}

}  // namespace versor::io::detail
