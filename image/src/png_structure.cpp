// The chunk layout of a PNG file, checked before any decoder sees it.
//
// Decoders allocate each chunk's declared length before reading it (libpng
// made 41 bytes whose tEXt chunk claims 1.7 GiB allocate and clear 1.7 GiB).
// Walking the chunks first (8-byte signature, then length, type, data and
// CRC each) and refusing any that runs past the end of the file bounds what
// a decoder may allocate for chunks by the file's own size.
#include "versor/image/png_codec.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace versor::image {

std::optional<std::string> pngStructureProblem(std::string_view bytes) {
    constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
    if (bytes.substr(0, 8) != kSignature) return "it does not begin with the PNG signature";
    const auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(bytes[i])); };
    std::size_t offset = 8;
    for (std::size_t chunk = 0; offset + 8 <= bytes.size(); ++chunk) {
        const std::uint32_t length = byte(offset) << 24 | byte(offset + 1) << 16 | byte(offset + 2) << 8 | byte(offset + 3);
        // Length, type, data and CRC must all be in the file.
        if (length > 0x7fffffffu || std::uint64_t(length) + 12 > bytes.size() - offset)
            return "its chunk " + std::to_string(chunk) + " declares " + std::to_string(length) +
                   " bytes, more than the file holds (it is truncated or corrupt)";
        if (bytes.substr(offset + 4, 4) == "IEND") return std::nullopt;
        offset += 12 + std::size_t(length);
    }
    return std::nullopt;  // no IEND: the decoder says what is missing
}

}  // namespace versor::image
