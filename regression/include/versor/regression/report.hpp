#pragma once
// Reports of a check: a self-contained HTML page for people (no network,
// no external scripts: images are embedded), JUnit XML for CI systems and a
// Markdown summary for CI job pages. One report covers a whole suite of
// scenes; a check of one scene is a suite of one.
#include <cstdint>
#include <optional>
#include <string>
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
    /// Frames that fail (not counting those whose golden was just written).
    std::size_t failing() const;
    bool passed() const { return problem.empty() && failing() == 0; }
    /// The failing frame with the largest error, or null.
    const FrameCheck* worstFailure() const;
};

/// Writes DIR/index.html and DIR/junit.xml for the suite. Returns an error message, or nothing.
std::optional<std::string> writeReports(const std::string& directory, const std::vector<SceneCheck>& scenes);
/// The same for one scene.
std::optional<std::string> writeReports(const std::string& directory, const std::string& sceneName,
                                        const CheckOutcome& outcome, const Tolerances& tolerances);

/// The JUnit XML text alone: one testsuite per scene, one testcase per frame.
std::string junitXml(const std::vector<SceneCheck>& scenes);
std::string junitXml(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& tolerances);

/// A Markdown summary (GitHub's job summary, GitLab, Jenkins): a table of
/// the scenes, failures first, and the worst failing frames.
std::string markdownSummary(const std::vector<SceneCheck>& scenes);

}  // namespace versor::regression
