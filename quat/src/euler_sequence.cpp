// Names of Euler sequences and conventions, as scene files and messages spell them.
#include <algorithm>
#include <cctype>

#include "versor/quat/euler.hpp"

namespace versor {

namespace {
constexpr std::array<std::string_view, 12> kOrderNames = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                                          "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
           });
}
}  // namespace

std::string_view name(EulerOrder order) { return kOrderNames[static_cast<std::size_t>(order)]; }

std::string_view name(EulerConvention convention) {
    return convention == EulerConvention::Intrinsic ? "intrinsic" : "extrinsic";
}

std::optional<EulerOrder> parseEulerOrder(std::string_view text) {
    // Exact: scipy reads "zyx" as extrinsic and "ZYX" as intrinsic, others read
    // both as intrinsic, so a lower-case name has no one meaning to guess.
    for (std::size_t i = 0; i < kOrderNames.size(); ++i)
        if (text == kOrderNames[i]) return static_cast<EulerOrder>(i);
    return std::nullopt;
}

std::optional<EulerOrder> parseEulerOrderIgnoringCase(std::string_view text) {
    for (std::size_t i = 0; i < kOrderNames.size(); ++i)
        if (equalsIgnoringCase(text, kOrderNames[i])) return static_cast<EulerOrder>(i);
    return std::nullopt;
}

std::optional<EulerConvention> parseEulerConvention(std::string_view text) {
    if (equalsIgnoringCase(text, "intrinsic")) return EulerConvention::Intrinsic;
    if (equalsIgnoringCase(text, "extrinsic")) return EulerConvention::Extrinsic;
    return std::nullopt;
}

}  // namespace versor
