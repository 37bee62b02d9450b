#include "scene_input.hpp"

#include <iostream>

namespace versor::cli {

void addSceneInputOptions(CLI::App& command, SceneInputOptions& options) {
    command.add_option("--allow-read", options.allowRead,
                       "A folder the scene may read files from, besides its own (repeatable); see docs/security.md")
        ->type_name("DIR");
}

std::optional<scene::Scene> loadSceneReporting(const std::string& path, const SceneInputOptions& options) {
    scene::LoadResult result = scene::loadSceneFile(path, {options.allowRead});
    result.diagnostics.print(std::cerr);
    if (!result.scene) {
        const std::size_t n = result.diagnostics.errorCount();
        std::cerr << path << ": " << n << (n == 1 ? " error" : " errors") << "\n";
    }
    return std::move(result.scene);
}

}  // namespace versor::cli
