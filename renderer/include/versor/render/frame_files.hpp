#pragma once
// Frame files: names from a pattern, and writing and checking images through
// OpenImageIO. OpenImageIO encodes a frame into memory; versor writes the
// bytes itself through replaceFile (safe_files.hpp), so every failure of the
// disk is its own to report, a reader never sees a partial frame and an
// interrupted render leaves only whole files behind.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "versor/render/image.hpp"

namespace versor::render {

/// "frame_####.png": each run of '#' becomes the frame number, zero-padded
/// to the run's length (longer numbers are written in full).
class FramePattern {
public:
    /// Empty, with `error` set, for a pattern without '#', with a path
    /// separator, without an extension, or whose names can be longer than a
    /// file name may be (255 bytes).
    static std::optional<FramePattern> parse(const std::string& pattern, std::string& error);
    std::string fileName(std::int64_t frame) const;
    /// The frame whose file name is `name` (fileName(frame) == name), or
    /// nothing when the pattern makes no such name: how a render and verify
    /// find frames in a folder that no manifest lists.
    std::optional<std::int64_t> frameOf(std::string_view name) const;
    /// The pattern as it was given, "frame_####.png".
    const std::string& text() const { return pattern_; }
    /// The lower-case extension with its dot, e.g. ".png".
    const std::string& extension() const { return extension_; }

private:
    std::string pattern_, extension_;
};

/// The entries of `folder` (not folders) the pattern names for frames
/// numbered `frameCount` or more, sorted by frame: a longer render's tail,
/// which no shard or --frames list of a scene of `frameCount` frames draws,
/// and which a player reading the pattern shows after its last frame. `ec`
/// is set when the folder cannot be listed.
std::vector<std::pair<std::int64_t, std::string>> framesBeyond(const std::filesystem::path& folder, const FramePattern& pattern,
                                                               std::int64_t frameCount, std::error_code& ec);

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

/// Why versor cannot write files named like `extension` (".png"), or nothing
/// when it can: OpenImageIO has no writer for them, its writer cannot encode
/// into memory, or, for frames with `alpha`, the format cannot hold alpha.
std::optional<std::string> writerProblem(const std::string& extension, bool alpha);

/// What was written: the file's size and the hash of its bytes (hashBytes).
struct WrittenFile {
    std::uint64_t bytes = 0;
    std::string hash;
};

/// Encodes `image` (bottom-up rows) in the format `path`'s extension names
/// and writes it there with replaceFile. Returns an error message naming
/// `path`, or nothing on success, when `written` (if given) describes the file.
[[nodiscard]] std::optional<std::string> writeImageFile(const std::string& path, const Image& image,
                                                        const FrameMetadata& metadata, const EncodeOptions& options,
                                                        WrittenFile* written = nullptr);

/// True when `path` is a regular file (not a symlink) that decodes whole as
/// an image of this size and channel count. A damaged file is simply not
/// whole: nothing is printed.
bool isCompleteFrame(const std::string& path, int width, int height, int channels);

}  // namespace versor::render
