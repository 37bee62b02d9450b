// versor check SCENE --golden DIR: render the frames that have goldens and
// compare them; update goldens; write a report.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "scene_input.hpp"
#include "tolerance_options.hpp"
#include "versor/regression/golden_check.hpp"
#include "versor/regression/report.hpp"
#include "versor/render/render_error.hpp"

namespace versor::cli {

Command addCheckCommand(CLI::App& app) {
    struct Options {
        std::string scene, golden, frames, report, update, pattern = "frame_####.png";
        int jobs = 0;
        regression::ToleranceOverrides tolerances;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("check", "Render frames and compare them with golden images");
    cmd->add_option("scene", o->scene, "Scene file (TOML)")->required();
    cmd->add_option("--golden", o->golden, "Folder of golden frames")->required();
    cmd->add_option("--frames", o->frames, "Frames to check, A-B (default: those that have goldens)");
    cmd->add_option("--report", o->report, "Write an HTML report and JUnit XML into this folder");
    cmd->add_option("--update", o->update, "Write goldens: missing (new ones only), changed (failing ones) or all")
        ->check(CLI::IsMember({"missing", "changed", "all"}));
    cmd->add_option("--pattern", o->pattern, "File names of the frames")->capture_default_str();
    cmd->add_option("--jobs", o->jobs, "Encoder threads (default: all cores)")->check(CLI::Range(1, 256));
    addToleranceOptions(*cmd, o->tolerances);
    addSceneInputOptions(*cmd, o->input);
    return [o]() {
        const auto scene = loadSceneReporting(o->scene, o->input);
        if (!scene) return int(kBadInput);
        regression::CheckRequest request;
        request.goldenDirectory = o->golden;
        request.reportDirectory = o->report;
        request.update = o->update == "missing" ? regression::UpdateMode::Missing
                         : o->update == "changed" ? regression::UpdateMode::Changed
                         : o->update == "all"     ? regression::UpdateMode::All
                                                  : regression::UpdateMode::None;
        // Defaults, then the scene's [check] table, then the command line.
        const scene::CheckSettings& c = scene->check;
        const regression::ToleranceOverrides fromScene{c.fail, c.failPercent, c.hardFail, c.meanFail};
        request.tolerances = o->tolerances.over(fromScene.over({}));
        std::string error;
        const auto pattern = render::FramePattern::parse(o->pattern, error);
        if (!pattern) {
            std::cerr << "versor check: --pattern: " << error << "\n";
            return int(kBadInput);
        }
        if (const auto problem = render::writerProblem(pattern->extension(), scene->output.transparent())) {
            std::cerr << "versor check: --pattern: " << *problem << "\n";
            return int(kBadInput);
        }
        request.render.pattern = *pattern;
        request.render.size = {scene->output.width, scene->output.height, scene->output.samples};
        request.render.jobs = o->jobs > 0 ? o->jobs : int(std::max(1u, std::thread::hardware_concurrency()));
        request.render.software = std::string("versor ") + VERSOR_VERSION;
        if (!o->frames.empty()) {
            const auto range = scene::selectFrames(o->frames, scene->output.frameCount, error);
            if (!range) {
                std::cerr << "versor check: --frames: " << error << "\n";
                return int(kBadInput);
            }
            request.frames = render::framesOf(*range);
        }
        std::error_code ec;
        if (request.frames.empty() && request.update == regression::UpdateMode::None &&
            !std::filesystem::is_directory(o->golden, ec)) {
            std::cerr << "versor check: --golden " << o->golden
                      << (std::filesystem::exists(o->golden, ec) ? ": a file, not a folder\n"
                                                                 : ": no such folder (use --update missing to make goldens)\n");
            return int(kBadInput);
        }
        std::signal(SIGXFSZ, SIG_IGN);  // a file size limit fails the write (EFBIG), which is reported
        try {
            const regression::CheckOutcome outcome = regression::runCheck(*scene, request);
            if (outcome.frames.empty()) {
                std::cerr << "versor check: " << o->golden << " has no goldens for this scene; use --update missing to make them\n";
                return int(kBadInput);
            }
            std::size_t failed = 0;
            for (const regression::FrameCheck& f : outcome.frames) {
                std::cout << "frame " << f.frame << ": "
                          << (f.goldenMissing ? std::string("no golden ") + f.goldenPath
                                              : regression::describe(f.comparison, request.tolerances));
                if (f.updated) std::cout << " (golden written)";
                std::cout << "\n";
                failed += (f.passed() || f.updated) ? 0 : 1;
            }
            for (const std::string& w : outcome.written) std::cout << "wrote " << w << "\n";
            if (failed)
                if (const auto note = outcome.environmentNote()) std::cout << "note: " << *note << "\n";
            if (!o->report.empty()) {
                if (auto problem = regression::writeReports(o->report, scene->name, outcome, request.tolerances)) {
                    std::cerr << "versor check: error: " << *problem << "\n";
                    return int(kSystemFailure);
                }
                std::cout << "report: " << o->report << "/index.html, " << o->report << "/junit.xml\n";
            }
            std::cout << "versor check: " << outcome.frames.size() - failed << " of " << outcome.frames.size()
                      << " frames pass\n";
            return failed ? int(kDiffer) : int(kSuccess);
        } catch (const render::UnsupportedRequest& e) {
            std::cerr << "versor check: " << e.what() << "\n";
            return int(kBadInput);
        } catch (const render::RenderError& e) {
            std::cerr << "versor check: error: " << e.what() << "\n";
            return int(kSystemFailure);
        } catch (const std::exception& e) {  // out of memory, or a failure nobody foresaw: still a message, not an abort
            std::cerr << "versor check: error: " << e.what() << "\n";
            return int(kSystemFailure);
        }
    };
}

}  // namespace versor::cli
