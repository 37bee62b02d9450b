// versor check SCENE... --golden DIR | --golden-root ROOT: render the frames
// that have goldens and compare them, scene after scene in one process with
// one GL context; update goldens; write one report for the whole suite.
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "backend_option.hpp"
#include "commands.hpp"
#include "scene_input.hpp"
#include "tolerance_options.hpp"
#include "usable_cores.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/golden_root.hpp"
#include "versor/regression/report.hpp"
#include "versor/regression/report_record.hpp"
#include "versor/regression/suite.hpp"
#include "versor/pictures/check_sheet.hpp"
#include "versor/base/content_hash.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/shell_word.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/sequence/frames.hpp"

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
    // DIR/report.json: the run as `versor accept` and `versor report merge` read it.
    // `goldenRoot` is --golden-root with its placeholders expanded: where the goldens are.
    const auto writeRecord = [o](const std::string& directory, const std::string& goldenRoot, std::size_t suiteSize,
                                 const std::vector<regression::SceneCheck>& results,
                                 std::vector<regression::SceneRecord> records) -> std::optional<std::string> {
        regression::ReportRecord r;
        r.versor = std::string("versor ") + VERSOR_VERSION;
        r.goldenRoot = goldenRoot;
        r.golden = o->golden;
        r.pattern = o->pattern;
        r.shard = o->shard;
        r.suiteSize = suiteSize;
        r.allowRead = o->input.allowRead;
        r.animation = o->input.animation;
        r.camera = o->input.camera;
        r.fps = o->input.fps;
        r.backend = o->backend;
        r.framesOption = o->frames;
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
            base::replaceFile(fs::path(directory) / regression::kReportRecordName, regression::reportRecordJson(r, directory)));
    };
    return {cmd, [o, writeRecord]() {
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
        const regression::UpdateMode update = updateWords->mode;
        const bool removeObsolete = updateWords->removeObsolete;
        std::optional<io::CheckPolicy> policy;
        if (!o->policy.empty()) {
            base::Diagnostics diagnostics;
            policy = io::loadCheckPolicy(o->policy, diagnostics);
            for (const base::Diagnostic& d : diagnostics.all()) std::cerr << base::format(d) << "\n";
            if (!policy) return int(kBadInput);
        }
        const double maxIgnored = o->maxIgnored.value_or(regression::kDefaultMaxIgnored);
        const bool suite = !o->goldenRoot.empty();
        if (!o->report.empty())  // one folder for every scene: checked before any is drawn
            if (const base::Status prepared = base::prepareOutputFolder(o->report, "report folder"); !prepared) {
                const bool badPath = prepared.error().isBadInput();
                std::cerr << "versor check: " << (badPath ? "" : "error: ") << prepared.error().message << "\n";
                return int(badPath ? kBadInput : kSystemFailure);
            }
        if (suite && !o->report.empty()) {
            // The report shows this run: the frames of scenes an earlier run
            // checked into the same folder go (a symlink there goes, not its target).
            std::error_code ec;
            fs::remove_all(fs::path(o->report) / "scenes", ec);
            if (ec) {
                std::cerr << "versor check: error: cannot clear " << shown((fs::path(o->report) / "scenes").string()) << ": "
                          << ec.message() << "\n";
                return int(kSystemFailure);
            }
        }
        std::signal(SIGXFSZ, SIG_IGN);  // a file size limit fails the write (EFBIG), which is reported

        // One context for every scene, made when the first scene is drawn.
        std::unique_ptr<render::GlContext> context;
        // --golden-root's placeholders name the GL that draws: known once its
        // context exists, so it is made first. The accept commands keep them.
        std::string goldenRoot = o->goldenRoot;
        if (rootTemplate->hasPlaceholders()) {
            try {
                limitLlvmpipeThreads();
                context = render::createOffscreenContext(*backend);
            } catch (const base::UnsupportedRequest& e) {
                std::cerr << "versor check: " << e.what() << "\n";
                return int(kBadInput);
            } catch (const std::exception& e) {
                std::cerr << "versor check: error: " << e.what() << "\n";
                return int(kSystemFailure);
            }
            const render::GlContextInfo& gl = context->info();
            goldenRoot = rootTemplate->expand({gl.backend, gl.renderer, gl.version});
            if (!o->quiet) std::cout << "golden root " << shown(o->goldenRoot) << ": " << shown(goldenRoot) << "\n";
        }
        std::vector<regression::SceneCheck> results;
        // What report.json records of each scene beyond its SceneCheck, one per result.
        std::vector<regression::SceneRecord> records;
        std::set<std::string> names;
        int status = kSuccess;
        const auto worse = [&](int s) {
            // System failure over bad input over differences.
            const auto rank = [](int x) { return x == kSystemFailure ? 3 : x == kBadInput ? 2 : x == kDiffer ? 1 : 0; };
            if (rank(s) > rank(status)) status = s;
        };
        // The command that accepts the frames of `files` as they are drawn now:
        // the same goldens, pattern, inputs and backend as this run.
        const regression::AcceptFacts acceptFacts{suite, suite ? o->goldenRoot : o->golden, o->pattern, o->input.allowRead,
                                                  o->input.animation, o->input.camera, o->input.fps, o->backend, o->frames};
        const auto acceptCommand = [&](const std::vector<std::string>& files, const std::string& updateOption) {
            return regression::acceptCommand(files, acceptFacts, updateOption);
        };
        // With a report, `versor accept` takes the frames it kept: nothing is drawn again.
        const auto acceptFromReport = [&](const std::string& sceneName) {
            return regression::acceptFromReportCommand(shown(o->report), shown(sceneName));
        };
        for (const std::string& path : scenes) {
            regression::SceneCheck result;
            result.file = path;
            result.name = fs::path(path).stem().string();
            regression::SceneRecord record;
            record.order = std::size_t(std::find(wholeSuite.begin(), wholeSuite.end(), path) - wholeSuite.begin());
            // `why` goes to stderr unless it is there already (a scene's own errors).
            const auto notChecked = [&](const std::string& why, int code, bool printed = false) {
                if (!printed) std::cerr << "versor check: " << (suite ? shown(path) + ": " : "") << why << "\n";
                std::cout << "scene " << shown(result.name) << ": NOT CHECKED: " << why << "\n";
                result.problem = why;
                worse(code);
                results.push_back(std::move(result));
                records.push_back(std::move(record));
            };
            base::Diagnostic loadError;
            const auto scene = loadSceneReporting(path, o->input, &loadError);
            if (!scene) {
                result.line = std::max<std::uint32_t>(1, loadError.where.line);
                notChecked(base::format(loadError), kBadInput, true);
                continue;
            }
            if (!names.insert(scene->name).second) {
                notChecked("another scene of the suite has the name " + scene->name + ", and so the same golden folder", kBadInput);
                continue;
            }
            const std::string goldens = suite ? (fs::path(goldenRoot) / scene->name).string() : o->golden;
            record.goldenFolder = goldens;
            if (!o->report.empty()) {
                // What `versor accept` compares before it copies: the scene file as it is now.
                const auto sceneHash = base::hashFile(path);
                if (sceneHash) record.sceneHash = *sceneHash;
            }
            regression::CheckRequest request;
            request.goldenDirectory = goldens;
            if (!o->report.empty()) request.reportDirectory = suite ? (fs::path(o->report) / "scenes" / scene->name).string() : o->report;
            request.update = update;
            request.removeObsolete = removeObsolete;
            request.allowObsolete = o->allowObsolete;
            request.maxIgnored = maxIgnored;
            if (policy) {
                request.policyMaxIgnored = policy->maxIgnored;
                const auto violations = io::policyViolations(*policy, scene->check);
                if (!violations.empty()) {
                    for (const base::Diagnostic& d : violations) std::cerr << base::format(d) << "\n";
                    result.line = std::max<std::uint32_t>(1, violations.front().where.line);
                    notChecked(base::format(violations.front()) +
                                   (violations.size() > 1 ? " (and " + std::to_string(violations.size() - 1) + " more)" : ""),
                               kBadInput, true);
                    continue;
                }
            }
            // Defaults, then the scene's [check] table, then the command line.
            const scene::CheckSettings& c = scene->check;
            request.tolerances = o->tolerances.over(regression::overridesOf(c).over({}));
            result.tolerances = request.tolerances;
            request.pixels = c;
            // Whether --pattern's format can be written is asked by the render,
            // once the GL has started (base::UnsupportedFormat).
            request.render.pattern = *pattern;
            request.render.size = {scene->output.width, scene->output.height, scene->output.samples};
            request.render.jobs = o->jobs > 0 ? o->jobs : int(usableCores());
            request.render.software = std::string("versor ") + VERSOR_VERSION;
            if (!o->frames.empty()) {
                auto frames = sequence::selectFrameList(o->frames, scene->output.frameCount);
                if (!frames) {
                    notChecked("--frames: " + frames.error().message, kBadInput);
                    continue;
                }
                request.frames = std::move(*frames);
            }
            if (frameShard) request.shard = *frameShard;
            std::error_code ec;
            // A golden folder that is not there fails each frame as "no golden"; one that is a file is bad input.
            // (With --update, the folder is prepared for writing, which says the same.)
            if (update == regression::UpdateMode::None && !removeObsolete && fs::exists(goldens, ec) && !fs::is_directory(goldens, ec)) {
                notChecked((suite ? "golden folder " : "--golden ") + shown(goldens) + ": a file, not a folder", kBadInput);
                continue;
            }
            result.acceptCommand = o->report.empty() ? acceptCommand({path}, "--update changed,obsolete") : acceptFromReport(scene->name);
            try {
                if (!context) {
                    limitLlvmpipeThreads();
                    context = render::createOffscreenContext(*backend);
                }
                request.render.context = context.get();
                // OpenImageIO (for frames that are not PNG, the report's
                // labelled sheets and a scene's label) loads on its own thread while the shaders
                // compile and the first frames are drawn; after the GL's
                // libraries, which glibc's loader would otherwise open only after it.
                if (!image::isPngExtension(pattern->extension().substr(1)) || !request.reportDirectory.empty() || scene->output.label)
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
            const regression::CheckOutcome& outcome = result.outcome;
            const std::string prefix = suite ? shown(scene->name) + " " : "";
            for (const regression::FrameCheck& f : outcome.frames) {
                const bool failed = !f.passed() && !f.updated;
                if (o->quiet && !failed) continue;
                std::cout << prefix << "frame " << f.frame << ": " << regression::frameMessage(f, request.tolerances);
                if (f.updated) std::cout << " (golden written)";
                std::cout << "\n";
            }
            if (!o->quiet) {
                for (const std::string& w : outcome.written) std::cout << "wrote " << w << "\n";
                for (const std::string& r : outcome.removed) std::cout << "removed obsolete golden " << r << "\n";
                if (outcome.manifestWritten)
                    std::cout << "recorded the goldens in " << shown((fs::path(goldens) / regression::kGoldenManifestName).string()) << "\n";
            }
            for (const std::string& p : outcome.recordProblems) std::cout << prefix << "FAIL: " << p << "\n";
            const std::vector<std::string> obsoleteFailing = outcome.obsoleteFailing();
            for (const std::string& g : obsoleteFailing)
                std::cout << prefix << "FAIL: obsolete golden (no frame the scene compares uses it; --update obsolete removes it, "
                                       "--allow-obsolete lets it be): "
                          << g << "\n";
            if (outcome.obsoleteAllowed && !o->quiet)
                for (const std::string& g : outcome.obsolete) std::cout << prefix << "obsolete golden (allowed): " << g << "\n";
            // A golden that is no image is fixed where it came from (git lfs pull), never accepted over.
            if (outcome.anyGoldenUnreadable()) {
                worse(kBadInput);
                result.acceptCommand.clear();
            }
            if (!result.passed()) {
                if (!result.acceptCommand.empty())
                    std::cout << prefix << "to accept this scene's frames as they are now: " << result.acceptCommand << "\n";
                if (const auto note = outcome.environmentNote()) std::cout << prefix << "note: " << *note << "\n";
                worse(kDiffer);
                if (!request.reportDirectory.empty()) {
                    std::vector<pictures::FrameFile> drawn;
                    for (const regression::FrameCheck& f : outcome.frames) drawn.push_back({f.actualPath, f.frame});
                    if (auto sheet = pictures::writeCheckSheet(drawn, request.reportDirectory)) result.sheetPath = std::move(*sheet);
                    else std::cerr << "versor check: " << prefix << "no contact sheet in the report: " << sheet.error().message << "\n";
                }
            }
            record.stamp = result.outcome.stamp;
            results.push_back(std::move(result));
            records.push_back(std::move(record));
        }
        context.reset();

        // Golden folders whose scene is gone (deleted or renamed): when versor
        // listed the suite itself, and in one shard only.
        if (suite && expanded->enumerated && firstShard) {
            std::set<std::string> sceneNames = names;
            for (const std::string& file : wholeSuite) sceneNames.insert(fs::path(file).stem().string());
            std::size_t orphans = 0;
            for (const std::string& folder : regression::goldenFoldersWithoutScene(goldenRoot, sceneNames, pattern->extension())) {
                regression::SceneCheck orphan;
                orphan.name = fs::path(folder).filename().string();
                orphan.file = folder;
                orphan.orphanFolder = true;
                orphan.outcome.obsolete = {shown(folder)};
                orphan.outcome.obsoleteAllowed = o->allowObsolete;
                orphan.acceptCommand = "rm -r " + base::shellPathWord(shown(folder));
                if (o->allowObsolete) {
                    if (!o->quiet) std::cout << "golden folder with no scene in the suite (allowed): " << shown(folder) << "\n";
                } else {
                    std::cout << "FAIL: golden folder with no scene in the suite (its scene was deleted or renamed?): " << shown(folder)
                              << "\nto accept its removal: " << orphan.acceptCommand << " (or pass --allow-obsolete)\n";
                    worse(kDiffer);
                }
                results.push_back(std::move(orphan));
                regression::SceneRecord record;
                record.order = wholeSuite.size() + orphans++;  // after every scene, in the order found
                records.push_back(std::move(record));
            }
        }
        std::vector<std::string> failingFiles;
        for (const regression::SceneCheck& r : results)
            if (!r.passed() && r.problem.empty() && !r.orphanFolder && !r.acceptCommand.empty()) failingFiles.push_back(r.file);
        const std::string acceptAll = failingFiles.empty()   ? ""
                                      : o->report.empty() ? acceptCommand(failingFiles, "--update changed,obsolete")
                                                          : acceptFromReport("");
        if (failingFiles.size() > 1) std::cout << "to accept every failing scene as drawn now: " << acceptAll << "\n";

        std::size_t frames = 0, failing = 0, failingScenes = 0;
        for (const regression::SceneCheck& r : results) {
            frames += r.outcome.frames.size();
            failing += r.failing();
            failingScenes += r.passed() ? 0 : 1;
        }
        if (!o->report.empty()) {
            if (auto problem = regression::writeReports(o->report, results, acceptAll, *reportImages)) {
                std::cerr << "versor check: error: " << *problem << "\n";
                worse(kSystemFailure);
            } else if (auto recordProblem = writeRecord(o->report, goldenRoot, wholeSuite.size(), results, std::move(records))) {
                std::cerr << "versor check: error: " << *recordProblem << "\n";
                worse(kSystemFailure);
            } else if (!o->quiet) {
                std::cout << "report: " << o->report << "/index.html, " << o->report << "/junit.xml, " << o->report << "/"
                          << regression::kReportRecordName << "\n";
            }
        }
        const char* actions = std::getenv("GITHUB_ACTIONS");
        const bool github = actions && std::string_view(actions) == "true";
        if (github || !o->summary.empty()) {
            const std::string markdown = regression::markdownSummary(results, acceptAll);
            if (!o->summary.empty())
                if (const base::Status written = base::replaceFile(o->summary, markdown); !written) {
                    std::cerr << "versor check: error: --summary: " << written.error().message << "\n";
                    worse(kSystemFailure);
                }
            const char* stepSummary = github ? std::getenv("GITHUB_STEP_SUMMARY") : nullptr;
            if (stepSummary && *stepSummary)
                if (auto problem = appendToFile(stepSummary, markdown)) {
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
        if (suite || results.size() != 1)
            std::cout << ", " << results.size() - failingScenes << " of " << results.size() << " scenes pass";
        std::cout << "\n";
        return status;
    }};
}

}  // namespace versor::cli
