#pragma once
// What the TOML loader and the glTF scene importer share.
#include <string>
#include <string_view>

#include "versor/scene/loader.hpp"

namespace versor::scene::detail {

/// The scene's name, which is also its default output folder under out/:
/// one plain path component made from the file's stem.
std::string outputNameFor(const std::string& file);

/// Loads a glTF 2.0 asset as a scene (gltf_scene.cpp): `bytes` are the whole
/// file, a GLB container when `binary`; `file` names it in messages and
/// `baseDirectory` is where its uris are resolved, and the folder it may read.
LoadResult loadGltfScene(std::string_view bytes, bool binary, const std::string& file, const std::string& baseDirectory,
                         const LoadOptions& options);

}  // namespace versor::scene::detail
