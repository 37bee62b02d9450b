// versor export SCENE -o FILE.glb|FILE.gltf: the scene as a glTF 2.0 asset
// that any glTF viewer plays as versor renders it (docs/gltf.md, "Export").
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "output_file.hpp"
#include "scene_input.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/io/gltf_export.hpp"

namespace versor::cli {

Command addExportCommand(CLI::App& app) {
    struct Options {
        std::string path, output;
        std::string keys = "frames";
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("export", "Write a scene as a glTF 2.0 asset, its animation baked one key a frame (or at a data file's sample times)");
    cmd->add_option("scene", o->path, "Scene file (TOML, or a glTF asset)")->required();
    cmd->add_option("-o,--output", o->output, "The glTF file to write: .glb (binary) or .gltf (JSON, one file)")->required();
    cmd->add_option("--keys", o->keys,
                    "Where the keys go: \"frames\" (the default), one a frame at the scene's rate (--fps to choose it); "
                    "\"source\", an object whose keys come from a data file at the file's own sample times (the others "
                    "one a frame)")
        ->check(CLI::IsMember({"frames", "source"}));
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() -> int {
        std::string extension = std::filesystem::path(o->output).extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (extension != ".glb" && extension != ".gltf") {
            std::cerr << "versor export: -o " << base::printable(o->output, 4096) << ": expected a file name ending in .glb or .gltf\n";
            return kBadInput;
        }
        // A missing folder or a folder in the file's place is bad input, as for every command's -o file.
        if (const auto problem = outputFileProblem(o->output, {".glb", ".gltf"})) {
            std::cerr << "versor export: -o " << base::printable(o->output, 4096) << ": " << *problem << "\n";
            return kBadInput;
        }
        const auto scene = loadSceneReporting(o->path, o->input);
        if (!scene) return kBadInput;
        const io::ExportKeys keys = o->keys == "source" ? io::ExportKeys::Source : io::ExportKeys::Frames;
        if (const auto refusal = io::exportRefusal(*scene, keys)) {
            std::cerr << "versor export: " << base::printable(o->path, 4096) << ": error: " << *refusal << "\n";
            return kBadInput;
        }
        std::string bytes;
        if (const auto problem = io::exportGltf(*scene, extension == ".glb", bytes, keys)) {
            std::cerr << "versor export: error: " << *problem << "\n";
            return kSystemFailure;
        }
        // Through a new file and a rename: a failure never leaves half an asset under the name.
        if (const base::Status written = base::replaceFile(o->output, bytes); !written) {
            std::cerr << "versor export: error: " << written.error().message << "\n";
            return kSystemFailure;
        }
        std::cout << "versor export: " << scene->objects.size() << (scene->objects.size() == 1 ? " object, " : " objects, ")
                  << scene->output.frameCount << (scene->output.frameCount == 1 ? " frame" : " frames") << ", to "
                  << base::printable(o->output, 4096) << "\n";
        return kSuccess;
    }};
}

}  // namespace versor::cli
