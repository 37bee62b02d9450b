// versor plot SCENE -o FILE.svg|FILE.png: every object's rotation over time,
// as pictures::plotRotations lays it out. No GL context is made.
//
// PNG is drawn by OpenImageIO (pictures/raster.hpp), which versor already
// links for its frames: an SVG rasterizer (librsvg, or rsvg-convert as a
// post-step) would add a dependency for one output, and the one drawing
// feeds both writers, so the PNG and the SVG show the same plot.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include "commands.hpp"
#include "output_file.hpp"
#include "scene_input.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/raster.hpp"
#include "versor/pictures/rotation_plot.hpp"
#include "versor/pictures/svg.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::cli {

namespace {
// One file, so the smallest encoding is worth its time (frames use a fast one, docs/performance.md).
constexpr image::EncodeOptions kOnePicture{9, image::PngFilter::Adaptive};
// One page holds this many objects; more are chosen with --objects. A PNG
// is drawn at twice its size in memory first, so it holds fewer.
constexpr std::size_t kMaxPlottedObjects = 64;
constexpr std::size_t kMaxPlottedObjectsPng = 16;
// Every frame is evaluated up to this many (an hour at 60 fps is 216,000),
// then its extremes kept in the points a plot draws; beyond it, this many
// frames evenly spread.
constexpr std::size_t kMaxEvaluatedFrames = 500'000;
constexpr std::size_t kMaxDrawnSamples = 2000;

// --time A-B: seconds, A <= B, both finite; the frames whose times lie in it.
base::Result<std::vector<std::int64_t>> framesInTime(const std::string& text, const scene::Scene& s) {
    const auto dash = text.find('-', 1);  // a leading '-' would be a sign; times are from 0
    double a = 0, b = 0;
    std::size_t used = 0;
    bool ok = dash != std::string::npos;
    try {
        if (ok) {
            a = std::stod(text.substr(0, dash), &used);
            ok = used == dash;
            b = std::stod(text.substr(dash + 1), &used);
            ok = ok && used == text.size() - dash - 1;
        }
    } catch (const std::exception&) {
        ok = false;
    }
    if (!ok || !std::isfinite(a) || !std::isfinite(b) || a < 0 || b < a)
        return base::Error::badInput("expected START-END in seconds, 0 <= START <= END (e.g. 2.5-10), found \"" + base::printable(text, 40) + "\"");
    std::vector<std::int64_t> frames;
    for (std::int64_t f = std::max<std::int64_t>(0, std::int64_t(std::floor(a * s.output.fps)) - 1); f < s.output.frameCount; ++f) {
        const double t = s.output.timeOfFrame(f);
        if (t > b) break;
        if (t >= a) frames.push_back(f);
    }
    if (frames.empty())
        return base::Error::badInput("no frame's time lies in " + base::roundTripText(a) + "-" + base::roundTripText(b) + " s (the frames span 0-" +
                                     base::roundTripText(s.output.timeOfFrame(s.output.frameCount - 1)) + " s)");
    return frames;
}
}  // namespace

