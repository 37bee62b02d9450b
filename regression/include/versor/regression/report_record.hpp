#pragma once
// The machine-readable record of a check, DIR/report.json beside the HTML
// report: everything regression::writeReports shows (so `versor report
// merge` rebuilds the SceneChecks of several shards and writes one report),
// and what `versor accept` needs to copy the kept actual frames over their
// goldens safely (the golden folders, the scene files' hashes and the render
// stamps the frames were drawn under, the hashes of the goldens compared).
//
// Paths of files in the report folder (actual frames, difference images,
// contact sheets) are kept relative to it, so a report folder can be moved
// (a CI artifact downloaded elsewhere). The file is read as hostile input
// (it may come from another machine): bounded in size, every field's type
// checked, an unknown field refused, a problem named by file, line and
// column; paths into the report folder must stay in it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/regression/report.hpp"

namespace versor::regression {

/// What a report records of a frame beyond its FrameCheck.
struct FrameRecord {
    std::string goldenHash;  ///< base::hashBytes of the golden compared; empty when there was none
    std::string actualHash;  ///< of the actual frame kept in the report folder; empty when none is kept
};

struct SceneRecord {
    SceneCheck check;  ///< paths into the report folder: absolute once read (the folder joined)
    /// Its place in the whole suite, before sharding: merged reports keep
    /// the order of a run that checked everything.
    std::size_t order = 0;
    std::string goldenFolder;  ///< where its goldens are (empty: not checked)
    std::string sceneHash;     ///< base::hashFile of the scene file when checked (empty: not loaded)
    std::string stamp;         ///< sequence::RenderStamp text the frames were drawn under (empty: none drawn)
    std::vector<FrameRecord> frames;  ///< one per check.outcome.frames
    /// The file names of its obsolete goldens in goldenFolder.
    std::vector<std::string> obsoleteNames;
};

struct ReportRecord {
    std::string versor;      ///< "versor 0.1.0": whose check it is
    std::string goldenRoot;  ///< --golden-root, or empty
    std::string golden;      ///< --golden, or empty
    std::string pattern = "frame_####.png";
    std::string shard;       ///< "K/N", or empty
    std::size_t suiteSize = 0;  ///< scenes in the whole suite (before sharding)
    // The options that shape the frames, so accept loads each scene as check did.
    std::vector<std::string> allowRead;
    std::string animation, camera, backend, framesOption;
    std::optional<double> fps;
    std::vector<SceneRecord> scenes;
};

/// "report.json".
inline constexpr const char* kReportRecordName = "report.json";
/// The largest record read: a million frames of about 1.5 kB each.
inline constexpr std::size_t kMaxReportRecordBytes = 1024u << 20;

/// The record as JSON; paths into the report folder `directory` are written
/// relative to it.
std::string reportRecordJson(const ReportRecord& record, const std::filesystem::path& directory);

/// Parses a record; `path` names it in messages, and paths into the report
/// folder are joined to `directory` (and must stay in it). A BadInput error,
/// "path:line:column: ... expected ...", when it is not one.
base::Result<ReportRecord> parseReportRecord(std::string_view text, const std::string& path,
                                             const std::filesystem::path& directory);

/// Reads `directory`/report.json (a regular file, not a symlink).
base::Result<ReportRecord> readReportRecord(const std::filesystem::path& directory);

/// Whether `name` can be one file or folder name inside another folder: not
/// empty, no '/', not "." or "..", no NUL. What a hostile record's scene
/// and frame file names must be before they are joined to a folder.
bool isPlainName(std::string_view name);

}  // namespace versor::regression
