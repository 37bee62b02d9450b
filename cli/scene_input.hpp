#pragma once
// Loading the scene a command was given, with its messages on stderr.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "versor/io/scene_loader.hpp"

namespace versor::cli {

/// Options every command that reads a scene takes.
struct SceneInputOptions {
    std::vector<std::string> allowRead;  ///< --allow-read DIR, repeatable
    std::string animation;               ///< --animation NAME|INDEX, for a glTF asset
    std::string camera;                  ///< --camera NAME|INDEX|auto, for a glTF asset
    std::optional<double> fps;           ///< --fps F, instead of the scene's frame rate
};
void addSceneInputOptions(CLI::App& command, SceneInputOptions& options);

/// Loads `path` and prints every error and warning to stderr. Empty when the
/// scene has errors (the command then exits with kBadInput); `firstError`,
/// when given, then receives the first error.
std::optional<scene::Scene> loadSceneReporting(const std::string& path, const SceneInputOptions& options,
                                               base::Diagnostic* firstError = nullptr);

}  // namespace versor::cli
