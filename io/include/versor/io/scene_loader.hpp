#pragma once
// Reading scene files (TOML; the format is docs/scene-format.md).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/diagnostics.hpp"
#include "versor/base/limits.hpp"
#include "versor/scene/scene.hpp"

namespace versor::io {

struct LoadResult {
    std::optional<scene::Scene> scene;  ///< set when there were no errors
    base::Diagnostics diagnostics;     ///< errors and warnings, in file order
};

/// What a load may read besides the scene file itself.
struct LoadOptions {
    /// Folders whose files the scene may read, beside its own folder
    /// (`--allow-read`).
    std::vector<std::string> allowRead;
    /// For a glTF asset given as the scene: the animation to play, by name
    /// or index (`--animation`); empty: the first.
    std::string animation;
    /// For a glTF asset given as the scene: the camera to look through, by
    /// its name, its node's name or its index (`--camera`); "auto": versor's
    /// automatic framing; empty: the first camera in the node tree, if any.
    std::string camera;
    /// `--fps F`: the frame rate instead of the scene's own (0 < F <= 1000).
    /// The animation keeps its times in seconds: keys written by frame
    /// number stay at N / the scene's fps, and a `frames = N` count is
    /// taken as the seconds it spans at the scene's fps, counted again at F.
    std::optional<double> fps;
};

/// Loads and validates a scene file: TOML, or a glTF 2.0 asset (.gltf,
/// .glb) played as a scene. Mesh paths are relative to its folder, and only
/// files under that folder (or `options.allowRead`) may be read.
LoadResult loadSceneFile(const std::string& path, const LoadOptions& options = {});

/// Loads a scene from text; `file` names it in messages and `baseDirectory`
/// resolves mesh paths and is the folder the scene may read from.
LoadResult loadSceneText(std::string_view text, const std::string& file, const std::string& baseDirectory = ".",
                         const LoadOptions& options = {});

}  // namespace versor::io
