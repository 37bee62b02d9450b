#pragma once
// The glTF geometry reader's parts the glTF scene importer reuses.
#include <cstddef>
#include <map>
#include <memory>
#include <string>

#include <glm/mat4x4.hpp>

#include "gltf/gltf_document.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

/// The images a scene's meshes sample, each read once: by image index.
using GltfImages = std::map<int, std::shared_ptr<const TextureImage>>;

/// Appends every triangle primitive of mesh `meshIndex` of `model` to
/// `mesh`, in the mesh's own coordinates (points and lines skipped), within
/// `maxTriangles` for the whole of `mesh`, checking each accessor once for
/// all meshes through `accessors`: one part per primitive with its material
/// (its base colour image taken from `images`, or read into it), the
/// texcoords its texture samples, and JOINTS_0 / WEIGHTS_0. False with
/// `error` set otherwise.
bool appendGltfMesh(const tinygltf::Model& model, std::size_t meshIndex, const MeshSource& source, std::size_t maxTriangles,
                    Mesh& mesh, std::string& error, CheckedAccessors& accessors, GltfImages& images);

/// Node `nodeIndex`'s local matrix: its `matrix`, or T·R·S, each checked finite.
bool gltfLocalMatrix(const tinygltf::Model& model, std::size_t nodeIndex, const MeshSource& source, glm::dmat4& out,
                     std::string& error);

}  // namespace versor::io::detail
