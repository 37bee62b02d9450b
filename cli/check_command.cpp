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
#include "versor/imaging/image_library.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/report.hpp"
#include "versor/render/render_error.hpp"
#include "versor/render/safe_files.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/scene/frames.hpp"

namespace versor::cli {

namespace {
namespace fs = std::filesystem;

std::string shown(const std::string& s) { return scene::printable(s, 4096); }

/// The scene files named by the arguments: a folder gives its *.toml files,
/// a glob its matches, both sorted; anything else is taken as a file. Empty,
/// with `error` set, when a folder holds no scene or a glob matches nothing.
std::optional<std::vector<std::string>> expandScenes(const std::vector<std::string>& arguments, std::string& error) {
    std::vector<std::string> scenes;
    for (const std::string& a : arguments) {
        std::error_code ec;
        if (fs::is_directory(a, ec)) {
            std::vector<std::string> found;
            for (fs::directory_iterator it(a, ec), end; !ec && it != end; it.increment(ec))
                if (it->path().extension() == ".toml") found.push_back(it->path().string());
            if (ec) {
                error = shown(a) + ": cannot list the folder: " + ec.message();
                return std::nullopt;
            }
            if (found.empty()) {
                error = shown(a) + ": a folder with no scene (*.toml) in it";
                return std::nullopt;
            }
            std::sort(found.begin(), found.end());
            scenes.insert(scenes.end(), found.begin(), found.end());
        } else if (a.find_first_of("*?[") != std::string::npos && !fs::exists(a, ec)) {
            glob_t matches{};
            const int status = ::glob(a.c_str(), 0, nullptr, &matches);  // glob sorts its matches
            if (status == 0)
                for (std::size_t i = 0; i < matches.gl_pathc; ++i) scenes.emplace_back(matches.gl_pathv[i]);
            globfree(&matches);
            if (status != 0) {
                error = shown(a) + ": no scene matches the pattern";
                return std::nullopt;
            }
        } else {
            scenes.push_back(a);
        }
    }
    return scenes;
}

/// Shard `shard` of the scenes of a suite.
std::vector<std::string> shardOf(const std::vector<std::string>& scenes, scene::Shard shard) {
    const auto [begin, end] = scene::shardBounds(scenes.size(), shard);
    return {scenes.begin() + std::ptrdiff_t(begin), scenes.begin() + std::ptrdiff_t(end)};
}

/// Appends `text` to the file at `path` through render::replaceFile: what was
/// there, then the new text, renamed into place.
std::optional<std::string> appendToFile(const std::string& path, const std::string& text) {
    std::string error, before;
    std::error_code ec;
    if (fs::exists(path, ec)) {
        const auto bytes = scene::readWholeFile(path, 64 << 20, error);
        if (!bytes) return "cannot read " + shown(path) + ": " + error;
        before = *bytes;
    }
    return render::replaceFile(path, before + text);
}
}  // namespace

Command addCheckCommand(CLI::App& app) {
    struct Options {
        std::vector<std::string> scenes;
        std::string golden, goldenRoot, frames, report, update, shard, summary, pattern = "frame_####.png", backend;
        int jobs = 0;
        bool quiet = false;
        regression::ToleranceOverrides tolerances;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Render frames and compare them with golden images");
    cmd->add_option("scenes", o->scenes, "Scene files (TOML), folders of them (their *.toml files) or globs")->required();
    cmd->add_option("--golden", o->golden, "Folder of golden frames (for exactly one scene)");
    cmd->add_option("--golden-root", o->goldenRoot, "Folder of golden folders: those of scene S are in ROOT/S");
    cmd->add_option("--frames", o->frames, "Frames to check: N, A-B, A-B:STEP or a list of them (default: those that have goldens)");
    cmd->add_option("--report", o->report, "Write one HTML report and one JUnit XML for all scenes into this folder");
    cmd->add_option("--summary", o->summary, "Write a Markdown summary of the check into this file");
    cmd->add_option("--update", o->update,
                    "Write goldens: missing (new ones only), changed (failing ones) or all (every checked frame; "
                    "obsolete goldens are removed)")
        ->check(CLI::IsMember({"missing", "changed", "all"}));
    cmd->add_option("--shard", o->shard, "Check only part K/N (K from 0), for N machines: of the scenes, or of one scene's frames");
    cmd->add_option("--pattern", o->pattern, "File names of the frames")->capture_default_str();
    cmd->add_option("--jobs", o->jobs, "Encoder threads (default: the cores this process may use, affinity and CPU quota counted)")->check(CLI::Range(1, 256));
    cmd->add_flag("-q,--quiet", o->quiet, "Print only failures and the final line");
    addBackendOption(*cmd, o->backend);
    addToleranceOptions(*cmd, o->tolerances);
    addSceneInputOptions(*cmd, o->input);
    return [o]() {
        std::string error;
        const auto expanded = expandScenes(o->scenes, error);
        if (!expanded) {
            std::cerr << "versor check: " << error << "\n";
            return int(kBadInput);
        }
        std::vector<std::string> scenes = *expanded;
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
        std::optional<scene::Shard> frameShard;
        if (!o->shard.empty()) {
            const auto shard = scene::parseShard(o->shard, error);
            if (!shard) {
                std::cerr << "versor check: --shard: " << error << "\n";
                return int(kBadInput);
            }
            if (scenes.size() > 1) {
                scenes = shardOf(scenes, *shard);
                if (!o->quiet)
                    std::cout << "shard " << o->shard << ": " << scenes.size() << (scenes.size() == 1 ? " scene\n" : " scenes\n");
            } else {
                frameShard = *shard;
            }
        }
        const auto pattern = render::FramePattern::parse(o->pattern, error);
        if (!pattern) {
            std::cerr << "versor check: --pattern: " << error << "\n";
            return int(kBadInput);
        }
        const auto backend = chooseBackend(o->backend, error);
        if (!backend) {
            std::cerr << "versor check: " << error << "\n";
            return int(kBadInput);
        }
        const regression::UpdateMode update = o->update == "missing" ? regression::UpdateMode::Missing
                                              : o->update == "changed" ? regression::UpdateMode::Changed
                                              : o->update == "all"     ? regression::UpdateMode::All
                                                                       : regression::UpdateMode::None;
        const bool suite = !o->goldenRoot.empty();
        if (!o->report.empty())  // one folder for every scene: checked before any is drawn
            if (const auto problem = render::prepareOutputFolder(o->report, "report folder")) {
                std::cerr << "versor check: " << (problem->badPath ? "" : "error: ") << problem->message << "\n";
                return int(problem->badPath ? kBadInput : kSystemFailure);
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
            scene::Diagnostic loadError;
            const auto scene = loadSceneReporting(path, o->input, &loadError);
            if (!scene) {
                result.line = std::max<std::uint32_t>(1, loadError.where.line);
                notChecked(scene::format(loadError), kBadInput, true);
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
            // Defaults, then the scene's [check] table, then the command line.
            const scene::CheckSettings& c = scene->check;
            const regression::ToleranceOverrides fromScene{c.fail, c.failPercent, c.hardFail, c.meanFail};
            request.tolerances = o->tolerances.over(fromScene.over({}));
            result.tolerances = request.tolerances;
            request.pixels = c;
            // Whether --pattern's format can be written is asked by the render,
            // once the GL has started (render::UnsupportedFormat).
            request.render.pattern = *pattern;
            request.render.size = {scene->output.width, scene->output.height, scene->output.samples};
            request.render.jobs = o->jobs > 0 ? o->jobs : int(usableCores());
            request.render.software = std::string("versor ") + VERSOR_VERSION;
            if (!o->frames.empty()) {
                auto frames = scene::selectFrameList(o->frames, scene->output.frameCount, error);
                if (!frames) {
                    notChecked("--frames: " + error, kBadInput);
                    continue;
                }
                request.frames = std::move(*frames);
            }
            if (frameShard) request.shard = *frameShard;
            std::error_code ec;
            if (request.frames.empty() && update == regression::UpdateMode::None && !fs::is_directory(goldens, ec)) {
                notChecked((suite ? "golden folder " : "--golden ") + shown(goldens) +
                               (fs::exists(goldens, ec) ? ": a file, not a folder"
                                                        : ": no such folder (use --update missing to make goldens)"),
                           kBadInput);
                continue;
            }
            try {
                if (!context) {
                    limitLlvmpipeThreads();
                    context = render::createOffscreenContext(*backend);
                }
                request.render.context = context.get();
                // OpenImageIO loads on its own thread while the shaders compile
                // and the first frames are drawn; after the GL's libraries,
                // which glibc's loader would otherwise open only after it.
                imaging::startLoadingImageLibrary();
                result.outcome = regression::runCheck(*scene, request);
            } catch (const render::UnsupportedFormat& e) {
                notChecked(std::string("--pattern: ") + e.what(), kBadInput);
                continue;
            } catch (const render::UnsupportedRequest& e) {
                notChecked(e.what(), kBadInput);
                continue;
            } catch (const std::exception& e) {  // RenderError, out of memory, or a failure nobody foresaw: still a message
                notChecked(std::string("error: ") + e.what(), kSystemFailure);
                continue;
            }
            const regression::CheckOutcome& outcome = result.outcome;
            if (outcome.frames.empty()) {
                notChecked(shown(goldens) + " has no goldens for this scene; use --update missing to make them", kBadInput);
                continue;
            }
            const std::string prefix = suite ? shown(scene->name) + " " : "";
            for (const regression::FrameCheck& f : outcome.frames) {
                const bool failed = !f.passed() && !f.updated;
                if (o->quiet && !failed) continue;
                std::cout << prefix << "frame " << f.frame << ": "
                          << (f.goldenMissing ? std::string("no golden ") + f.goldenPath
                                              : regression::describe(f.comparison, request.tolerances));
                if (f.updated) std::cout << " (golden written)";
                std::cout << "\n";
            }
            if (!o->quiet) {
                for (const std::string& w : outcome.written) std::cout << "wrote " << w << "\n";
                for (const std::string& r : outcome.removed) std::cout << "removed obsolete golden " << r << "\n";
            }
            for (const std::string& g : outcome.obsolete)
                if (!o->quiet && std::find(outcome.removed.begin(), outcome.removed.end(), g) == outcome.removed.end())
                    std::cout << "obsolete golden (no frame uses it; --update all removes it): " << g << "\n";
            if (result.failing()) {
                if (const auto note = outcome.environmentNote()) std::cout << prefix << "note: " << *note << "\n";
                worse(kDiffer);
                if (!request.reportDirectory.empty()) {
                    if (auto sheet = writeReportSheet(outcome, request.reportDirectory, error)) result.sheetPath = std::move(*sheet);
                    else std::cerr << "versor check: " << prefix << "no contact sheet in the report: " << error << "\n";
                }
            }
            results.push_back(std::move(result));
        }
        context.reset();

        std::size_t frames = 0, failing = 0, failingScenes = 0;
        for (const regression::SceneCheck& r : results) {
            frames += r.outcome.frames.size();
            failing += r.failing();
            failingScenes += r.passed() ? 0 : 1;
        }
        if (!o->report.empty()) {
            if (auto problem = regression::writeReports(o->report, results)) {
                std::cerr << "versor check: error: " << *problem << "\n";
                worse(kSystemFailure);
            } else if (!o->quiet) {
                std::cout << "report: " << o->report << "/index.html, " << o->report << "/junit.xml\n";
            }
        }
        const char* actions = std::getenv("GITHUB_ACTIONS");
        const bool github = actions && std::string_view(actions) == "true";
        if (github || !o->summary.empty()) {
            const std::string markdown = regression::markdownSummary(results);
            if (!o->summary.empty())
                if (auto problem = render::replaceFile(o->summary, markdown)) {
                    std::cerr << "versor check: error: --summary: " << *problem << "\n";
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
                for (const char c : scene::printable(s, 1024))
                    out += c == '%' ? std::string("%25") : c == ',' ? std::string("%2C") : c == ':' ? std::string("%3A") : std::string(1, c);
                return out;
            };
            const auto data = [](std::string s) {
                std::string out;
                for (const char c : scene::printable(s, 1024)) out += c == '%' ? std::string("%25") : std::string(1, c);
                return out;
            };
            for (const regression::SceneCheck& r : results) {
                if (r.passed()) continue;
                std::string message;
                if (!r.problem.empty()) message = "not checked: " + r.problem;
                else {
                    message = std::to_string(r.failing()) + " of " + std::to_string(r.outcome.frames.size()) + " frames fail";
                    if (const regression::FrameCheck* w = r.worstFailure())
                        message += "; worst, frame " + std::to_string(w->frame) + ": " +
                                   (w->goldenMissing ? "no golden" : regression::describe(w->comparison, r.tolerances));
                }
                std::cout << "::error file=" << property(r.file) << ",line=" << r.line << ",title=versor check " << property(r.name)
                          << "::" << data(message) << "\n";
            }
        }
        std::cout << "versor check: " << frames - failing << " of " << frames << " frames pass";
        if (suite || results.size() != 1)
            std::cout << ", " << results.size() - failingScenes << " of " << results.size() << " scenes pass";
        std::cout << "\n";
        return status;
    };
}

}  // namespace versor::cli
