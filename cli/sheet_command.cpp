// versor sheet DIR|SCENE -o sheet.png: a contact sheet of frames, from a
// folder of rendered frames or drawn from a scene in memory.
#include <filesystem>
#include <iostream>

#include "backend_option.hpp"
#include "commands.hpp"
#include "output_file.hpp"
#include "scene_input.hpp"
#include "versor/pictures/contact_sheet.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/sheet_frames.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"

namespace versor::cli {

namespace {
// One file, so the smallest encoding is worth its time (frames use a fast one, docs/performance.md).
constexpr image::EncodeOptions kOnePicture{9, image::PngFilter::Adaptive};
namespace fs = std::filesystem;

int badInput(const std::string& message) {
    std::cerr << "versor sheet: " << message << "\n";
    return kBadInput;
}
}  // namespace

Command addSheetCommand(CLI::App& app) {
    struct Options {
        std::string input, output, grid = "6x4", frames, backend;
        SceneInputOptions scene;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("sheet", "Tile frames in a contact sheet (PNG), each with its frame number and time");
    cmd->add_option("input", o->input, "A folder of rendered frames, or a scene file (TOML) to render")->required();
    cmd->add_option("-o,--output", o->output, "The sheet: a .png file")->required();
    cmd->add_option("--grid", o->grid, "COLUMNSxROWS (default 6x4); more frames than cells are spread evenly over them");
    cmd->add_option("--frames", o->frames, "Frames: N, A-B (inclusive), A-B:STEP, or a list of them, e.g. 3,7-9 (default: all)");
    addSceneInputOptions(*cmd, o->scene);
    addBackendOption(*cmd, o->backend);
    return {cmd, [o]() {
        if (const auto problem = outputFileProblem(o->output, {".png"}))
            return badInput("-o " + base::printable(o->output, 4096) + ": " + *problem);
        const auto backend = chooseBackend(o->backend);
        if (!backend) return badInput(backend.error().message);
        const auto grid = pictures::parseGrid(o->grid);
        if (!grid) return badInput("--grid: " + grid.error().message);
        const std::size_t cells = std::size_t(grid->first) * std::size_t(grid->second);
        const auto font = pictures::findFont();
        if (!font) {
            std::cerr << "versor sheet: error: " << font.error().message << "\n";
            return int(kSystemFailure);
        }

        std::vector<pictures::SheetTile> tiles;
        std::error_code ec;
        if (fs::is_directory(o->input, ec)) {
            std::optional<std::vector<sequence::FrameRange>> range;
            if (!o->frames.empty()) {
                auto listed = sequence::parseFrameList(o->frames);
                if (!listed) return badInput("--frames: " + listed.error().message);
                range = std::move(*listed);
            }
            const auto files = pictures::listFrameFiles(o->input, range);
            if (!files) {
                std::cerr << "versor sheet: error: " << files.error().message << "\n";
                return int(kSystemFailure);
            }
            if (files->empty())
                return badInput(base::printable(o->input, 4096) + ": no image files" +
                                (range ? " with a frame number in " + base::printable(o->frames, 4096) : std::string()) +
                                " (.png, .tif, .exr, .jpg, .tga, .webp)");
            for (const std::size_t i : pictures::pickEvenly(files->size(), cells)) {
                auto tile = pictures::readFrameFile((*files)[i]);
                if (!tile) return badInput(tile.error().message);
                if (!tiles.empty() && (tile->image.width != tiles[0].image.width || tile->image.height != tiles[0].image.height))
                    return badInput(base::printable((*files)[i].path.string(), 4096) + " is " + std::to_string(tile->image.width) +
                                    "x" + std::to_string(tile->image.height) + ", but the first frame on the sheet is " +
                                    std::to_string(tiles[0].image.width) + "x" + std::to_string(tiles[0].image.height) +
                                    "; a sheet's frames have one size");
                tiles.push_back(std::move(*tile));
            }
        } else {
            const auto scene = loadSceneReporting(o->input, o->scene);
            if (!scene) return int(kBadInput);
            const auto selected = sequence::selectFrameList(o->frames, scene->output.frameCount);
            if (!selected) return badInput("--frames: " + selected.error().message);
            std::vector<std::int64_t> frames;
            for (const std::size_t i : pictures::pickEvenly(selected->size(), cells)) frames.push_back((*selected)[i]);
            try {
                tiles = pictures::renderFrames(*scene, frames, *backend);
            } catch (const base::UnsupportedRequest& e) {
                return badInput(e.what());
            } catch (const base::SystemFailure& e) {
                std::cerr << "versor sheet: error: " << e.what() << "\n";
                return int(kSystemFailure);
            }
        }

        const auto sheet = pictures::makeSheet(tiles, grid->first, *font);
        if (!sheet) {
            std::cerr << "versor sheet: error: " << sheet.error().message << "\n";
            return int(kSystemFailure);
        }
        std::string frameList;
        for (const auto& t : tiles) frameList += (frameList.empty() ? "" : ",") + (t.frame ? std::to_string(*t.frame) : t.name);
        const image::FrameMetadata metadata{{{"Software", std::string("versor ") + VERSOR_VERSION},
                                              {"versor:sheet", sheet->layout.describe()},
                                              {"versor:frames", frameList}}};
        if (const base::Status written = image::writeImageFile(o->output, sheet->image, metadata, kOnePicture); !written) {
            std::cerr << "versor sheet: error: " << written.error().message << "\n";
            return int(kSystemFailure);
        }
        std::cout << o->output << ": " << tiles.size() << (tiles.size() == 1 ? " frame" : " frames") << ", "
                  << sheet->layout.columns << "x" << sheet->layout.rows << ", tiles " << sheet->layout.tileWidth << "x"
                  << sheet->layout.tileHeight << "\n";
        return int(kSuccess);
    }};
}

}  // namespace versor::cli
