#pragma once
// `versor check`: render the frames that have goldens, compare each, and
// optionally update the goldens and write a report.
#include <optional>
#include <string>
#include <vector>

#include "versor/regression/image_compare.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/render/render_job.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/scene/scene.hpp"

namespace versor::regression {

/// Which goldens --update writes: Missing only absent ones, Changed every
/// failing one (absent ones fail too), All every checked frame.
enum class UpdateMode { None, Missing, Changed, All };

/// Where an image was made: versor's version, the GL renderer and the GL
/// version (which names the Mesa release). Read from a golden's metadata.
struct Environment {
    std::string software, glRenderer, glVersion;
    /// GlContextInfo::backend ("osmesa", ...): the backends draw the same
    /// pixels with the same renderer, so it is not part of equality.
    std::string glBackend;
    bool operator==(const Environment& o) const {
        return software == o.software && glRenderer == o.glRenderer && glVersion == o.glVersion;
    }
    /// Whether versor's own record is there: the GL fields are versor's
    /// alone ("Software" is written by any tool that re-saves an image).
    bool recorded() const { return !glRenderer.empty() || !glVersion.empty(); }
    std::string describe() const;
};

/// The environment recorded in an image's metadata (empty fields when
/// absent), made printable: it comes from a file.
Environment environmentOf(const image::ImageFile& image);
/// The same for the image file `imagePath` (not a symlink).
Environment environmentOf(const std::string& imagePath);

/// The largest share of a frame's pixels that may be left out by default
/// (`--max-ignored`): past it the frame fails, so a scene cannot switch off
/// its own check by ignoring the whole frame.
inline constexpr double kDefaultMaxIgnored = scene::kMaxIgnored.defaultValue;

struct CheckRequest {
    std::string goldenDirectory;
    /// Narrows the frames the scene compares (every frame, or its [check]
    /// frames) to these (`--frames`); empty: no narrowing.
    std::vector<std::int64_t> frames;
    sequence::Shard shard;                ///< the part of those frames to check (--shard with one scene)
    std::string reportDirectory;       ///< empty: no report
    UpdateMode update = UpdateMode::None;
    bool removeObsolete = false;       ///< --update obsolete (or all): remove goldens no compared frame uses
    bool allowObsolete = false;        ///< --allow-obsolete: report such goldens without failing
    double maxIgnored = kDefaultMaxIgnored;  ///< a frame that leaves out more of its pixels fails
    /// A CI policy's max_ignored: a scene that leaves out more of a frame is
    /// bad input (base::UnsupportedRequest naming its line); none: no policy.
    std::optional<double> policyMaxIgnored;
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
    /// How the golden disagrees with the folder's manifest (not listed, other
    /// bytes, listed but gone); empty when it agrees. Fails the frame.
    std::string recordProblem;
    bool updated = false;  ///< the golden was (re)written from this run
    Comparison comparison;
    Environment goldenEnvironment;
    /// Wall time spent on the frame: its share of the scene's render (frames
    /// are drawn as one sequence) and its own comparison (JUnit's `time`).
    double seconds = 0;
    bool passed() const { return !goldenMissing && recordProblem.empty() && comparison.passed(); }
    /// The golden is not an image that can be read (a text file, a Git LFS
    /// pointer, a truncated file): bad input, not a difference.
    bool goldenUnreadable() const { return !goldenMissing && comparison.verdict == Verdict::Unreadable; }
};

struct CheckOutcome {
    std::vector<FrameCheck> frames;
    std::int64_t sequenceLength = 0;  ///< frames in the scene, for placing the checked ones
    Environment environment;          ///< of this run
    std::string stamp;                ///< the render stamp (sequence::RenderStamp::text) of the frames drawn; empty: none drawn
    std::vector<std::string> written; ///< goldens written by --update
    /// Files in the golden folder that no frame the scene compares has as its
    /// name (frames cut from the scene, a renamed pattern), sorted. They fail
    /// the check unless allowed; `--update obsolete` removes them (they are
    /// then listed in `removed` too).
    std::vector<std::string> obsolete;
    std::vector<std::string> removed;
    bool obsoleteAllowed = false;
    /// How the golden folder disagrees with its manifest as a whole (none
    /// there, a listed golden gone); each fails the check.
    std::vector<std::string> recordProblems;
    bool manifestWritten = false;     ///< --update wrote the folder's manifest
    /// Obsolete goldens still there and not allowed: each fails the check.
    std::vector<std::string> obsoleteFailing() const;
    bool allPassed() const;
    /// Whether a golden could not be read as an image (bad input).
    bool anyGoldenUnreadable() const;
    /// For a failing run: whether the goldens were made elsewhere, in words,
    /// and which `--golden-root` placeholder would keep the two apart.
    std::optional<std::string> environmentNote() const;
};

/// What the file at `path`, which could not be decoded as an image, is
/// instead, in words: "an empty file", "a Git LFS pointer, not the image
/// (run git lfs pull)", "a text file", or the decoder's own message.
std::string whatIsNotAnImage(const std::string& path, const std::string& decoderMessage);

/// Runs the check of every frame the scene compares (narrowed by
/// request.frames and request.shard). Prepares every folder it writes
/// (goldens with --update, the report) before drawing; a scratch folder for the frames comes from
/// base::makeScratchFolder. Goldens are written through
/// base::replaceFile, and so is the folder's manifest. Throws
/// base::UnsupportedRequest when a folder is a file, the manifest is not
/// one, --frames selects none of the frames, a policy is exceeded or the GL
/// cannot honour the request (bad input), SystemFailure when
/// the system fails, with the path and the reason.
CheckOutcome runCheck(const scene::Scene& scene, const CheckRequest& request);

}  // namespace versor::regression
