#pragma once
// A guard run over a scene's text before the TOML parser sees it.
//
// toml++ parses and destroys nested tables recursively, so a key like
// `a.a.a.a...` forty thousand levels deep exhausts the stack. This scanner
// measures how deep tables, dotted keys, arrays and inline tables nest, in
// one pass with no recursion and no allocation beyond a small stack, and
// finds the first place that goes deeper than a scene ever needs.
#include <cstdint>
#include <optional>
#include <string_view>

namespace versor::scene::detail {

struct TextPosition {
    std::uint32_t line = 1, column = 1;
};

/// The position of the first key or bracket nested deeper than `maxDepth`
/// levels, counting every table-header part, dotted-key part, array and
/// inline table; empty when none is. Malformed TOML is scanned without
/// failing: the parser reports it afterwards.
std::optional<TextPosition> findDeepNesting(std::string_view text, std::size_t maxDepth);

}  // namespace versor::scene::detail
