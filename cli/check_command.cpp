// versor check SCENE... --golden DIR | --golden-root ROOT: render the frames
// that have goldens and compare them, scene after scene in one process with
// one GL context; update goldens; write one report for the whole suite.
#include <glob.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>

#include "backend_option.hpp"
#include "commands.hpp"
#include "report_sheet.hpp"
#include "scene_input.hpp"
#include "tolerance_options.hpp"
#include "usable_cores.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "shell_word.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/golden_manifest.hpp"
#include "versor/regression/report.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/io/check_policy.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return base::printable(s, 4096); }

/// Whether `path` names a file of a scene format versor reads (TOML, glTF,
/// GLB), whatever the case of its extension.
bool isSceneFile(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".toml" || ext == ".gltf" || ext == ".glb";
}

struct Suite {
    std::vector<std::string> scenes;
    /// versor listed the scenes itself (a folder or a glob was given), so the
    /// suite is the whole of it and a golden folder without a scene is obsolete.
    bool enumerated = false;
};

/// The scene files named by the arguments: a folder gives its scene files
/// (every format versor reads, any case), a glob its matches (folders among
/// them skipped with a note), both sorted; anything else is taken as a file.
/// Fails (bad input: the arguments are the user's to fix, a folder that
/// cannot be listed too) when a folder holds no scene or a glob matches nothing.
base::Result<Suite> expandScenes(const std::vector<std::string>& arguments) {
    Suite suite;
    for (const std::string& a : arguments) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (fs::directory_iterator it(a, ec), end; !ec && it != end; it.increment(ec)) {
                std::error_code typeError;
                if (isSceneFile(it->path()) && !it->is_directory(typeError)) found.push_back(it->path().string());
            }
            if (ec) return base::Error::badInput(shown(a) + ": cannot list the folder: " + ec.message());
            if (found.empty()) return base::Error::badInput(shown(a) + ": a folder with no scene (*.toml, *.gltf, *.glb) in it");
            std::sort(found.begin(), found.end());
            suite.scenes.insert(suite.scenes.end(), found.begin(), found.end());
            suite.enumerated = true;
        } else if (a.find_first_of("*?[") != std::string::npos && !fs::exists(a, ec)) {
            glob_t matches{};
            const int status = ::glob(a.c_str(), 0, nullptr, &matches);  // glob sorts its matches
            std::size_t taken = 0;
            if (status == 0)
                for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
                    std::error_code typeError;
                    if (fs::is_directory(matches.gl_pathv[i], typeError)) {
                        std::cout << "note: " << shown(matches.gl_pathv[i]) << " matches " << shown(a) << " but is a folder: skipped\n";
                        continue;
                    }
                    suite.scenes.emplace_back(matches.gl_pathv[i]);
                    ++taken;
                }
            globfree(&matches);
            if (status != 0 || taken == 0) return base::Error::badInput(shown(a) + ": no scene matches the pattern");
            suite.enumerated = true;
        } else {
            suite.scenes.push_back(a);
        }
    }
    return suite;
}

