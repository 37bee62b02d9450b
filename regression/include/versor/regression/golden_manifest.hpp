#pragma once
// The record a golden folder keeps of its goldens: which frames of which
// scene it holds, and the hash of each file's bytes.
//
// `versor check --update` writes it (versor-goldens.txt, through
// base::replaceFile, so it is whole or absent) and every check reads it: a
// golden it lists that is gone, a golden it does not list, or one whose bytes
// are not the ones it records fails the check. So deleting goldens cannot
// shrink a check, and a golden replaced by hand does not pass unnoticed.
//
// The format is text, one golden a line, so that a review of a pull request
// sees in its diff exactly which goldens were accepted:
//
//     versor-goldens 1
//     scene turntable
//     frame-count 120
//     pattern frame_####.png
//     golden 0 frame_0000.png 9b1c...   (frame, file name, XXH3-128 of the bytes)
//
// It is read as hostile input (it arrives in pull requests): bounded in size,
// every line checked, a problem named by file, line and column.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "versor/base/result.hpp"

namespace versor::regression {

struct GoldenManifest {
    std::string scene;             ///< the scene's name (its file's stem)
    std::int64_t frameCount = 0;   ///< frames of the scene when it was written
    std::string pattern;           ///< the goldens' file names, "frame_####.png"
    struct Entry {
        std::string fileName;
        std::string hash;  ///< base::hashBytes of the file
    };
    std::map<std::int64_t, Entry> goldens;  ///< by frame
};

/// "versor-goldens.txt".
inline constexpr const char* kGoldenManifestName = "versor-goldens.txt";
/// The largest manifest read: a million goldens of about 70 bytes each.
inline constexpr std::size_t kMaxGoldenManifestBytes = 96u << 20;

/// The manifest as text.
std::string goldenManifestText(const GoldenManifest& manifest);

/// Parses manifest text; `path` names it in messages. A BadInput error,
/// "path:line:column: ... expected ...", when it is not one.
base::Result<GoldenManifest> parseGoldenManifest(std::string_view text, const std::string& path);

/// Reads `folder`/versor-goldens.txt (a regular file, not a symlink).
/// Nothing when there is none; an error when it cannot be read or is not a
/// manifest.
base::Result<std::optional<GoldenManifest>> readGoldenManifest(const std::filesystem::path& folder);

/// Writes `manifest` to `folder`/versor-goldens.txt through
/// base::replaceFile; its error, naming the file, when it cannot.
base::Status writeGoldenManifest(const std::filesystem::path& folder, const GoldenManifest& manifest);

}  // namespace versor::regression
