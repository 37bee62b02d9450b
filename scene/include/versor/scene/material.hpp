#pragma once
// What a glTF asset's materials and skins say, as versor draws them: a
// mesh's parts (one per glTF primitive) with their material, the base
// colour image each may sample (kept encoded: only the renderer decodes it),
// and a skin's joints. Meshes from TOML scenes and other formats have none
// of this and are drawn as before.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

namespace versor::scene {

/// glTF 2.0 `alphaMode`.
enum class AlphaMode { Opaque, Mask, Blend };

/// A glTF image as the asset holds it: PNG or JPEG bytes, decoded by the
/// renderer when it draws (so loading, validating and sampling a scene never
/// decode an image).
struct TextureImage {
    std::string path;  ///< "images[0]", for messages
    std::string file;  ///< the file its bytes came from: the asset itself when embedded
    std::string mimeType;  ///< as the asset says, possibly empty
    std::vector<unsigned char> bytes;  ///< encoded; at most kMaxAssetFileBytes with the asset
};

/// A glTF sampler's settings, as their glTF (= OpenGL) enum values.
struct TextureSampler {
    int magFilter = 9729;  ///< LINEAR
    int minFilter = 9987;  ///< LINEAR_MIPMAP_LINEAR
    int wrapS = 10497;     ///< REPEAT
    int wrapT = 10497;
    bool operator<(const TextureSampler& o) const {
        return std::array{magFilter, minFilter, wrapS, wrapT} < std::array{o.magFilter, o.minFilter, o.wrapS, o.wrapT};
    }
    bool operator==(const TextureSampler&) const = default;
};

/// A part of a mesh drawn with one material: triangles
/// [firstIndex / 3, (firstIndex + indexCount) / 3) of its index list.
struct MeshPart {
    std::size_t firstIndex = 0, indexCount = 0;
    float alpha = 1;  ///< baseColorFactor's alpha
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;  ///< false: back faces are culled
    bool unlit = false;        ///< KHR_materials_unlit: the base colour without lighting
    /// baseColorTexture's image, sampled at the mesh's texcoords (the set
    /// and KHR_texture_transform applied when the mesh was read).
    std::shared_ptr<const TextureImage> texture;
    TextureSampler sampler;
};

/// The joints and weights of one vertex (glTF JOINTS_0 and WEIGHTS_0):
/// indices into the skin's joints, weights summing to 1.
struct VertexSkin {
    std::array<std::uint16_t, 4> joints{};
    std::array<float, 4> weights{1, 0, 0, 0};
};

/// A glTF morph target (glTF 2.0, "Morph Targets"): per vertex of the mesh,
/// what it adds to the position and the normal at weight 1.
struct MorphTarget {
    std::vector<std::array<float, 3>> positions;  ///< one per vertex
    std::vector<std::array<float, 3>> normals;    ///< one per vertex, or empty: no NORMAL target
};

/// A glTF skin (glTF 2.0, "Skins"): a skinned vertex is drawn at
/// Σ wᵢ · world(jointᵢ) · inverseBindᵢ · v, and the skinned object's own
/// transform is not applied.
struct Skin {
    std::string path;                      ///< "skins[0]", for messages
    std::vector<std::size_t> joints;       ///< indices into Scene::objects
    std::vector<glm::dmat4> inverseBind;   ///< one per joint; the identity when the file gives none
};

}  // namespace versor::scene
