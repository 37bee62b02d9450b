#pragma once
// The font versor draws labels with in raster pictures (plots as PNG,
// contact sheets). OpenImageIO renders text through FreeType from a font
// file, so versor names one file rather than searching the system: the same
// font, and so the same pixels, on every Debian machine.
#include <optional>
#include <string>

namespace versor::pictures {

/// DejaVu Sans from Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
inline constexpr const char* kFontPackage = "fonts-dejavu-core";

/// The font file to use: $VERSOR_FONT when set, else kDefaultFont. Empty,
/// with `error` naming the file and the package to install, when it is not
/// a readable regular file.
std::optional<std::string> findFont(std::string& error);

}  // namespace versor::pictures
