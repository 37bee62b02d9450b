#pragma once
// A check of a PNG file's chunk structure before any decoder sees it.
//
// libpng allocates each chunk's declared length before reading it, so 41
// bytes whose tEXt chunk claims 1.7 GiB made it allocate and clear 1.7 GiB.
// Walking the chunks first (8-byte signature, then length, type, data and
// CRC each) and refusing any that runs past the end of the file bounds what
// the decoder may allocate for chunks by the file's own size.
#include <optional>
#include <string>
#include <string_view>

namespace versor::oiio::detail {

/// What is wrong with the chunk layout of `bytes`, or nothing when every
/// chunk up to IEND (or the end of the file) lies within the file. Only the
/// layout is checked; the decoder judges the content.
std::optional<std::string> pngStructureProblem(std::string_view bytes);

}  // namespace versor::oiio::detail
