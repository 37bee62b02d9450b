#pragma once
// Reading image files in versor's words.
//
// A file is read whole into memory first, within bounds and refusing
// folders, devices and FIFOs (base::readWholeFile), and, unless asked
// otherwise, refusing a symlink; then it is decoded from memory by the
// reader the file's extension names, so a misnamed file is not handed to
// every decoder in turn: PNG by versor's own reader (png_codec.hpp, which
// loads no image library), every other format by OpenImageIO. Whatever the
// decoders print meanwhile is captured: a damaged file costs one message in
// versor's words and nothing on the terminal. Pixels are as stored: alpha is
// never multiplied in or out.
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "versor/base/file_access.hpp"
#include "versor/base/result.hpp"

namespace versor::image {

/// Whether the file's own name may be a symlink. Paths a user names (`versor
/// diff A B`) may be; files in versor's own folders (frames, goldens) may
/// not, so nothing planted there leads a read, or a report, outside them.
enum class FinalSymlink { Follow, Refuse };

/// What to take from the file.
enum class ImageContent {
    Header,  ///< size, channels and metadata only
    Verify,  ///< decode every pixel to prove the file whole; keep none
    Pixels,  ///< every pixel, as float
};

struct ImageFile {
    int width = 0, height = 0, channels = 0;
    int alphaChannel = -1;
    /// Colour not multiplied by alpha (PNG, TIFF and TGA as versor writes
    /// them); false for premultiplied files (OpenEXR) and files without alpha.
    bool straightAlpha = false;
    /// With ImageContent::Pixels: top row first, channels interleaved, as
    /// stored, 0..1 for integer formats; a float file's linear light
    /// (OpenEXR, HDR) as the sRGB values an integer file of it would hold.
    std::vector<float> pixels;
    /// The file's text metadata as stored: untrusted, so made printable
    /// (base::printable) before anyone sees it.
    std::vector<std::pair<std::string, std::string>> text;

    /// The text attribute `name`, or "".
    std::string textValue(std::string_view name) const;
};

/// The most an image file may hold: four times the largest frame versor
/// makes, stored uncompressed (8192·8192 RGBA pixels are 256 MiB).
inline constexpr std::size_t kMaxImageFileBytes = std::size_t(1) << 30;

/// How much of a path messages about image files show (base::printable).
inline constexpr std::size_t kShownImagePathBytes = 4096;

/// The extension of `path` in lower case, without its dot: it names the
/// reader. Fails (bad input) when there is none. Inline, because both this
/// library and the image plugin (which links no versor::render) use it.
inline base::Result<std::string> readerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    if (extension.size() < 2)
        return base::Error::badInput("cannot read " + base::printable(path, kShownImagePathBytes) +
                                     ": without a file extension its image format is unknown");
    extension.erase(0, 1);
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

/// Reads `path`. Fails, saying why in a sentence that names the path (and
/// never quotes the file's bytes), when it cannot: bad input for a file that
/// is missing, no regular file, too large, a symlink where refused or no
/// image versor can decode; a failure of the system when reading fails.
base::Result<ImageFile> readImageFile(const std::string& path, FinalSymlink symlinks, ImageContent content);

/// Decodes the bytes of an image file already in memory, as readImageFile
/// does once it has read them: `path` names the image in messages and its
/// extension picks the reader. For callers that hold the bytes (fuzz targets).
base::Result<ImageFile> decodeImageFile(std::string_view bytes, const std::string& path, ImageContent content);

}  // namespace versor::image
