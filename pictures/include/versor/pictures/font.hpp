#pragma once
// The font of raster pictures is image's (versor/image/font.hpp), which the
// renderer draws frame labels with too; pictures names it as before.
#include "versor/image/font.hpp"

namespace versor::pictures {

using image::drawableText;
using image::findFont;
using image::kDefaultFont;
using image::kFontPackage;

}  // namespace versor::pictures
