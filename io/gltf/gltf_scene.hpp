#pragma once
// What the TOML loader and the glTF scene importer share.
#include <string>
#include <string_view>
#include <vector>

#include "versor/io/mesh_formats.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/diagnostics.hpp"
#include "versor/scene/mesh.hpp"
#include "versor/scene/scene.hpp"

#include "versor/io/scene_loader.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

/// The scene's name, which is also its default output folder under out/:
/// one plain path component made from the file's stem.
std::string outputNameFor(const std::string& file);

/// Loads a glTF 2.0 asset as a scene (gltf_scene.cpp): `bytes` are the whole
/// file, a GLB container when `binary`; `file` names it in messages and
/// `baseDirectory` is where its uris are resolved, and the folder it may read.
LoadResult loadGltfScene(std::string_view bytes, bool binary, const std::string& file, const std::string& baseDirectory,
                         const LoadOptions& options);

/// A glTF asset's objects, to place in a TOML scene.
struct GltfObjects {
    std::vector<Object> objects;  ///< parents before children; roots have no parent
    double end = 0;               ///< the scene time of the animation's last key; 0 when still
    std::size_t triangles = 0;    ///< drawn by its objects
};

/// Imports the asset `bytes` names (a GLB when `binary`) as objects, with
/// animation `animation` (a name or index; empty: the first) starting at
/// scene time `start` and playing at `speed`; the files it names are read
/// through `source.policy`. Errors and warnings go to `diagnostics`, at the
/// asset's file (`source.name`) with their JSON paths.
std::optional<GltfObjects> importGltfObjects(std::string_view bytes, bool binary, const MeshSource& source,
                                             const std::string& animation, double start, double speed, std::size_t maxTriangles,
                                             base::Diagnostics& diagnostics);

}  // namespace versor::io::detail
