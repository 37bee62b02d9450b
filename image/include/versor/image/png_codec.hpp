#pragma once
// PNG, the format almost every frame, golden and sheet is written in, read
// and written inside versor::image, so that a command that meets only PNG
// never loads OpenImageIO's 270 libraries (image_library.hpp).
//
// Writing: the chunks (ISO/IEC 15948, "PNG (Second Edition)", clause 11) are
// laid out here and the image data compressed by libdeflate, which at the
// same level is several times faster than zlib and makes smaller files
// (docs/performance.md has the measurement). Reading: libspng, which checks
// every CRC and the Adler-32 of the image data, and is told the bounds of
// hostile input (base/limits.hpp) before it allocates anything.
//
// The files keep what OpenImageIO's PNG files held: 8-bit RGB or RGBA rows,
// straight alpha, the sRGB chunk (with gAMA and cHRM), and each metadata
// entry as a tEXt chunk whose keyword is the entry's key, in order. Frames written by either writer read back with
// the same pixels and the same text through either reader.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/image/image.hpp"
#include "versor/image/image_file.hpp"
#include "versor/image/image_writing.hpp"

namespace versor::image {

/// Whether `extension` (lower case, without its dot, as readerExtension
/// gives it) names PNG, which versor reads and writes itself.
inline bool isPngExtension(std::string_view extension) { return extension == "png"; }

/// `image` (bottom-up rows) as the bytes of a PNG file: 8-bit RGB, or RGBA
/// when it has alpha, rows filtered as `options.pngFilter` says and
/// compressed at `options.pngCompression` (0-9). The same image, metadata and
/// options give the same bytes on every run. Fails (the system, naming
/// `path`) only when memory runs out.
base::Result<std::vector<unsigned char>> encodePng(const std::string& path, const Image& image,
                                                   const FrameMetadata& metadata, const EncodeOptions& options);

/// The bytes of a PNG file decoded, as decodeImageFile documents: every
/// colour type and bit depth PNG has (palette and grey expanded, tRNS made
/// alpha, 16-bit values scaled to 0..1), and every tEXt, zTXt and iTXt chunk
/// as text. Bad input, naming `path`, for a file that is cut short, damaged
/// (a CRC or checksum that does not match) or larger than
/// base::Limits::maxPixels.
/// What is wrong with the chunk layout of `bytes`, or nothing when every
/// chunk up to IEND (or the end of the file) lies within the file. Only the
/// layout is checked; the decoder judges the content. Both PNG readers
/// (decodePng, and OpenImageIO's in plugins/oiio/) ask it first, so no
/// declared length makes a decoder allocate beyond the file.
std::optional<std::string> pngStructureProblem(std::string_view bytes);

base::Result<ImageFile> decodePng(std::string_view bytes, const std::string& path, ImageContent content);

}  // namespace versor::image
