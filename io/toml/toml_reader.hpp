#pragma once
// Typed, located access to TOML tables for the scene loader. Every accessor
// reports a wrong type or a value out of range as an error with the value's
// file:line:column and key path, and returns nothing; the loader carries on
// so that all errors of a file are found in one pass.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "versor/base/diagnostics.hpp"
#include "versor/base/name_table.hpp"
#include "versor/scene/scene.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

struct LoadContext {
    std::string file;
    base::Diagnostics& diagnostics;
    std::string_view text = {};  ///< the scene's text, for a number's digits as written
};

base::SourceLocation locate(const LoadContext& context, const toml::source_region& region);
/// "the string \"abc\"", "the integer 3", "an array of 2 values", ...
std::string describe(const toml::node& node);
/// The closest of `candidates` to `word` when it is close enough to be a typo;
/// nothing for words over 64 characters or lists over 1000 names (bounded work).
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates);

class TableReader {
public:
    /// Reports every key of `table` not in `allowed`, suggesting the nearest.
    TableReader(LoadContext& context, const toml::table& table, std::string path,
                const std::vector<std::string_view>& allowed);

    const toml::table& table() const { return table_; }
    const std::string& path() const { return path_; }
    std::string pathOf(std::string_view key) const;
    bool has(std::string_view key) const { return table_.contains(key); }
    const toml::node* node(std::string_view key) const { return table_.get(key); }
    /// The value's position, or the table's when the key is absent.
    base::SourceLocation where(std::string_view key) const;
    base::SourceLocation where() const;

    void error(std::string_view key, std::string message) const;
    void warning(std::string_view key, std::string message) const;
    /// An error about the table as a whole, at its position.
    void tableError(std::string message) const;
    /// Reports `key` as required and missing.
    void missing(std::string_view key, std::string_view expected) const;

    std::optional<double> number(std::string_view key) const;
    /// A number with lo <= value <= hi (or lo < value when `openLow`).
    std::optional<double> number(std::string_view key, double lo, double hi, bool openLow = false) const;
    std::optional<std::int64_t> integer(std::string_view key, std::int64_t lo, std::int64_t hi) const;
    std::optional<std::string> string(std::string_view key) const;
    std::optional<bool> boolean(std::string_view key) const;
    /// One of `choices`.
    std::optional<std::string> choice(std::string_view key, const std::vector<std::string>& choices) const;
    /// One of the names of `table`, as its enumerator.
    template <class Enum, std::size_t N>
    std::optional<Enum> choice(std::string_view key, const base::NameTable<Enum, N>& table) const {
        const auto name = choice(key, base::namesIn(table));
        return name ? base::parseIn(table, *name) : std::nullopt;
    }
    std::optional<Vec3> vec3(std::string_view key) const;
    /// A position: three numbers each within ±Limits::maxCoordinate.
    std::optional<Vec3> point(std::string_view key) const;
    /// A direction of any non-zero length, returned as a unit vector
    /// (normalized without overflow, so [1e200, 1e200, 0] is fine).
    /// `what` names it in the error for a zero vector.
    std::optional<Vec3> direction(std::string_view key, std::string_view what) const;
    /// An array of exactly `count` numbers (one of `counts`).
    std::optional<std::vector<double>> numbers(std::string_view key, std::initializer_list<std::size_t> counts) const;
    const toml::table* subtable(std::string_view key) const;

private:
    LoadContext& context_;
    const toml::table& table_;
    std::string path_;
};

/// `v` scaled to unit length without overflow or underflow; empty for a
/// zero or non-finite vector.
std::optional<Vec3> unitVector(const Vec3& v);

/// Numbers of an array node, each a finite number; errors name the element.
std::optional<std::vector<double>> readNumbers(LoadContext& context, const toml::node& node, const std::string& path,
                                               std::initializer_list<std::size_t> counts);

}  // namespace versor::io::detail
