#pragma once
// A suite check: load each scene (or take one built in code), check its
// frames against its golden folder, find golden folders without a scene,
// and write the report, report.json and the Markdown summary. The command
// line and the Python module call it, and print (or not) through SuiteEvents.
#include <optional>
#include <string>
#include <vector>

#include "versor/base/diagnostics.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/io/scene_loader.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/suite.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/scene/scene.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::suite {

/// The result of a suite check, as `versor check` exits: system failure over
/// bad input over differences.
enum SuiteStatus : int { kPassed = 0, kDiffer = 1, kBadInput = 2, kSystemFailure = 3 };

/// One scene to check: a file to load, or a scene already loaded or built.
struct SuiteScene {
    std::string path;                    ///< a scene file (when `built` is null)
    const scene::Scene* built = nullptr;  ///< kept by the caller until checkSuite returns
};

/// How far a frame may be off: the caller's tolerances over each scene's
/// [check] table over the defaults, and the policy that bounds what a scene asks.
struct SuiteTolerances {
    regression::ToleranceOverrides overrides;          ///< --fail, --fail-percent, ...
    double maxIgnored = regression::kDefaultMaxIgnored;  ///< --max-ignored
    std::optional<io::CheckPolicy> policy;             ///< --policy
};

struct SuiteRequest {
    std::vector<SuiteScene> scenes;      ///< the scenes to check (of this shard)
    std::vector<std::string> wholeSuite;  ///< every scene file of the suite, before sharding
    bool enumerated = false;             ///< versor listed the suite itself (a folder or glob)
    std::string golden;                  ///< --golden: the folder of one scene
    std::string goldenRoot;              ///< --golden-root, its placeholders unexpanded
    std::string report;                  ///< --report folder; empty: none
    /// false: each scene's frames go into report/scenes/, but that folder is
    /// not cleared first and neither index.html, junit.xml nor report.json is
    /// written (several checks make one report).
    bool wholeReport = true;
    regression::ReportImages reportImages = regression::ReportImages::Failed;
    std::string summary;    ///< --summary file; empty: none
    std::string frames;     ///< --frames; empty: what each scene compares
    std::string shard;      ///< --shard as given (report.json)
    std::optional<sequence::Shard> frameShard;  ///< a shard of one scene's frames
    bool firstShard = true;  ///< golden folders without a scene are reported by shard 0 only
    regression::UpdateChoice update;
    bool allowObsolete = false;
    SuiteTolerances tolerances;
    std::string pattern = "frame_####.png";
    int jobs = 1;  ///< encoder threads
    render::Backend backend = render::Backend::Auto;
    std::string backendName;  ///< --backend as given (accept commands, report.json)
    io::LoadOptions input;    ///< --allow-read, --animation, --camera, --fps
    std::string software;     ///< "versor 0.1.0": written into the frames and report.json
    /// Start loading OpenImageIO on its own thread while the first scene is drawn.
    bool preloadImageLibrary = false;
};

/// What happens during a check, as it happens, for the command line to print.
class SuiteEvents {
public:
    virtual ~SuiteEvents() = default;
    /// Before the first GL context is made.
    virtual void beforeFirstContext() {}
    /// The golden root's placeholders were expanded (the context exists).
    virtual void goldenRootExpanded(const std::string& /*expanded*/) {}
    /// A scene file was loaded, with these errors and warnings; `failed`: it has errors.
    virtual void sceneLoaded(const std::string& /*path*/, const base::Diagnostics& /*diagnostics*/, bool /*failed*/) {}
    /// The scene asks for more than the policy allows.
    virtual void policyViolated(const std::vector<base::Diagnostic>& /*violations*/) {}
    /// The scene was not checked: `scene.problem` says why. `reported`: the
    /// reason was passed on already (sceneLoaded, policyViolated).
    virtual void notChecked(const regression::SceneCheck& /*scene*/, const std::string& /*path*/, bool /*reported*/) {}
    /// The scene was checked: its frames, goldens written or removed, and its
    /// accept command. `name` is the loaded scene's (its golden folder's).
    virtual void checked(const regression::SceneCheck& /*scene*/, const std::string& /*name*/, const std::string& /*goldenFolder*/) {}
    /// The failing scene's report has no contact sheet, for this reason.
    virtual void noSheet(const std::string& /*name*/, const std::string& /*why*/) {}
    /// A golden folder whose scene is not in the suite.
    virtual void orphanFolder(const regression::SceneCheck& /*orphan*/) {}
};

struct SuiteResult {
    int status = kPassed;
    /// Non-empty: the check stopped before any scene (status says whether
    /// for bad input or a failure of the system), for this reason.
    std::string stopped;
    std::vector<regression::SceneCheck> scenes;  ///< each scene, then each golden folder without one
    std::string goldenRoot;                      ///< --golden-root with its placeholders expanded
    std::string acceptAll;                       ///< the command accepting every failing scene; empty: none
    std::string markdown;                        ///< the Markdown summary
    bool reportWritten = false;                  ///< index.html, junit.xml and report.json
    /// What could not be written (report, report.json, summary), in order; each fails the check.
    std::vector<std::string> failures;
};

/// Checks the request's scenes, one GL context for all of them. Never throws
/// for bad input or a failure of a scene: the result says it.
SuiteResult checkSuite(const SuiteRequest& request, SuiteEvents* events = nullptr);

}  // namespace versor::suite
