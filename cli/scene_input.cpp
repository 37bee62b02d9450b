#include "scene_input.hpp"

#include <iostream>

namespace versor::cli {

void addSceneInputOptions(CLI::App& command, SceneInputOptions& options) {
    command.add_option("--allow-read", options.allowRead,
                       "A folder the scene may read files from, besides its own (repeatable); see docs/security.md")
        ->type_name("DIR");
    command.add_option("--animation", options.animation,
                       "For a glTF asset given as the scene: the animation to play, by name or index (default: the first)")
        ->type_name("NAME|INDEX");
    command.add_option("--camera", options.camera,
                       "For a glTF asset given as the scene: the camera to look through, by name or index, or auto "
                       "(default: its first camera, else automatic framing)")
        ->type_name("NAME|INDEX|auto");
    command.add_option("--fps", options.fps,
                       "Frames a second instead of the scene's (0 < F <= 1000), for a TOML scene or a glTF asset alike; the "
                       "animation keeps its times in seconds")
        ->type_name("F");
}

std::optional<scene::Scene> loadSceneReporting(const std::string& path, const SceneInputOptions& options,
                                               base::Diagnostic* firstError) {
    io::LoadResult result = io::loadSceneFile(path, {options.allowRead, options.animation, options.camera, options.fps});
    result.diagnostics.print(std::cerr);
    if (!result.scene) {
        std::cerr << result.diagnostics.errorSummary(path) << "\n";
        if (firstError) *firstError = result.diagnostics.firstError(path);
    }
    return std::move(result.scene);
}

}  // namespace versor::cli
