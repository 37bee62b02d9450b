#pragma once
// What every mesh fuzz target does: parse the input as one format through
// parseMesh, the loader's own entry point, and check what its contract
// promises of a mesh it returns (scene/include/versor/scene/mesh.hpp): at
// most the triangle budget, at most three vertices per allowed triangle, finite
// positions, indices in range and unit normals. A broken promise traps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>

#include "versor/io/mesh_formats.hpp"

namespace versor::fuzz {

/// The budget the targets give parseMesh: far below a scene's 20,000,000
/// triangles, which a small glTF can reach by instancing one mesh many
/// times (and then needs gigabytes, as it may), yet large enough for any
/// input's own triangles to fit.
inline constexpr std::size_t kMeshFuzzTriangles = 200'000;

inline int fuzzMesh(const std::uint8_t* data, std::size_t size, io::MeshFormat format, const char* name) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    // No policy: a glTF may name no other file (data: URIs still work).
    const io::MeshSource source{name, "/nonexistent", nullptr};
    std::string error;
    const auto mesh = io::parseMesh(bytes, format, source, kMeshFuzzTriangles, error);
    if (!mesh) {
        if (error.empty()) __builtin_trap();  // a failure always says why
        return 0;
    }
    const std::size_t triangles = mesh->triangleCount();
    if (mesh->indices.size() % 3 != 0 || triangles > kMeshFuzzTriangles || mesh->vertices.size() > 3 * kMeshFuzzTriangles)
        __builtin_trap();
    for (const std::uint32_t i : mesh->indices)
        if (i >= mesh->vertices.size()) __builtin_trap();
    for (const scene::Vertex& v : mesh->vertices) {
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(v.position[k])) __builtin_trap();
        if (!(std::abs(glm::length(v.normal) - 1.0f) < 1e-3f)) __builtin_trap();
    }
    return 0;
}

}  // namespace versor::fuzz
