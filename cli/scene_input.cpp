#include "scene_input.hpp"

#include <iostream>

namespace versor::cli {

std::optional<scene::Scene> loadSceneReporting(const std::string& path) {
    scene::LoadResult result = scene::loadSceneFile(path);
    result.diagnostics.print(std::cerr);
    if (!result.scene) {
        const std::size_t n = result.diagnostics.errorCount();
        std::cerr << path << ": " << n << (n == 1 ? " error" : " errors") << "\n";
    }
    return std::move(result.scene);
}

}  // namespace versor::cli
