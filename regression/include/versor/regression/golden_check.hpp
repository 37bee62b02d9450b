#pragma once
// `versor check`: render the frames that have goldens, compare each, and
// optionally update the goldens and write a report.
#include <optional>
#include <string>
#include <vector>

#include "versor/regression/image_compare.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/render/render_job.hpp"
#include "versor/scene/frames.hpp"
#include "versor/scene/scene.hpp"

namespace versor::regression {

/// Which goldens --update writes: Missing only absent ones, Changed every
/// failing one (absent ones fail too), All every checked frame.
enum class UpdateMode { None, Missing, Changed, All };

/// Where an image was made: versor's version, the GL renderer and the GL
/// version (which names the Mesa release). Read from a golden's metadata.
struct Environment {
    std::string software, glRenderer, glVersion;
    bool operator==(const Environment&) const = default;
    std::string describe() const;
};

/// The environment recorded in an image's metadata (empty fields when
/// absent), made printable: it comes from a file.
Environment environmentOf(const render::ImageFile& image);
/// The same for the image file `imagePath` (not a symlink).
Environment environmentOf(const std::string& imagePath);

struct CheckRequest {
    std::string goldenDirectory;
    std::vector<std::int64_t> frames;  ///< empty: the frames that have goldens
    scene::Shard shard;                ///< the part of those frames to check (--shard with one scene)
    std::string reportDirectory;       ///< empty: no report
    UpdateMode update = UpdateMode::None;
    Tolerances tolerances;
    /// Which pixels are compared, and the regions' own tolerances: the
    /// scene's [check] (its tolerance fields are not read here; `tolerances`
    /// holds them, layered with the defaults and the command line).
    scene::CheckSettings pixels;
    render::RenderRequest render;      ///< pattern, size, jobs, software; frames and folder are set here
};

struct FrameCheck {
    std::int64_t frame = 0;
    std::string fileName;
    std::string goldenPath, actualPath, diffPath;  ///< diffPath empty unless a difference image was written
    bool goldenMissing = false;
    bool updated = false;  ///< the golden was (re)written from this run
    Comparison comparison;
    Environment goldenEnvironment;
    bool passed() const { return !goldenMissing && comparison.passed(); }
};

struct CheckOutcome {
    std::vector<FrameCheck> frames;
    std::int64_t sequenceLength = 0;  ///< frames in the scene, for placing the checked ones
    Environment environment;          ///< of this run
    std::vector<std::string> written; ///< goldens written by --update
    /// Files in the golden folder that no frame of the scene uses (a frame
    /// removed from the scene, a renamed pattern), sorted; `--update all`
    /// removes them (they are then listed in `removed` too).
    std::vector<std::string> obsolete;
    std::vector<std::string> removed;
    bool allPassed() const;
    /// For a failing run: whether the goldens were made elsewhere, in words.
    std::optional<std::string> environmentNote() const;
};

/// The frames checked when there are no goldens yet and none are named:
/// the first, the last and two between, which show the motion.
std::vector<std::int64_t> sampleFrames(std::int64_t frameCount);

/// Runs the check. Prepares every folder it writes (goldens with --update,
/// the report) before drawing; a scratch folder for the frames comes from
/// render::makeScratchFolder. Goldens are written through
/// render::replaceFile. Throws render::UnsupportedRequest when a folder is
/// a file or the GL cannot honour the request (bad input), RenderError when
/// the system fails, with the path and the reason.
CheckOutcome runCheck(const scene::Scene& scene, const CheckRequest& request);

}  // namespace versor::regression
