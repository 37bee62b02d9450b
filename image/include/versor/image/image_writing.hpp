#pragma once
// Writing image files. PNG is encoded into memory by versor itself
// (png_codec.hpp), every other format by the image library;
// versor writes the bytes itself through replaceFile (base/safe_files.hpp),
// so every failure of the disk is its own to report, a reader never sees a
// partial frame and an interrupted render leaves only whole files behind.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/image/image.hpp"

namespace versor::image {

struct FrameMetadata {
    std::vector<std::pair<std::string, std::string>> text;  ///< written as text attributes, in order
};

/// PNG's row filters (ISO/IEC 15948 clause 9), and libpng's adaptive choice
/// among them. Rendered frames are mostly flat colour and smooth
/// gradients, where no filter at all compresses as well as libpng's
/// adaptive choice (often better) at a third of the time; see
/// docs/performance.md for the measurement.
enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

struct EncodeOptions {
    /// Deflate level 0-9 for PNG (libdeflate's for versor's own writer,
    /// zlib's for OpenImageIO's). 5, because at it libdeflate makes W1's
    /// 1280x720 frames no larger than zlib's level 6 did (57.7 against 57.9
    /// KiB) in less than half the time (6.1 against 12.9 ms); see
    /// docs/performance.md, "PNG encoding".
    int pngCompression = 5;
    PngFilter pngFilter = PngFilter::None;
};

/// The "png:filter" value OpenImageIO passes to libpng's png_set_filter
/// (PNG written through the image library, as the benchmarks compare).
inline int pngFilterFlags(PngFilter filter) {
    switch (filter) {  // PNG_FILTER_NONE ... PNG_ALL_FILTERS in png.h
        case PngFilter::None: return 0x08;
        case PngFilter::Sub: return 0x10;
        case PngFilter::Up: return 0x20;
        case PngFilter::Average: return 0x40;
        case PngFilter::Paeth: return 0x80;
        case PngFilter::Adaptive: return 0xF8;
    }
    return 0x08;
}

/// Whether versor can write files named like `extension` (".png"); when it
/// cannot (bad input: a format nobody writes), the error says why:
/// OpenImageIO has no writer for them, its writer cannot encode into
/// memory, or, for frames with `alpha`, the format cannot hold alpha.
base::Status canWrite(const std::string& extension, bool alpha);

/// What was written: the file's size and the hash of its bytes (hashBytes).
struct WrittenFile {
    std::uint64_t bytes = 0;
    std::string hash;
};

/// Encodes `image` (bottom-up rows) in the format `path`'s extension names
/// and writes it there with replaceFile. Fails (the system) with a message
/// naming `path`; on success `written` (if given) describes the file.
base::Status writeImageFile(const std::string& path, const Image& image, const FrameMetadata& metadata,
                            const EncodeOptions& options, WrittenFile* written = nullptr);

/// True when `path` is a regular file (not a symlink) that decodes whole as
/// an image of this size and channel count. A damaged file is simply not
/// whole: nothing is printed.
bool isCompleteFrame(const std::string& path, int width, int height, int channels);

}  // namespace versor::image
