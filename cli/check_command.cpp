// versor check SCENE... --golden DIR | --golden-root ROOT: render the frames
// that have goldens and compare them, scene after scene in one process with
// one GL context; update goldens; write one report for the whole suite. The
// check itself is suite::checkSuite, which versor.check runs too: this file
// reads the options and prints what the check reports as it goes.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "backend_option.hpp"
#include "commands.hpp"
#include "scene_input.hpp"
#include "tolerance_options.hpp"
#include "usable_cores.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/golden_root.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/report_record.hpp"
#include "versor/regression/suite.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/suite/suite_check.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }

/// Shard `shard` of the scenes of a suite.
std::vector<std::string> shardOf(const std::vector<std::string>& scenes, sequence::Shard shard) {
    const auto [begin, end] = sequence::shardBounds(scenes.size(), shard);
    return {scenes.begin() + std::ptrdiff_t(begin), scenes.begin() + std::ptrdiff_t(end)};
}

/// Appends `text` to the file at `path` through base::replaceFile: what was
/// there, then the new text, renamed into place.
std::optional<std::string> appendToFile(const std::string& path, const std::string& text) {
    std::string before;
    std::error_code ec;
    if (fs::exists(path, ec)) {
        const auto bytes = base::readWholeFile(path, 64 << 20);
        if (!bytes) return "cannot read " + shown(path) + ": " + bytes.error().message;
        before = *bytes;
    }
    return base::failureMessage(base::replaceFile(path, before + text));
}

/// `versor check`'s lines, as each scene is checked.
class PrintedEvents : public suite::SuiteEvents {
public:
    PrintedEvents(bool quiet, bool rooted, std::string goldenRoot) : quiet_(quiet), suite_(rooted), goldenRoot_(std::move(goldenRoot)) {}

    void beforeFirstContext() override { limitLlvmpipeThreads(); }
    void goldenRootExpanded(const std::string& expanded) override {
        if (!quiet_) std::cout << "golden root " << shown(goldenRoot_) << ": " << shown(expanded) << "\n";
    }
    void sceneLoaded(const std::string& path, const base::Diagnostics& diagnostics, bool failed) override {
        diagnostics.print(std::cerr);
        if (failed) std::cerr << diagnostics.errorSummary(path) << "\n";
    }
    void policyViolated(const std::vector<base::Diagnostic>& violations) override {
        for (const base::Diagnostic& d : violations) std::cerr << base::format(d) << "\n";
    }
    // The reason goes to stderr unless it is there already (a scene's own errors).
    void notChecked(const regression::SceneCheck& scene, const std::string& path, bool reported) override {
        if (!reported) std::cerr << "versor check: " << (suite_ ? shown(path) + ": " : "") << scene.problem << "\n";
        std::cout << "scene " << shown(scene.name) << ": NOT CHECKED: " << scene.problem << "\n";
    }
    void checked(const regression::SceneCheck& result, const std::string& name, const std::string& goldens) override {
        const regression::CheckOutcome& outcome = result.outcome;
        const std::string prefix = this->prefix(name);
        for (const regression::FrameCheck& f : outcome.frames) {
            const bool failed = !f.passed() && !f.updated;
            if (quiet_ && !failed) continue;
            std::cout << prefix << "frame " << f.frame << ": " << regression::frameMessage(f, result.tolerances);
            if (f.updated) std::cout << " (golden written)";
            std::cout << "\n";
        }
        if (!quiet_) {
            for (const std::string& w : outcome.written) std::cout << "wrote " << w << "\n";
            for (const std::string& r : outcome.removed) std::cout << "removed obsolete golden " << r << "\n";
            if (outcome.manifestWritten)
                std::cout << "recorded the goldens in " << shown((fs::path(goldens) / regression::kGoldenManifestName).string()) << "\n";
        }
        for (const std::string& p : outcome.recordProblems) std::cout << prefix << "FAIL: " << p << "\n";
        for (const std::string& g : outcome.obsoleteFailing())
            std::cout << prefix << "FAIL: obsolete golden (no frame the scene compares uses it; --update obsolete removes it, "
                                   "--allow-obsolete lets it be): "
                      << g << "\n";
        if (outcome.obsoleteAllowed && !quiet_)
            for (const std::string& g : outcome.obsolete) std::cout << prefix << "obsolete golden (allowed): " << g << "\n";
        if (!result.passed()) {
            if (!result.acceptCommand.empty())
                std::cout << prefix << "to accept this scene's frames as they are now: " << result.acceptCommand << "\n";
            if (const auto note = outcome.environmentNote()) std::cout << prefix << "note: " << *note << "\n";
        }
    }
    void noSheet(const std::string& name, const std::string& why) override {
        std::cerr << "versor check: " << prefix(name) << "no contact sheet in the report: " << why << "\n";
    }
    void orphanFolder(const regression::SceneCheck& orphan) override {
        if (orphan.outcome.obsoleteAllowed) {
            if (!quiet_) std::cout << "golden folder with no scene in the suite (allowed): " << shown(orphan.file) << "\n";
        } else {
            std::cout << "FAIL: golden folder with no scene in the suite (its scene was deleted or renamed?): " << shown(orphan.file)
                      << "\nto accept its removal: " << orphan.acceptCommand << " (or pass --allow-obsolete)\n";
        }
    }

private:
    std::string prefix(const std::string& name) const { return suite_ ? shown(name) + " " : ""; }
    bool quiet_, suite_;
    std::string goldenRoot_;
};
}  // namespace