Command addPlotCommand(CLI::App& app) {
    struct Options {
        std::string path, output;
        std::vector<std::string> objects, exactNames;
        std::string frames, time;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("plot", "Plot every object's quaternion, angle and angular speed over time (SVG or PNG)");
    cmd->add_option("scene", o->path, "Scene file (TOML)")->required();
    cmd->add_option("-o,--output", o->output, "The plot: a .svg or .png file")->required();
    cmd->add_option("--objects", o->objects, "Only these objects, by name (comma-separated, repeatable; default: all)")
        ->delimiter(',')->allow_extra_args(false);
    // A name with a comma in it ("arm, left") cannot be told from two names
    // in a list: --object takes one name whole, commas and all.
    cmd->add_option("--object", o->exactNames, "Only this object, its whole name as given, commas kept (repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--frames", o->frames, "Plot only these frames: a list as render takes (\"0-99\", \"0-59:2,100\")");
    cmd->add_option("--time", o->time, "Plot only the frames whose times lie in START-END seconds (e.g. 2.5-10)");
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() {
        if (!o->frames.empty() && !o->time.empty()) {
            std::cerr << "versor plot: give --frames or --time, not both\n";
            return int(kBadInput);
        }
        if (const auto problem = outputFileProblem(o->output, {".svg", ".png"})) {
            std::cerr << "versor plot: -o " << base::printable(o->output, 4096) << ": " << *problem << "\n";
            return int(kBadInput);
        }
        const bool png = lowerExtension(o->output) == ".png";
        std::string font;
        if (png) {
            const auto found = pictures::findFont();
            if (!found) {
                std::cerr << "versor plot: error: " << found.error().message << "\n";
                return int(kSystemFailure);
            }
            font = *found;
        }
        const auto scene = loadSceneReporting(o->path, o->input);
        if (!scene) return int(kBadInput);

        std::vector<std::size_t> chosen;
        o->objects.insert(o->objects.end(), o->exactNames.begin(), o->exactNames.end());
        if (o->objects.empty()) {
            for (std::size_t i = 0; i < scene->objects.size(); ++i)
                if (!scene->objects[i].overlayOf) chosen.push_back(i);  // an overlay's rotation is its object's
        } else {
            std::set<std::size_t> seen;
            for (const std::string& name : o->objects) {
                std::size_t i = 0;
                while (i < scene->objects.size() && (scene->objects[i].name != name || scene->objects[i].overlayOf)) ++i;
                if (i == scene->objects.size()) {
                    std::string names;
                    for (const auto& object : scene->objects)
                        if (!object.overlayOf) names += (names.empty() ? "\"" : ", \"") + base::printable(object.name) + "\"";
                    std::cerr << "versor plot: --objects: " << o->path << " has no object named \"" << base::printable(name)
                              << "\"; its objects are " << (names.empty() ? "none" : names) << "\n";
                    return int(kBadInput);
                }
                if (seen.insert(i).second) chosen.push_back(i);
            }
        }
        if (chosen.empty()) {
            std::cerr << "versor plot: " << o->path << " has no objects to plot\n";
            return int(kBadInput);
        }
        const std::size_t most = png ? kMaxPlottedObjectsPng : kMaxPlottedObjects;
        if (chosen.size() > most) {
            std::cerr << "versor plot: " << o->path << " has " << chosen.size() << " objects to plot; one "
                      << (png ? "PNG" : "SVG") << " holds at most " << most << ": choose some with --objects\n";
            return int(kBadInput);
        }

        std::vector<double> times;
        if (o->frames.empty() && o->time.empty()) {
            times = pictures::plotTimes(*scene, kMaxEvaluatedFrames);
        } else {
            const auto frames = o->time.empty() ? sequence::selectFrameList(o->frames, scene->output.frameCount)
                                                : framesInTime(o->time, *scene);
            if (!frames) {
                std::cerr << "versor plot: " << (o->time.empty() ? "--frames: " : "--time: ") << frames.error().message << "\n";
                return int(kBadInput);
            }
            std::vector<std::int64_t> sorted = *frames;  // a plot's time axis runs forwards
            std::sort(sorted.begin(), sorted.end());
            sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
            times = pictures::plotTimes(*scene, sorted, kMaxEvaluatedFrames);
        }
        std::vector<pictures::RotationSeries> series;
        for (std::size_t i : chosen)
            series.push_back(pictures::keepExtremes(pictures::sampleRotation(*scene, i, times), kMaxDrawnSamples));
        const image::Drawing drawing = pictures::plotRotations(
            series, "versor plot of " + std::filesystem::path(scene->file).filename().string());  // the same bytes from any folder

        std::optional<std::string> failure;
        if (png) {
            const auto image = pictures::rasterize(drawing, font);
            if (!image) failure = image.error().message;
            else
                failure = base::failureMessage(image::writeImageFile(o->output, *image, {{{"Software", std::string("versor ") + VERSOR_VERSION}}}, kOnePicture));
        } else {
            failure = base::failureMessage(base::replaceFile(o->output, pictures::toSvg(drawing)));
        }
        if (failure) {
            std::cerr << "versor plot: error: " << *failure << "\n";
            return int(kSystemFailure);
        }
        return int(kSuccess);
    }};
}

}  // namespace versor::cli
