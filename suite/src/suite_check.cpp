#include "versor/suite/suite_check.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "versor/base/content_hash.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/shell_word.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/pictures/check_sheet.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/golden_root.hpp"
#include "versor/regression/report_record.hpp"

namespace versor::suite {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }

// DIR/report.json: the run as `versor accept` and `versor report merge` read it.
// `goldenRoot` is --golden-root with its placeholders expanded: where the goldens are.
std::optional<std::string> writeRecord(const SuiteRequest& q, const std::string& goldenRoot,
                                       const std::vector<regression::SceneCheck>& results,
                                       std::vector<regression::SceneRecord> records) {
    regression::ReportRecord r;
    r.versor = q.software;
    r.goldenRoot = goldenRoot;
    r.golden = q.golden;
    r.pattern = q.pattern;
    r.shard = q.shard;
    r.suiteSize = q.wholeSuite.size();
    r.allowRead = q.input.allowRead;
    r.animation = q.input.animation;
    r.camera = q.input.camera;
    r.fps = q.input.fps;
    r.backend = q.backendName;
    r.framesOption = q.frames;
    for (std::size_t i = 0; i < results.size() && i < records.size(); ++i) {
        regression::SceneRecord& s = records[i];
        s.check = results[i];
        if (!s.check.orphanFolder)
            for (const std::string& obsolete : s.check.outcome.obsolete) s.obsoleteNames.push_back(fs::path(obsolete).filename().string());
        // The bytes compared and kept: accept copies only an actual that is still
        // the one checked, and records a passing golden only if it is still the one compared.
        for (const regression::FrameCheck& f : s.check.outcome.frames) {
            regression::FrameRecord fr;
            std::error_code ec;
            if (!f.goldenMissing && fs::is_regular_file(fs::symlink_status(f.goldenPath, ec)))
                if (const auto hash = base::hashFile(f.goldenPath)) fr.goldenHash = *hash;
            if (!f.actualPath.empty() && fs::is_regular_file(fs::symlink_status(f.actualPath, ec)))
                if (const auto hash = base::hashFile(f.actualPath)) fr.actualHash = *hash;
            s.frames.push_back(std::move(fr));
        }
        r.scenes.push_back(std::move(s));
    }
    return base::failureMessage(
        base::replaceFile(fs::path(q.report) / regression::kReportRecordName, regression::reportRecordJson(r, q.report)));
}

// System failure over bad input over differences.
void worsen(int& status, int s) {
    const auto rank = [](int x) { return x == kSystemFailure ? 3 : x == kBadInput ? 2 : x == kDiffer ? 1 : 0; };
    if (rank(s) > rank(status)) status = s;
}

SuiteResult stop(int status, std::string why) {
    SuiteResult r;
    r.status = status;
    r.stopped = std::move(why);
    return r;
}
}  // namespace

