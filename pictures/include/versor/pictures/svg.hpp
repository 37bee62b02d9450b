#pragma once
// Writing a Drawing as SVG 1.1 text: self-contained (no scripts, no links,
// no external fonts), and the same bytes for the same drawing on every run.
#include <string>

#include "versor/image/drawing.hpp"

namespace versor::pictures {

std::string toSvg(const image::Drawing& drawing);

}  // namespace versor::pictures
