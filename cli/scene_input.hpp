#pragma once
// Loading the scene a command was given, with its messages on stderr.
#include <optional>
#include <string>

#include "versor/scene/loader.hpp"

namespace versor::cli {

/// Loads `path` and prints every error and warning to stderr. Empty when the
/// scene has errors (the command then exits with kBadInput).
std::optional<scene::Scene> loadSceneReporting(const std::string& path);

}  // namespace versor::cli
