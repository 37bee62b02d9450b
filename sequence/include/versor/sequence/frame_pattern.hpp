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

#include "versor/base/result.hpp"

namespace versor::sequence {

/// "frame_####.png": each run of '#' becomes the frame number, zero-padded
/// to the run's length (longer numbers are written in full).
class FramePattern {
public:
    /// A BadInput error saying why for a pattern without '#', with a path
    /// separator, without an extension, or whose names can be longer than a
    /// file name may be (255 bytes).
    static base::Result<FramePattern> parse(const std::string& pattern);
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

/// Before a render into `folder`: framesBeyond's files, a longer render's
/// tail, which would play after this render's frames. With `clean` they are
/// removed and their names returned; without, a BadInput error names them
/// and how to proceed, in the caller's words for the pattern and the clean
/// option (`--pattern` and `--clean` on the command line). A System error
/// when the folder cannot be listed or a file cannot be removed.
base::Result<std::vector<std::string>> clearFramesBeyond(const std::filesystem::path& folder, const FramePattern& pattern,
                                                         std::int64_t frameCount, bool clean, std::string_view patternText,
                                                         std::string_view patternOption, std::string_view cleanOption);

}  // namespace versor::sequence
