#pragma once
// Frame files: names from a pattern, and writing and checking images through
// OpenImageIO. A frame is written to a hidden temporary file in the same
// folder and renamed into place, so a reader never sees a partial frame and
// an interrupted render leaves only whole files behind.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "versor/render/image.hpp"

namespace versor::render {

/// "frame_####.png": each run of '#' becomes the frame number, zero-padded
/// to the run's length (longer numbers are written in full).
class FramePattern {
public:
    /// Empty, with `error` set, for a pattern without '#', with a path
    /// separator, or without an extension.
    static std::optional<FramePattern> parse(const std::string& pattern, std::string& error);
    std::string fileName(std::int64_t frame) const;
    /// The lower-case extension with its dot, e.g. ".png".
    const std::string& extension() const { return extension_; }

private:
    std::string pattern_, extension_;
};

struct FrameMetadata {
    std::vector<std::pair<std::string, std::string>> text;  ///< written as text attributes, in order
};

/// libpng's row filters. Rendered frames are mostly flat colour and smooth
/// gradients, where no filter at all compresses as well as libpng's
/// adaptive choice (often better) at a third of the time; see
/// docs/performance.md for the measurement.
enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

struct EncodeOptions {
    int pngCompression = 6;               ///< zlib level 0-9 for PNG
    PngFilter pngFilter = PngFilter::None;
};

/// The "png:filter" value OpenImageIO passes to libpng's png_set_filter.
int pngFilterFlags(PngFilter filter);

/// True when OpenImageIO has a writer for files named like `extension`.
bool canWriteFormat(const std::string& extension);

/// Writes `image` (bottom-up rows) to `path` through a temporary file and a
/// rename. Returns an error message, or nothing on success.
std::optional<std::string> writeFrame(const std::string& path, const Image& image, const FrameMetadata& metadata,
                                      const EncodeOptions& options);

/// True when `path` holds a whole image of this size and channel count.
bool isCompleteFrame(const std::string& path, int width, int height, int channels);

}  // namespace versor::render
