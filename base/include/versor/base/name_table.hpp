#pragma once
// A set of names for an enum, spelled once: each enumerator's name (what a
// file or an option says) and a description (what a listing shows). Parsing,
// printing and the "expected one of" of messages all read the one table, so
// a name added to it is accepted, printed and listed everywhere at once.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace versor::base {

template <class Enum>
struct NamedValue {
    Enum value;
    std::string_view name;         ///< as written in a file or on the command line
    std::string_view description;  ///< for listings; empty: the name
};

template <class Enum, std::size_t N>
using NameTable = std::array<NamedValue<Enum>, N>;

/// The name of `value`; empty when the table lacks it (a table that misses an
/// enumerator is a bug its tests catch: every table is checked to be complete).
template <class Enum, std::size_t N>
constexpr std::string_view nameIn(const NameTable<Enum, N>& table, Enum value) {
    for (const auto& row : table)
        if (row.value == value) return row.name;
    return {};
}

/// The description of `value` (its name when it has none).
template <class Enum, std::size_t N>
constexpr std::string_view descriptionIn(const NameTable<Enum, N>& table, Enum value) {
    for (const auto& row : table)
        if (row.value == value) return row.description.empty() ? row.name : row.description;
    return {};
}

/// The value named exactly `text`; nothing for any other text.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> parseIn(const NameTable<Enum, N>& table, std::string_view text) {
    for (const auto& row : table)
        if (row.name == text) return row.value;
    return std::nullopt;
}

/// The names in table order.
template <class Enum, std::size_t N>
std::vector<std::string> namesIn(const NameTable<Enum, N>& table) {
    std::vector<std::string> names;
    for (const auto& row : table) names.emplace_back(row.name);
    return names;
}

/// "a, b or c", each name wrapped in `quote` ("\"a\", \"b\" or \"c\""), for
/// messages that say what was expected.
template <class Enum, std::size_t N>
std::string listIn(const NameTable<Enum, N>& table, std::string_view quote = "") {
    std::string out;
    for (std::size_t i = 0; i < N; ++i) {
        if (i) out += i + 1 == N ? " or " : ", ";
        out.append(quote).append(table[i].name).append(quote);
    }
    return out;
}

}  // namespace versor::base
