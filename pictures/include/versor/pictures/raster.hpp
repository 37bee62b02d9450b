#pragma once
// Drawing a Drawing into pixels with OpenImageIO's ImageBufAlgo (lines,
// boxes, FreeType text), so a plot can be a PNG without an SVG rasterizer
// among versor's dependencies. Shapes are drawn at twice the size and
// filtered down, which anti-aliases ImageBufAlgo's one-pixel lines.
#include <optional>
#include <string>

#include "versor/image/drawing.hpp"
#include "versor/base/result.hpp"
#include "versor/image/image.hpp"

namespace versor::pictures {

/// The drawing as an opaque image (image::Image's bottom-up rows, ready
/// for image::writeImageFile). Empty, with `error` saying why, when the
/// image library fails (a font it cannot read).
base::Result<image::Image> rasterize(const image::Drawing& drawing, const std::string& fontPath);

}  // namespace versor::pictures
