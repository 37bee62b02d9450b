// versor plot SCENE -o FILE.svg|FILE.png: every object's rotation over time,
// as pictures::plotRotations lays it out. No GL context is made.
//
// PNG is drawn by OpenImageIO (pictures/raster.hpp), which versor already
// links for its frames: an SVG rasterizer (librsvg, or rsvg-convert as a
// post-step) would add a dependency for one output, and the one drawing
// feeds both writers, so the PNG and the SVG show the same plot.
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
#include "versor/render/frame_files.hpp"
#include "versor/render/safe_files.hpp"
#include "versor/scene/file_access.hpp"

namespace versor::cli {

namespace {
// One file, so the smallest encoding is worth its time (frames use a fast one, docs/performance.md).
constexpr render::EncodeOptions kOnePicture{9, render::PngFilter::Adaptive};
// One page holds this many objects; more are chosen with --objects. A PNG
// is drawn at twice its size in memory first, so it holds fewer.
constexpr std::size_t kMaxPlottedObjects = 64;
constexpr std::size_t kMaxPlottedObjectsPng = 16;
}  // namespace

Command addPlotCommand(CLI::App& app) {
    struct Options {
        std::string path, output;
        std::vector<std::string> objects, exactNames;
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
    addSceneInputOptions(*cmd, o->input);
    return [o]() {
        if (const auto problem = outputFileProblem(o->output, {".svg", ".png"})) {
            std::cerr << "versor plot: -o " << scene::printable(o->output, 4096) << ": " << *problem << "\n";
            return int(kBadInput);
        }
        const bool png = lowerExtension(o->output) == ".png";
        std::string font;
        if (png) {
            std::string error;
            const auto found = pictures::findFont(error);
            if (!found) {
                std::cerr << "versor plot: error: " << error << "\n";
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
                        if (!object.overlayOf) names += (names.empty() ? "\"" : ", \"") + scene::printable(object.name) + "\"";
                    std::cerr << "versor plot: --objects: " << o->path << " has no object named \"" << scene::printable(name)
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

        const std::vector<double> times = pictures::plotTimes(*scene);
        std::vector<pictures::RotationSeries> series;
        for (std::size_t i : chosen) series.push_back(pictures::sampleRotation(*scene, i, times));
        const pictures::Drawing drawing = pictures::plotRotations(
            series, "versor plot of " + std::filesystem::path(scene->file).filename().string());  // the same bytes from any folder

        std::optional<std::string> failure;
        if (png) {
            std::string error;
            const auto image = pictures::rasterize(drawing, font, error);
            if (!image) failure = error;
            else
                failure = render::writeImageFile(o->output, *image, {{{"Software", std::string("versor ") + VERSOR_VERSION}}}, kOnePicture);
        } else {
            failure = render::replaceFile(o->output, pictures::toSvg(drawing));
        }
        if (failure) {
            std::cerr << "versor plot: error: " << *failure << "\n";
            return int(kSystemFailure);
        }
        return int(kSuccess);
    };
}

}  // namespace versor::cli
