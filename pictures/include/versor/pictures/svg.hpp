#pragma once
// Writing a Drawing as SVG 1.1 text: self-contained (no scripts, no links,
// no external fonts), and the same bytes for the same drawing on every run.
#include <string>
#include <string_view>

#include "versor/image/drawing.hpp"

namespace versor::pictures {

/// `text` with &, <, >, " and ' escaped, and bytes that XML 1.0 cannot hold
/// (control characters but tab and newline) replaced by U+FFFD, so any
/// object name may go into an attribute or an element.
std::string xmlEscaped(std::string_view text);

std::string toSvg(const image::Drawing& drawing);

}  // namespace versor::pictures
