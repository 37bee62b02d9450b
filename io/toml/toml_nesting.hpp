#pragma once
// A guard run over a scene's text before the TOML parser sees it.
//
// toml++ parses and destroys nested tables recursively, so a key like
// `a.a.a.a...` forty thousand levels deep exhausts the stack. This scanner
// measures how deep tables, dotted keys, arrays and inline tables nest, in
// one pass with no recursion and no allocation beyond a small stack, and
// finds the first place that goes deeper than a scene ever needs.
//
// It also finds non-ASCII bytes outside strings and comments, which TOML
// never allows there: toml++ 3.3.0 reaches __builtin_unreachable() (undefined
// behaviour) on some of them, e.g. "a° = 1" (its issues #190 and #295).
#include <cstdint>
#include <optional>
#include <string_view>

namespace versor::io::detail {

struct TextPosition {
    std::uint32_t line = 1, column = 1;
};

struct TextProblem {
    TextPosition where;
    enum Kind {
        TooDeep,
        NonAsciiOutsideString,
        /// In a basic string, the first character after a backslash (and
        /// the whitespace a line-ending one trims); toml++ 3.3.0 tests it
        /// with the same unreachable-reaching function.
        NonAsciiAfterBackslash,
    } kind = TooDeep;
};

/// The first key or bracket nested deeper than `maxDepth` levels (counting
/// every table-header part, dotted-key part, array and inline table), or
/// the first non-ASCII byte outside strings and comments (or right after a
/// backslash in a string); empty when there
/// is neither. Malformed TOML is otherwise scanned without failing: the
/// parser reports it afterwards.
std::optional<TextProblem> findTextProblem(std::string_view text, std::size_t maxDepth);

}  // namespace versor::io::detail