Command addCheckCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> scenes;
        std::string golden, goldenRoot, frames, report, update, shard, summary, pattern = "frame_####.png", backend, policy;
        std::string reportImages = "failed";
        int jobs = 0;
        bool quiet = false, allowObsolete = false;
        std::optional<double> maxIgnored;
        regression::ToleranceOverrides tolerances;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Render frames and compare them with golden images");
    cmd->add_option("scenes", o->scenes,
                    "Scene files (TOML, glTF, GLB), folders of them (every scene file in it) or globs")->required();
    cmd->add_option("--golden", o->golden, "Folder of golden frames (for exactly one scene)");
    cmd->add_option("--golden-root", o->goldenRoot, "Folder of golden folders: those of scene S are in ROOT/S; {backend}, {renderer} and {mesa} in it "
                    "name the GL that draws (goldens/{renderer}), to keep each platform's goldens apart");
    cmd->add_option("--frames", o->frames,
                    "Narrow the frames checked: N, A-B, A-B:STEP or a list of them (default: every frame the scene compares, "
                    "all of them or its [check] frames)");
    cmd->add_option("--report", o->report, "Write one HTML report and one JUnit XML for all scenes into this folder");
    cmd->add_option("--report-images", o->reportImages,
                    "Which frames the HTML report embeds at full size: failed (passing ones as thumbnails linking to their "
                    "files beside the report) or all")
        ->capture_default_str();
    cmd->add_option("--summary", o->summary, "Write a Markdown summary of the check into this file");
    cmd->add_option("--update", o->update,
                    "Write goldens and record them in the folder's manifest: missing (new ones only), changed (failing "
                    "ones), all (every checked frame, and remove obsolete goldens), obsolete (remove goldens no compared "
                    "frame uses); two may be joined: missing,obsolete");
    cmd->add_flag("--allow-obsolete", o->allowObsolete,
                  "Report goldens no compared frame uses, and golden folders without a scene, without failing");
    addMetricOption(*cmd, scene::kMaxIgnored, o->maxIgnored)
        ->description(metricHelp(scene::kMaxIgnored) + "; a frame comparing no pixel always fails");
    cmd->add_option("--policy", o->policy,
                    "A TOML file of the loosest tolerances and the largest ignored share any scene may ask for "
                    "(a scene asking for more is bad input)");
    cmd->add_option("--shard", o->shard, "Check only part K/N (K from 0), for N machines: of the scenes, or of one scene's frames");
    cmd->add_option("--pattern", o->pattern, "File names of the frames")->capture_default_str();
    cmd->add_option("--jobs", o->jobs, "Encoder threads (default: the cores this process may use, affinity and CPU quota counted)")->check(CLI::Range(1, 256));
    cmd->add_flag("-q,--quiet", o->quiet, "Print only failures and the final line");
    addBackendOption(*cmd, o->backend);
    addToleranceOptions(*cmd, o->tolerances);
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() {
        const auto expanded = regression::expandScenes(o->scenes);
        if (!expanded) {
            std::cerr << "versor check: " << expanded.error().message << "\n";
            return base::exitStatusOf(expanded.error().kind);
        }
        std::vector<std::string> scenes = expanded->scenes;
        const std::vector<std::string> wholeSuite = scenes;
        if (o->golden.empty() == o->goldenRoot.empty()) {
            std::cerr << "versor check: give either --golden DIR (one scene) or --golden-root ROOT (any number of scenes)\n";
            return int(kBadInput);
        }
        const auto rootTemplate = regression::GoldenRootTemplate::parse(o->goldenRoot);
        if (!rootTemplate) {
            std::cerr << "versor check: " << rootTemplate.error().message << "\n";
            return int(kBadInput);
        }
        const auto reportImages = regression::parseReportImages(o->reportImages);
        if (!reportImages) {
            std::cerr << "versor check: --report-images: expected failed or all, found \"" << shown(o->reportImages) << "\"\n";
            return int(kBadInput);
        }
        if (!o->golden.empty() && scenes.size() != 1) {
            std::cerr << "versor check: --golden is the folder of one scene, and " << scenes.size()
                      << " were given: use --golden-root ROOT for ROOT/<scene>/\n";
            return int(kBadInput);
        }
        // With several scenes a shard takes some of them; with one, some of its frames.
        std::optional<sequence::Shard> frameShard;
        bool firstShard = true;
        if (!o->shard.empty()) {
            const auto shard = sequence::parseShard(o->shard);
            if (!shard) {
                std::cerr << "versor check: --shard: " << shard.error().message << "\n";
                return int(kBadInput);
            }
            firstShard = shard->index == 0;
            if (scenes.size() > 1) {
                scenes = shardOf(scenes, *shard);
                if (!o->quiet)
                    std::cout << "shard " << o->shard << ": " << scenes.size() << (scenes.size() == 1 ? " scene\n" : " scenes\n");
            } else {
                frameShard = *shard;
            }
        }
        const auto pattern = sequence::FramePattern::parse(o->pattern);
        if (!pattern) {
            std::cerr << "versor check: --pattern: " << pattern.error().message << "\n";
            return int(kBadInput);
        }
        const auto backend = chooseBackend(o->backend);
        if (!backend) {
            std::cerr << "versor check: " << backend.error().message << "\n";
            return int(kBadInput);
        }
        const auto updateWords = regression::parseUpdateWords(o->update);
        if (!updateWords) {
            std::cerr << "versor check: --update: " << updateWords.error().message << "\n";
            return int(kBadInput);
        }
        std::optional<io::CheckPolicy> policy;
        if (!o->policy.empty()) {
            base::Diagnostics diagnostics;
            policy = io::loadCheckPolicy(o->policy, diagnostics);
            for (const base::Diagnostic& d : diagnostics.all()) std::cerr << base::format(d) << "\n";
            if (!policy) return int(kBadInput);
        }
        const bool rooted = !o->goldenRoot.empty();
        std::signal(SIGXFSZ, SIG_IGN);  // a file size limit fails the write (EFBIG), which is reported

        suite::SuiteRequest request;
        for (const std::string& path : scenes) request.scenes.push_back({path, nullptr});
        request.wholeSuite = wholeSuite;
        request.enumerated = expanded->enumerated;
        request.golden = o->golden;
        request.goldenRoot = o->goldenRoot;
        request.report = o->report;
        request.reportImages = *reportImages;
        request.summary = o->summary;
        request.frames = o->frames;
        request.shard = o->shard;
        request.frameShard = frameShard;
        request.firstShard = firstShard;
        request.update = *updateWords;
        request.allowObsolete = o->allowObsolete;
        request.tolerances.overrides = o->tolerances;
        request.tolerances.maxIgnored = o->maxIgnored.value_or(regression::kDefaultMaxIgnored);
        request.tolerances.policy = std::move(policy);
        request.pattern = o->pattern;
        request.jobs = o->jobs > 0 ? o->jobs : int(usableCores());
        request.backend = *backend;
        request.backendName = o->backend;
        request.input = {o->input.allowRead, o->input.animation, o->input.camera, o->input.fps};
        request.software = std::string("versor ") + VERSOR_VERSION;
        request.preloadImageLibrary = true;
        PrintedEvents events(o->quiet, rooted, o->goldenRoot);
        const suite::SuiteResult run = suite::checkSuite(request, &events);
        if (!run.stopped.empty()) {
            std::cerr << "versor check: " << (run.status == suite::kSystemFailure ? "error: " : "") << run.stopped << "\n";
            return run.status;
        }
        int status = run.status;
        const std::vector<regression::SceneCheck>& results = run.scenes;
        const std::string& acceptAll = run.acceptAll;
        std::size_t failingFiles = 0;
        for (const regression::SceneCheck& r : results)
            if (!r.passed() && r.problem.empty() && !r.orphanFolder && !r.acceptCommand.empty()) ++failingFiles;
        if (failingFiles > 1) std::cout << "to accept every failing scene as drawn now: " << acceptAll << "\n";

        std::size_t frames = 0, failing = 0, failingScenes = 0;
        for (const regression::SceneCheck& r : results) {
            frames += r.outcome.frames.size();
            failing += r.failing();
            failingScenes += r.passed() ? 0 : 1;
        }
        if (run.reportWritten && !o->quiet)
            std::cout << "report: " << o->report << "/index.html, " << o->report << "/junit.xml, " << o->report << "/"
                      << regression::kReportRecordName << "\n";
        for (const std::string& failure : run.failures) std::cerr << "versor check: error: " << failure << "\n";
        const auto worse = [&](int s) {
            // System failure over bad input over differences.
            const auto rank = [](int x) { return x == kSystemFailure ? 3 : x == kBadInput ? 2 : x == kDiffer ? 1 : 0; };
            if (rank(s) > rank(status)) status = s;
        };
        const char* actions = std::getenv("GITHUB_ACTIONS");
        const bool github = actions && std::string_view(actions) == "true";
        if (github) {
            const char* stepSummary = std::getenv("GITHUB_STEP_SUMMARY");
            if (stepSummary && *stepSummary)
                if (auto problem = appendToFile(stepSummary, run.markdown)) {
                    std::cerr << "versor check: error: GITHUB_STEP_SUMMARY: " << *problem << "\n";
                    worse(kSystemFailure);
                }
        }
        if (github) {
            // Workflow commands: one annotation on each failing scene's file.
            // Their text may not hold line breaks, nor ',' or ':' in properties.
            const auto property = [](std::string s) {
                std::string out;
                for (const char c : base::printable(s, 1024))
                    out += c == '%' ? std::string("%25") : c == ',' ? std::string("%2C") : c == ':' ? std::string("%3A") : std::string(1, c);
                return out;
            };
            const auto data = [](std::string s) {
                std::string out;
                for (const char c : base::printable(s, 1024)) out += c == '%' ? std::string("%25") : std::string(1, c);
                return out;
            };
            for (const regression::SceneCheck& r : results) {
                if (r.passed()) continue;
                const std::string message = regression::failureSummary(r);
                std::cout << "::error file=" << property(r.file) << ",line=" << r.line << ",title=versor check " << property(r.name)
                          << "::" << data(message) << "\n";
            }
        }
        std::cout << "versor check: " << frames - failing << " of " << frames << " frames pass";
        if (rooted || results.size() != 1)
            std::cout << ", " << results.size() - failingScenes << " of " << results.size() << " scenes pass";
        std::cout << "\n";
        return status;
    }};
}

}  // namespace versor::cli
