#pragma once
// Triangle meshes: the built-in shapes generated in code, and mesh files read
// by versor's own narrow readers (io/src/mesh_formats.cpp lists the formats).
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


}  // namespace versor::scene
