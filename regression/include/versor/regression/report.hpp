#pragma once
// Reports of a check: a self-contained HTML page for people (no network,
// no external scripts: images are embedded), JUnit XML for CI systems and a
// Markdown summary for CI job pages. One report covers a whole suite of
// scenes; a check of one scene is a suite of one.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/regression/golden_check.hpp"

namespace versor::regression {

/// One scene of a suite: its check, or why it could not be checked.
struct SceneCheck {
    std::string name;     ///< the scene's name (the file's stem)
    std::string file;     ///< the scene file as it was given
    std::string problem;  ///< non-empty: the scene was not checked (it failed to load, ...), in words
    std::uint32_t line = 1;  ///< where in the file the problem is (for CI annotations)
    CheckOutcome outcome;
    Tolerances tolerances;
    /// A contact sheet of this run's checked frames, shown first in the HTML
    /// report when the scene fails; empty: none.
    std::string sheetPath;
    /// The command that accepts this scene's frames as drawn now; empty: none.
    std::string acceptCommand;
    /// Not a scene: a golden folder whose scene is not in the suite (deleted
    /// or renamed); `file` is the folder, and it fails unless allowed.
    bool orphanFolder = false;
    /// Frames that fail (not counting those whose golden was just written).
    std::size_t failing() const;
    /// Checked, every frame passing, and the golden folder in order (its
    /// manifest agreeing, no obsolete golden unless allowed).
    bool passed() const { return problem.empty() && outcome.allPassed(); }
    /// The failing frame with the largest error, or null.
    const FrameCheck* worstFailure() const;
};

/// One line for a frame's result: "no golden ...", the comparison, and how
/// the golden disagrees with the folder's manifest.
std::string frameMessage(const FrameCheck& f, const Tolerances& tolerances);

/// Why a scene fails, in one line (CI annotations): the failing frames and
/// the worst, the manifest's problems, the obsolete goldens; "" when it passes.
std::string failureSummary(const SceneCheck& scene);

/// Which frames the HTML page embeds at full size (`--report-images`).
/// Failed: the failing ones; a passing frame is a thumbnail (at most
/// kThumbnailSize pixels on its longer side) linking to its file beside the
/// report, so a page of a large suite stays small. All: every frame.
enum class ReportImages { Failed, All };
inline constexpr int kThumbnailSize = 160;
/// "failed" or "all"; nothing for any other text.
std::optional<ReportImages> parseReportImages(std::string_view name);

/// Writes DIR/index.html and DIR/junit.xml for the suite; `acceptAll`, when
/// not empty, is the command that accepts every failing scene. Returns an
/// error message, or nothing.
std::optional<std::string> writeReports(const std::string& directory, const std::vector<SceneCheck>& scenes,
                                        const std::string& acceptAll = "", ReportImages images = ReportImages::Failed);
/// The same for one scene.
std::optional<std::string> writeReports(const std::string& directory, const std::string& sceneName,
                                        const CheckOutcome& outcome, const Tolerances& tolerances);

/// The JUnit XML text alone: one testsuite per scene, one testcase per frame.
std::string junitXml(const std::vector<SceneCheck>& scenes);
std::string junitXml(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& tolerances);

/// A Markdown summary (GitHub's job summary, GitLab, Jenkins): a table of
/// the scenes, failures first, and the worst failing frames.
std::string markdownSummary(const std::vector<SceneCheck>& scenes, const std::string& acceptAll = "");

}  // namespace versor::regression