/// Golden folders under `root` (folders holding a golden manifest or files
/// with the pattern's extension) whose name is no scene's of the suite.
std::vector<std::string> goldenFoldersWithoutScene(const fs::path& root, const std::set<std::string>& sceneNames,
                                                   const std::string& extension) {
    std::vector<std::string> orphans;
    std::error_code ec;
    for (fs::directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
        std::error_code typeError;
        if (!it->is_directory(typeError) || it->is_symlink(typeError)) continue;
        const std::string name = it->path().filename().string();
        if (sceneNames.count(name)) continue;
        bool goldens = false;
        std::error_code inner;
        for (fs::directory_iterator g(it->path(), inner), gend; !inner && g != gend && !goldens; g.increment(inner)) {
            std::string ext = g->path().extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            goldens = ext == extension || g->path().filename() == regression::kGoldenManifestName;
        }
        if (goldens) orphans.push_back(it->path().string());
    }
    std::sort(orphans.begin(), orphans.end());
    return orphans;
}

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
    cmd->add_option("--golden-root", o->goldenRoot, "Folder of golden folders: those of scene S are in ROOT/S");
    cmd->add_option("--frames", o->frames,
                    "Narrow the frames checked: N, A-B, A-B:STEP or a list of them (default: every frame the scene compares, "
                    "all of them or its [check] frames)");
    cmd->add_option("--report", o->report, "Write one HTML report and one JUnit XML for all scenes into this folder");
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
        const auto expanded = expandScenes(o->scenes);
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
        regression::UpdateMode update = regression::UpdateMode::None;
        bool removeObsolete = false;
        for (std::size_t start = 0; !o->update.empty() && start <= o->update.size();) {
            const std::size_t comma = std::min(o->update.find(',', start), o->update.size());
            const std::string word = o->update.substr(start, comma - start);
            start = comma + 1;
            const auto mode = word == "missing" ? regression::UpdateMode::Missing
                              : word == "changed" ? regression::UpdateMode::Changed
                              : word == "all"     ? regression::UpdateMode::All
                                                  : regression::UpdateMode::None;
            if (word == "obsolete" || word == "all") removeObsolete = true;
            if (mode == regression::UpdateMode::None && word != "obsolete") {
                std::cerr << "versor check: --update: expected missing, changed, all or obsolete (two joined by a comma), found \""
                          << shown(o->update) << "\"\n";
                return int(kBadInput);
            }
            if (mode != regression::UpdateMode::None && update != regression::UpdateMode::None && mode != update) {
                std::cerr << "versor check: --update: give one of missing, changed and all, found \"" << shown(o->update) << "\"\n";
                return int(kBadInput);
            }
            if (mode != regression::UpdateMode::None) update = mode;
        }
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
        std::vector<regression::SceneCheck> results;
        std::set<std::string> names;
        int status = kSuccess;
        const auto worse = [&](int s) {
            // System failure over bad input over differences.
            const auto rank = [](int x) { return x == kSystemFailure ? 3 : x == kBadInput ? 2 : x == kDiffer ? 1 : 0; };
            if (rank(s) > rank(status)) status = s;
        };
        // The command that accepts the frames of `files` as they are drawn now:
        // the same goldens, pattern, inputs and backend as this run.
        const auto acceptCommand = [&](const std::vector<std::string>& files, const std::string& updateOption) {
            std::string command = "versor check";
            for (const std::string& f : files) command += " " + shellPathWord(shown(f));
            command += suite ? " --golden-root " + shellPathWord(shown(o->goldenRoot)) : " --golden " + shellPathWord(shown(o->golden));
            if (o->pattern != "frame_####.png") command += " " + shellWord("--pattern=" + shown(o->pattern));
            for (const std::string& dir : o->input.allowRead) command += " --allow-read " + shellPathWord(shown(dir));
            if (!o->input.animation.empty()) command += " " + shellWord("--animation=" + shown(o->input.animation));
            if (!o->input.camera.empty()) command += " " + shellWord("--camera=" + shown(o->input.camera));
            if (o->input.fps) command += " --fps " + base::roundTripText(*o->input.fps);  // the rate as given, to the last bit
            if (!o->backend.empty()) command += " " + shellWord("--backend=" + shown(o->backend));
            if (!o->frames.empty()) command += " " + shellWord("--frames=" + shown(o->frames));
            return command + " " + updateOption;
        };
        for (const std::string& path : scenes) {
            regression::SceneCheck result;
            result.file = path;
            result.name = fs::path(path).stem().string();
            // `why` goes to stderr unless it is there already (a scene's own errors).
            const auto notChecked = [&](const std::string& why, int code, bool printed = false) {
                if (!printed) std::cerr << "versor check: " << (suite ? shown(path) + ": " : "") << why << "\n";
                std::cout << "scene " << shown(result.name) << ": NOT CHECKED: " << why << "\n";
                result.problem = why;
                worse(code);
                results.push_back(std::move(result));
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
            const std::string goldens = suite ? (fs::path(o->goldenRoot) / scene->name).string() : o->golden;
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
            result.acceptCommand = acceptCommand({path}, "--update changed,obsolete");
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
                    if (auto sheet = writeReportSheet(outcome, request.reportDirectory)) result.sheetPath = std::move(*sheet);
                    else std::cerr << "versor check: " << prefix << "no contact sheet in the report: " << sheet.error().message << "\n";
                }
            }
            results.push_back(std::move(result));
        }
        context.reset();

        // Golden folders whose scene is gone (deleted or renamed): when versor
        // listed the suite itself, and in one shard only.
        if (suite && expanded->enumerated && firstShard) {
            std::set<std::string> sceneNames = names;
            for (const std::string& file : wholeSuite) sceneNames.insert(fs::path(file).stem().string());
            for (const std::string& folder : goldenFoldersWithoutScene(o->goldenRoot, sceneNames, pattern->extension())) {
                regression::SceneCheck orphan;
                orphan.name = fs::path(folder).filename().string();
                orphan.file = folder;
                orphan.orphanFolder = true;
                orphan.outcome.obsolete = {shown(folder)};
                orphan.outcome.obsoleteAllowed = o->allowObsolete;
                orphan.acceptCommand = "rm -r " + shellPathWord(shown(folder));
                if (o->allowObsolete) {
                    if (!o->quiet) std::cout << "golden folder with no scene in the suite (allowed): " << shown(folder) << "\n";
                } else {
                    std::cout << "FAIL: golden folder with no scene in the suite (its scene was deleted or renamed?): " << shown(folder)
                              << "\nto accept its removal: " << orphan.acceptCommand << " (or pass --allow-obsolete)\n";
                    worse(kDiffer);
                }
                results.push_back(std::move(orphan));
            }
        }
        std::vector<std::string> failingFiles;
        for (const regression::SceneCheck& r : results)
            if (!r.passed() && r.problem.empty() && !r.orphanFolder && !r.acceptCommand.empty()) failingFiles.push_back(r.file);
        const std::string acceptAll = failingFiles.empty() ? "" : acceptCommand(failingFiles, "--update changed,obsolete");
        if (failingFiles.size() > 1) std::cout << "to accept every failing scene as drawn now: " << acceptAll << "\n";

        std::size_t frames = 0, failing = 0, failingScenes = 0;
        for (const regression::SceneCheck& r : results) {
            frames += r.outcome.frames.size();
            failing += r.failing();
            failingScenes += r.passed() ? 0 : 1;
        }
        if (!o->report.empty()) {
            if (auto problem = regression::writeReports(o->report, results, acceptAll)) {
                std::cerr << "versor check: error: " << *problem << "\n";
                worse(kSystemFailure);
            } else if (!o->quiet) {
                std::cout << "report: " << o->report << "/index.html, " << o->report << "/junit.xml\n";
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
