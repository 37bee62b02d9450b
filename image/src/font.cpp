#include "versor/image/font.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "versor/base/file_access.hpp"

namespace versor::image {

base::Result<std::string> findFont() {
    const char* chosen = std::getenv("VERSOR_FONT");
    const bool fromEnvironment = chosen && *chosen;
    const std::string path = fromEnvironment ? chosen : kDefaultFont;
    std::error_code ec;
    const bool regular = std::filesystem::is_regular_file(path, ec);
    if (regular && std::ifstream(path, std::ios::binary).good()) return path;
    return base::Error::system("the font " + base::printable(path, 4096) + " for the labels is missing or unreadable; " +
                               (fromEnvironment ? std::string("VERSOR_FONT names it; unset it to use ") + kDefaultFont + " from the Debian package " +
                                                      kFontPackage
                                                : std::string("install the Debian package ") + kFontPackage +
                                                      " (apt-get install " + kFontPackage + "), or set VERSOR_FONT to a TrueType font file"));
}

std::string drawableText(std::string_view utf8) {
    std::string out;
    out.reserve(utf8.size());
    for (std::size_t i = 0; i < utf8.size();) {
        const auto byte = static_cast<unsigned char>(utf8[i]);
        if (byte < 0x80) {
            out += char(byte);
            ++i;
            continue;
        }
        // The code point of a 2- to 4-byte sequence; a malformed one is one "?" a byte.
        const int length = byte >= 0xF0 && byte < 0xF8 ? 4 : byte >= 0xE0 ? 3 : byte >= 0xC0 ? 2 : 0;
        char32_t code = length == 4 ? byte & 0x07u : length == 3 ? byte & 0x0Fu : byte & 0x1Fu;
        bool whole = length > 0 && i + std::size_t(length) <= utf8.size();
        for (int k = 1; whole && k < length; ++k) {
            const auto next = static_cast<unsigned char>(utf8[i + std::size_t(k)]);
            whole = (next & 0xC0) == 0x80;
            code = (code << 6) | (next & 0x3Fu);
        }
        if (!whole) {
            out += '?';
            ++i;
            continue;
        }
        i += std::size_t(length);
        if (code == 0x2212 || (code >= 0x2010 && code <= 0x2015)) out += '-';
        else if (code == 0x00B0) out += " deg";
        else if (code == 0x00B7 || code == 0x2022) out += '.';
        else if (code == 0x00D7) out += 'x';
        else if (code == 0x2026) out += "...";
        else out += '?';
    }
    return out;
}

}  // namespace versor::image
