#pragma once
// Loading a scene built in code: a TOML table made from other values (the
// Python module's `versor.Scene.build`), checked by the scene file's rules.
// Apart from scene_loader.hpp so that only its callers parse toml++.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "versor/io/scene_loader.hpp"

namespace versor::io {

/// A mesh as arrays: positions x, y, z one vertex after another, and three
/// vertex indices (from 0) a triangle, counter-clockwise outside.
struct MeshArrays {
    std::vector<double> positions;
    std::vector<std::int64_t> triangles;
};

/// Loads a scene from a TOML table already built, by the same rules and
/// with the same messages as a file holding it (its values have no line
/// and column, so messages name `file` and the key path only). `file`
/// names the scene in messages and gives it its name (its stem);
/// `baseDirectory` resolves mesh and data file paths and is the folder
/// the scene may read from, as for loadSceneText. The scene's source (what
/// a render's stamp hashes) is the table written as TOML, with a digest of
/// each of `meshArrays`: meshes given as arrays rather than files, where a
/// `mesh` string equal to one of their names takes its mesh from here,
/// checked as a file's would be (io::meshFromArrays).
LoadResult loadSceneTable(const toml::table& root, const std::string& file, const std::string& baseDirectory,
                          const LoadOptions& options, const std::map<std::string, MeshArrays>& meshArrays);

}  // namespace versor::io
