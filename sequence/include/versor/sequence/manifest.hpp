#pragma once
// The manifest a render leaves in its output folder: what the folder should
// hold and how to know it does.
//
// One small JSON file per shard (`versor-manifest-K-of-N.json`, written
// through replaceFile, so it is whole or absent) records the render's stamp,
// the options that shaped its pixels, the frames of the whole render and of
// this shard, and for every frame on disk its file name, size and the hash of
// its bytes. `versor verify` reads them all. A manifest is read as hostile
// input: bounded in size and nesting, every field checked, and a problem named
// by file, line and column (syntax) or file and field (a wrong value).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/sequence/render_stamp.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::sequence {

/// A frame file on disk after a render: drawn by it, or kept by --resume.
struct FrameRecord {
    std::int64_t frame = 0;
    std::string fileName;
    std::uint64_t bytes = 0;
    std::string hash;  ///< hashBytes of the file
};

struct Manifest {
    std::string scene;        ///< the scene file as the command named it, for people
    std::string stamp;        ///< RenderStamp::text() of the render
    PixelOptions options;
    int channels = 3;         ///< 3, or 4 for a transparent background
    std::string pattern;      ///< the frames' file names, "frame_####.png"
    /// The scene's frames (0 to frameCount - 1), whatever part of them the
    /// render drew: a frame of the pattern numbered frameCount or more is
    /// another render's. 0 in a manifest written before it was recorded.
    std::int64_t frameCount = 0;
    sequence::Shard shard;
    /// Every frame of the render, all shards together, and this shard's part
    /// of it: sorted, disjoint ranges, so a manifest's memory grows with its
    /// text, never with the frames a range names.
    std::vector<sequence::FrameRange> sequence;
    std::vector<sequence::FrameRange> frames;
    std::vector<FrameRecord> files;      ///< this shard's frames on disk, by frame number
};

/// The most a manifest may hold: a million frames of about 120 bytes each, twice over.
inline constexpr std::size_t kMaxManifestBytes = 256u << 20;
/// The most all the manifests of one folder may hold together, which bounds
/// what `verify` reads however many shards a folder claims.
inline constexpr std::uint64_t kMaxManifestFolderBytes = std::uint64_t(1) << 30;

/// "versor-manifest-K-of-N.json".
std::string manifestFileName(sequence::Shard shard);
/// True for names manifestFileName makes, which is how verify finds them.
bool isManifestFileName(const std::string& name);

/// The manifest as JSON text.
std::string manifestText(const Manifest& manifest);

/// Folds an `earlier` manifest of the same shard name into `now` when both
/// are of the same render (stamp, options and pattern): a run that redraws a
/// few frames (`--frames 3,7-9`) keeps the record of the others. Otherwise
/// `now` stays as it is and replaces the earlier one.
void mergeEarlier(const Manifest& earlier, Manifest& now);

/// Writes `manifest` into `folder` under its shard's name, through
/// replaceFile; its error, naming the file, when it cannot.
base::Status writeManifest(const std::filesystem::path& folder, const Manifest& manifest);

/// Reads the manifest at `path` (a regular file, not a symlink). A BadInput
/// error saying where and what was expected ("path:3:14: ..." for bad JSON,
/// "path: files[2].hash: ..." for a wrong value) when it is not one; the
/// reading's own error when the file cannot be read.
base::Result<Manifest> readManifest(const std::filesystem::path& path);
/// The same for text already in memory; `path` names it in messages.
base::Result<Manifest> parseManifest(std::string_view text, const std::string& path);

}  // namespace versor::sequence
