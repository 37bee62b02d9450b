#pragma once
// The mesh file formats versor reads, behind one table (src/mesh_formats.cpp):
// each format's name, extensions, how its bytes are recognised, and its
// reader. A new format is one folder under io/, one row there, and one fuzz
// target (docs/architecture.md).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/file_access.hpp"
#include "versor/scene/mesh.hpp"

namespace versor::io {


/// The mesh file formats versor reads.
enum class MeshFormat {
    Obj,   ///< Wavefront OBJ text: `v` positions, `vn` normals, `f` polygons
    Stl,   ///< STL, binary or ASCII
    Ply,   ///< PLY: ascii, binary_little_endian or binary_big_endian
    Off,   ///< Geomview's Object File Format, text: OFF, COFF, NOFF, CNOFF
    Gltf,  ///< glTF 2.0 JSON; buffers embedded as data: URIs or in files beside it
    Glb,   ///< glTF 2.0 binary container
};

/// The format's name for messages ("OBJ", "PLY", ...).
std::string_view meshFormatName(MeshFormat format);

/// The format a file name's extension stands for (.obj, .ply, ..., in any
/// case); empty for any other name.
std::optional<MeshFormat> meshFormatForExtension(const std::filesystem::path& path);

/// What parseMesh needs to know about the bytes beyond the bytes themselves.
struct MeshSource {
    /// Names the file in messages ("cube.obj:12: ..."); never a secret.
    std::string name;
    /// The folder a glTF's relative uris are resolved against.
    std::filesystem::path folder;
    /// The folders a glTF's buffers and images may be read from. Null: the
    /// bytes may name no other file (data: URIs still work).
    const base::ReadPolicy* policy = nullptr;
};

/// Parses `bytes`, the whole content of a mesh file, as `format`. The content
/// must match the format (a PLY begins with its magic line, a GLB with
/// `glTF`, a glTF with a JSON object, an OFF with its keyword, an STL is
/// binary of exactly 84 + 50·n bytes or ASCII beginning with `solid`);
/// anything else is an error saying what was expected. The result has at
/// most `maxTriangles` triangles (a file with more is refused before memory
/// is taken for them) and at most
/// three vertices per allowed triangle; every position is finite, every index
/// is in range and every normal is unit (computed from the triangles when the
/// file has none, or a zero or non-finite one). Memory and time are bounded
/// by the size of `bytes` (and of the files a glTF names, which together may
/// hold at most kMaxAssetFileBytes) and by `maxTriangles`. On failure returns
/// nothing and sets `error` to a message naming `source.name`. Never throws
/// for any content of `bytes`; the entry point for fuzzing.
std::optional<scene::Mesh> parseMesh(std::string_view bytes, MeshFormat format, const MeshSource& source,
                              std::size_t maxTriangles, std::string& error);

/// Reads the mesh file at `path` (already resolved by `policy`), choosing the
/// format by its extension, then parses it as parseMesh() does; any file it
/// names in turn (a glTF's buffers and images) must be allowed by `policy`
/// too. At most `maxTriangles` triangles. On failure returns nothing and sets
/// `error` to what went wrong.
std::optional<scene::Mesh> readMeshFile(const std::filesystem::path& path, const base::ReadPolicy& policy,
                                 std::size_t maxTriangles, std::string& error);

/// A mesh from arrays (LoadOptions::meshArrays), checked as a file's mesh
/// is: at most `maxTriangles` triangles and three vertices for each, every
/// index one of the vertices, every position finite as a float; drawn flat,
/// each triangle with its face's normal, as a mesh file without normals is
/// (the triangles then have vertices of their own). On failure returns nothing and sets
/// `error` to a message naming `name`.
std::optional<scene::Mesh> meshFromArrays(const std::vector<double>& positions, const std::vector<std::int64_t>& triangles,
                                          const std::string& name, std::size_t maxTriangles, std::string& error);

}  // namespace versor::io
