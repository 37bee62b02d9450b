#pragma once
// Triangle meshes: the built-in shapes generated in code, and mesh files
// (OBJ, STL, PLY, glTF and GLB geometry) read by versor's own narrow readers.
//
// Every mesh file is untrusted (CI renders scenes from pull requests), so the
// readers check every count against the bytes that are left before they
// allocate, every index against the vertex count, and every position for
// being finite; they stop at a triangle budget; and their messages name the
// file, the line (text formats) and the element, never quoting the file (but
// for the name of an unsupported required glTF extension, when it is an
// identifier).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

#include "versor/scene/file_access.hpp"
#include "versor/scene/material.hpp"

namespace versor::scene {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;  ///< unit
    glm::vec3 color;   ///< used when the mesh has vertex colours (the `axes` gizmo)
};

struct Bounds {
    glm::dvec3 min{0}, max{0};
    glm::dvec3 center() const { return (min + max) * 0.5; }
    double radius() const;  ///< of the sphere about center() that holds the box
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise outside
    bool hasVertexColors = false;
    /// Encloses a volume, so its back faces are never seen and can be culled.
    bool closed = false;
    Bounds bounds;
    /// glTF meshes read as a scene's: one part per primitive, with its
    /// material. Empty: one opaque part of every triangle, culled when `closed`.
    std::vector<MeshPart> parts;
    /// Per vertex when a part has a texture: the coordinates it samples
    /// (glTF's, (0, 0) at the image's top left).
    std::vector<std::array<float, 2>> texcoords;
    /// Per vertex when the mesh is skinned (glTF JOINTS_0 / WEIGHTS_0).
    std::vector<VertexSkin> skin;
    /// glTF morph targets, the vertex positions (and normals) they displace,
    /// each by the object's weight for it (applied before skinning).
    std::vector<MorphTarget> morphTargets;
    /// The largest joint index `skin` names (a skin must have more joints).
    std::uint16_t maxJoint = 0;
    /// An OBJ or PLY file without any normals: each triangle got its own
    /// vertices with its face's normal (flat, as STL), which validate says.
    bool flatNormalsDerived = false;

    std::size_t triangleCount() const { return indices.size() / 3; }
    /// Recomputes bounds from the vertices.
    void computeBounds();
};

/// Parameters of a built-in shape; each applies to the shapes that name it.
struct BuiltinParameters {
    int subdivisions = 3;  ///< icosphere: 20·4^n triangles
    int segments = 48;     ///< sphere, torus, cylinder, cone: around the axis
    int rings = 24;        ///< sphere: pole to pole; torus: around the tube
    double minorRadius = 0.35;  ///< torus tube radius (the ring radius is 1)
};

/// The names of the built-in meshes: cube, sphere, icosphere, torus,
/// cylinder, cone, plane, arrow, axes.
const std::vector<std::string>& builtinMeshNames();
bool isBuiltinMesh(const std::string& name);
/// Generates a built-in mesh. Sizes: cube spans −1..1 on each axis; sphere,
/// icosphere, cylinder and cone have radius 1 and span −1..1 in Y; torus lies
/// in the XZ plane with ring radius 1; plane spans −1..1 in X and Z facing +Y;
/// arrow runs from the origin to (1, 0, 0); axes are three unit arrows
/// coloured red (X), green (Y) and blue (Z).
Mesh makeBuiltinMesh(const std::string& name, const BuiltinParameters& parameters = {});
/// The triangles makeBuiltinMesh(name, parameters) will have, computed
/// without generating them.
std::size_t builtinTriangleCount(const std::string& name, const BuiltinParameters& parameters);
/// `parameters` with those that do not shape `name` reset to their defaults,
/// so equal shapes compare equal.
BuiltinParameters relevantParameters(const std::string& name, const BuiltinParameters& parameters);

/// The mesh file formats versor reads.
enum class MeshFormat {
    Obj,   ///< Wavefront OBJ text: `v` positions, `vn` normals, `f` polygons
    Stl,   ///< STL, binary or ASCII
    Ply,   ///< PLY: ascii, binary_little_endian or binary_big_endian
    Gltf,  ///< glTF 2.0 JSON; buffers embedded as data: URIs or in files beside it
    Glb,   ///< glTF 2.0 binary container
};

/// "OBJ", "STL", "PLY", "glTF" or "GLB", for messages.
std::string_view meshFormatName(MeshFormat format);

/// The format a file name's extension stands for (.obj, .stl, .ply, .gltf,
/// .glb, in any case); empty for any other name.
std::optional<MeshFormat> meshFormatForExtension(const std::filesystem::path& path);

/// What parseMesh needs to know about the bytes beyond the bytes themselves.
struct MeshSource {
    /// Names the file in messages ("cube.obj:12: ..."); never a secret.
    std::string name;
    /// The folder a glTF's relative uris are resolved against.
    std::filesystem::path folder;
    /// The folders a glTF's buffers and images may be read from. Null: the
    /// bytes may name no other file (data: URIs still work).
    const ReadPolicy* policy = nullptr;
};

/// Parses `bytes`, the whole content of a mesh file, as `format`. The content
/// must match the format (a PLY begins with its magic line, a GLB with
/// `glTF`, a glTF with a JSON object, an STL is binary of exactly 84 + 50·n
/// bytes or ASCII beginning with `solid`); anything else is an error saying
/// what was expected. The result has at most `maxTriangles` triangles (a
/// file with more is refused before memory is taken for them) and at most
/// three vertices per allowed triangle; every position is finite, every index
/// is in range and every normal is unit (computed from the triangles when the
/// file has none, or a zero or non-finite one). Memory and time are bounded
/// by the size of `bytes` (and of the files a glTF names, which together may
/// hold at most kMaxAssetFileBytes) and by `maxTriangles`. On failure returns
/// nothing and sets `error` to a message naming `source.name`. Never throws
/// for any content of `bytes`; the entry point for fuzzing.
std::optional<Mesh> parseMesh(std::string_view bytes, MeshFormat format, const MeshSource& source,
                              std::size_t maxTriangles, std::string& error);

/// Reads the mesh file at `path` (already resolved by `policy`), choosing the
/// format by its extension, then parses it as parseMesh() does; any file it
/// names in turn (a glTF's buffers and images) must be allowed by `policy`
/// too. At most `maxTriangles` triangles. On failure returns nothing and sets
/// `error` to what went wrong.
std::optional<Mesh> readMeshFile(const std::filesystem::path& path, const ReadPolicy& policy,
                                 std::size_t maxTriangles, std::string& error);

}  // namespace versor::scene
