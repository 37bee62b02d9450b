#include "versor/pictures/font.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "versor/scene/file_access.hpp"

namespace versor::pictures {

std::optional<std::string> findFont(std::string& error) {
    const char* chosen = std::getenv("VERSOR_FONT");
    const bool fromEnvironment = chosen && *chosen;
    const std::string path = fromEnvironment ? chosen : kDefaultFont;
    std::error_code ec;
    const bool regular = std::filesystem::is_regular_file(path, ec);
    if (regular && std::ifstream(path, std::ios::binary).good()) return path;
    error = "the font " + scene::printable(path, 4096) + " for the labels is missing or unreadable; " +
            (fromEnvironment ? std::string("VERSOR_FONT names it; unset it to use ") + kDefaultFont + " from the Debian package " +
                                   kFontPackage
                             : std::string("install the Debian package ") + kFontPackage +
                                   " (apt-get install " + kFontPackage + "), or set VERSOR_FONT to a TrueType font file");
    return std::nullopt;
}

}  // namespace versor::pictures