SuiteResult checkSuite(const SuiteRequest& q, SuiteEvents* given) {
    SuiteEvents none;
    SuiteEvents& events = given ? *given : none;
    const bool suite = !q.goldenRoot.empty();
    const auto rootTemplate = regression::GoldenRootTemplate::parse(q.goldenRoot);
    if (!rootTemplate) return stop(kBadInput, rootTemplate.error().message);
    const auto pattern = sequence::FramePattern::parse(q.pattern);
    if (!pattern) return stop(kBadInput, "--pattern: " + pattern.error().message);
    if (!q.report.empty())  // one folder for every scene: checked before any is drawn
        if (const base::Status prepared = base::prepareOutputFolder(q.report, "report folder"); !prepared)
            return stop(prepared.error().isBadInput() ? kBadInput : kSystemFailure, prepared.error().message);
    if (suite && !q.report.empty() && q.wholeReport) {
        // The report shows this run: the frames of scenes an earlier run
        // checked into the same folder go (a symlink there goes, not its target).
        std::error_code ec;
        fs::remove_all(fs::path(q.report) / "scenes", ec);
        if (ec) return stop(kSystemFailure, "cannot clear " + shown((fs::path(q.report) / "scenes").string()) + ": " + ec.message());
    }

    SuiteResult out;
    // One context for every scene, made when the first scene is drawn.
    std::unique_ptr<render::GlContext> context;
    const auto makeContext = [&] {
        events.beforeFirstContext();
        context = render::createOffscreenContext(q.backend);
    };
    // --golden-root's placeholders name the GL that draws: known once its
    // context exists, so it is made first. The accept commands keep them.
    out.goldenRoot = q.goldenRoot;
    if (rootTemplate->hasPlaceholders()) {
        try {
            makeContext();
        } catch (const base::UnsupportedRequest& e) {
            return stop(kBadInput, e.what());
        } catch (const std::exception& e) {
            return stop(kSystemFailure, e.what());
        }
        const render::GlContextInfo& gl = context->info();
        out.goldenRoot = rootTemplate->expand({gl.backend, gl.renderer, gl.version});
        events.goldenRootExpanded(out.goldenRoot);
    }
    const std::string& goldenRoot = out.goldenRoot;
    std::vector<regression::SceneCheck>& results = out.scenes;
    // What report.json records of each scene beyond its SceneCheck, one per result.
    std::vector<regression::SceneRecord> records;
    std::set<std::string> names;
    int& status = out.status;
    // The command that accepts the frames of `files` as they are drawn now:
    // the same goldens, pattern, inputs and backend as this run.
    const regression::AcceptFacts acceptFacts{suite,           suite ? q.goldenRoot : q.golden, q.pattern, q.input.allowRead,
                                              q.input.animation, q.input.camera, q.input.fps, q.backendName, q.frames};
    const auto acceptCommand = [&](const std::vector<std::string>& files) {
        return regression::acceptCommand(files, acceptFacts, "--update changed,obsolete");
    };
    // With a report, `versor accept` takes the frames it kept: nothing is drawn again.
    const auto acceptFromReport = [&](const std::string& sceneName) {
        return regression::acceptFromReportCommand(shown(q.report), shown(sceneName));
    };
    for (const SuiteScene& entry : q.scenes) {
        std::optional<scene::Scene> loaded;
        const scene::Scene* scene = entry.built;
        const std::string path = scene ? scene->file : entry.path;
        regression::SceneCheck result;
        result.file = path;
        result.name = scene ? scene->name : fs::path(path).stem().string();
        regression::SceneRecord record;
        record.order = std::size_t(std::find(q.wholeSuite.begin(), q.wholeSuite.end(), path) - q.wholeSuite.begin());
        const auto notChecked = [&](const std::string& why, int code, bool reported = false) {
            result.problem = why;
            worsen(status, code);
            events.notChecked(result, path, reported);
            results.push_back(std::move(result));
            records.push_back(std::move(record));
        };
        if (!scene) {
            io::LoadResult load = io::loadSceneFile(path, q.input);
            events.sceneLoaded(path, load.diagnostics, !load.scene);
            if (!load.scene) {
                const base::Diagnostic first = load.diagnostics.firstError(path);
                result.line = std::max<std::uint32_t>(1, first.where.line);
                notChecked(base::format(first), kBadInput, true);
                continue;
            }
            loaded = std::move(load.scene);
            scene = &*loaded;
        }
        if (!names.insert(scene->name).second) {
            notChecked("another scene of the suite has the name " + scene->name + ", and so the same golden folder", kBadInput);
            continue;
        }
        const std::string goldens = suite ? (fs::path(goldenRoot) / scene->name).string() : q.golden;
        record.goldenFolder = goldens;
        if (!q.report.empty()) {
            // What `versor accept` compares before it copies: the scene file as it is now.
            const auto sceneHash = base::hashFile(path);
            if (sceneHash) record.sceneHash = *sceneHash;
        }
        regression::CheckRequest request;
        request.goldenDirectory = goldens;
        if (!q.report.empty()) request.reportDirectory = suite ? (fs::path(q.report) / "scenes" / scene->name).string() : q.report;
        request.update = q.update.mode;
        request.removeObsolete = q.update.removeObsolete;
        request.allowObsolete = q.allowObsolete;
        request.maxIgnored = q.tolerances.maxIgnored;
        if (q.tolerances.policy) {
            request.policyMaxIgnored = q.tolerances.policy->maxIgnored;
            const auto violations = io::policyViolations(*q.tolerances.policy, scene->check);
            if (!violations.empty()) {
                events.policyViolated(violations);
                result.line = std::max<std::uint32_t>(1, violations.front().where.line);
                notChecked(base::format(violations.front()) +
                               (violations.size() > 1 ? " (and " + std::to_string(violations.size() - 1) + " more)" : ""),
                           kBadInput, true);
                continue;
            }
        }
        // Defaults, then the scene's [check] table, then the caller's.
        const scene::CheckSettings& c = scene->check;
        request.tolerances = q.tolerances.overrides.over(regression::overridesOf(c).over({}));
        result.tolerances = request.tolerances;
        request.pixels = c;
        // Whether the pattern's format can be written is asked by the render,
        // once the GL has started (base::UnsupportedFormat).
        request.render.pattern = *pattern;
        request.render.size = {scene->output.width, scene->output.height, scene->output.samples};
        request.render.jobs = q.jobs;
        request.render.software = q.software;
        if (!q.frames.empty()) {
            auto frames = sequence::selectFrameList(q.frames, scene->output.frameCount);
            if (!frames) {
                notChecked("--frames: " + frames.error().message, kBadInput);
                continue;
            }
            request.frames = std::move(*frames);
        }
        if (q.frameShard) request.shard = *q.frameShard;
        std::error_code ec;
        // A golden folder that is not there fails each frame as "no golden"; one that is a file is bad input.
        // (With --update, the folder is prepared for writing, which says the same.)
        if (q.update.mode == regression::UpdateMode::None && !q.update.removeObsolete && fs::exists(goldens, ec) &&
            !fs::is_directory(goldens, ec)) {
            notChecked((suite ? "golden folder " : "--golden ") + shown(goldens) + ": a file, not a folder", kBadInput);
            continue;
        }
        // A scene built in code has no file the command could be given.
        if (!entry.built) result.acceptCommand = q.report.empty() ? acceptCommand({path}) : acceptFromReport(scene->name);
        try {
            if (!context) makeContext();
            request.render.context = context.get();
            // OpenImageIO (for frames that are not PNG, the report's
            // labelled sheets and a scene's label) loads on its own thread while the shaders
            // compile and the first frames are drawn; after the GL's
            // libraries, which glibc's loader would otherwise open only after it.
            if (q.preloadImageLibrary &&
                (!image::isPngExtension(pattern->extension().substr(1)) || !request.reportDirectory.empty() || scene->output.label))
                image::startLoadingImageLibrary();
            result.outcome = regression::runCheck(*scene, request);
        } catch (const base::UnsupportedFormat& e) {
            notChecked(std::string("--pattern: ") + e.what(), kBadInput);
            continue;
        } catch (const base::UnsupportedRequest& e) {
            notChecked(e.what(), kBadInput);
            continue;
        } catch (const std::exception& e) {  // SystemFailure, out of memory, or a failure nobody foresaw: still a message
            notChecked(std::string("error: ") + e.what(), kSystemFailure);
            continue;
        }
        // A golden that is no image is fixed where it came from (git lfs pull), never accepted over.
        if (result.outcome.anyGoldenUnreadable()) {
            worsen(status, kBadInput);
            result.acceptCommand.clear();
        }
        events.checked(result, scene->name, goldens);
        if (!result.passed()) {
            worsen(status, kDiffer);
            if (!request.reportDirectory.empty()) {
                std::vector<pictures::FrameFile> drawn;
                for (const regression::FrameCheck& f : result.outcome.frames) drawn.push_back({f.actualPath, f.frame});
                if (auto sheet = pictures::writeCheckSheet(drawn, request.reportDirectory)) result.sheetPath = std::move(*sheet);
                else events.noSheet(scene->name, sheet.error().message);
            }
        }
        record.stamp = result.outcome.stamp;
        results.push_back(std::move(result));
        records.push_back(std::move(record));
    }
    context.reset();

    // Golden folders whose scene is gone (deleted or renamed): when versor
    // listed the suite itself, and in one shard only.
    if (suite && q.enumerated && q.firstShard) {
        std::set<std::string> sceneNames = names;
        for (const std::string& file : q.wholeSuite) sceneNames.insert(fs::path(file).stem().string());
        std::size_t orphans = 0;
        for (const std::string& folder : regression::goldenFoldersWithoutScene(goldenRoot, sceneNames, pattern->extension())) {
            regression::SceneCheck orphan;
            orphan.name = fs::path(folder).filename().string();
            orphan.file = folder;
            orphan.orphanFolder = true;
            orphan.outcome.obsolete = {shown(folder)};
            orphan.outcome.obsoleteAllowed = q.allowObsolete;
            orphan.acceptCommand = "rm -r " + base::shellPathWord(shown(folder));
            if (!q.allowObsolete) worsen(status, kDiffer);
            events.orphanFolder(orphan);
            results.push_back(std::move(orphan));
            regression::SceneRecord record;
            record.order = q.wholeSuite.size() + orphans++;  // after every scene, in the order found
            records.push_back(std::move(record));
        }
    }
    std::vector<std::string> failingFiles;
    for (const regression::SceneCheck& r : results)
        if (!r.passed() && r.problem.empty() && !r.orphanFolder && !r.acceptCommand.empty()) failingFiles.push_back(r.file);
    out.acceptAll = failingFiles.empty() ? "" : q.report.empty() ? acceptCommand(failingFiles) : acceptFromReport("");

    if (!q.report.empty() && q.wholeReport) {
        if (auto problem = regression::writeReports(q.report, results, out.acceptAll, q.reportImages)) {
            out.failures.push_back(*problem);
            worsen(status, kSystemFailure);
        } else if (auto recordProblem = writeRecord(q, goldenRoot, results, std::move(records))) {
            out.failures.push_back(*recordProblem);
            worsen(status, kSystemFailure);
        } else {
            out.reportWritten = true;
        }
    }
    out.markdown = regression::markdownSummary(results, out.acceptAll);
    if (!q.summary.empty())
        if (const base::Status written = base::replaceFile(q.summary, out.markdown); !written) {
            out.failures.push_back("--summary: " + written.error().message);
            worsen(status, kSystemFailure);
        }
    return out;
}

}  // namespace versor::suite
