#pragma once
// The font versor draws labels with in raster pictures (plots as PNG,
// contact sheets, the labels of frames). OpenImageIO renders text through FreeType from a font
// file, so versor names one file rather than searching the system: the same
// font, and so the same pixels, on every Debian machine.
#include <optional>
#include <string>
#include <string_view>

#include "versor/base/result.hpp"

namespace versor::image {

/// DejaVu Sans from Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kFontPackage = "fonts-dejavu-core";

/// The font file to use: $VERSOR_FONT when set, else kDefaultFont. A System
/// error naming the file and the package to install when it is not a
/// readable regular file.
base::Result<std::string> findFont();

/// `utf8` as raster pictures draw it. OpenImageIO 2.4's text drawing
/// (ImageBufAlgo::render_text, through FreeType) draws ASCII as written but
/// not the rest, though DejaVu Sans has the glyphs: U+2212 (minus) and U+00D7
/// come out as boxes, U+00B0 as "0", U+00B7 as "7". So raster labels are
/// ASCII: the minus and the dashes become "-", the degree sign " deg", the
/// middle dot ".", the multiplication sign "x", the ellipsis "...", and any
/// other character (or a byte that is not UTF-8) "?". SVG keeps every
/// character.
std::string drawableText(std::string_view utf8);

}  // namespace versor::image
