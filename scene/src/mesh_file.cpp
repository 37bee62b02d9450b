// Mesh files through Assimp: OBJ, STL, PLY, glTF and the rest it reads.
// The node hierarchy is flattened (pre-transformed) into one triangle list;
// points and lines are dropped; smooth normals are generated when missing.
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>

#include "versor/scene/mesh.hpp"

namespace versor::scene {

std::optional<Mesh> readMeshFile(const std::filesystem::path& path, const ReadPolicy&, std::string& error) {
    Assimp::Importer importer;
    // Points and lines cannot be shaded; ask Assimp to drop them.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    const aiScene* scene = importer.ReadFile(
        path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_GenSmoothNormals |
                  aiProcess_PreTransformVertices | aiProcess_SortByPType | aiProcess_FindDegenerates);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
        error = importer.GetErrorString();
        if (error.empty()) error = "the file could not be read as a mesh";
        return std::nullopt;
    }
    Mesh mesh;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* part = scene->mMeshes[m];
        if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !part->HasNormals()) continue;
        const auto base = std::uint32_t(mesh.vertices.size());
        for (unsigned v = 0; v < part->mNumVertices; ++v) {
            const aiVector3D& p = part->mVertices[v];
            const aiVector3D& n = part->mNormals[v];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                error = "vertex " + std::to_string(v) + " of mesh " + std::to_string(m) + " is not finite";
                return std::nullopt;
            }
            glm::vec3 normal(n.x, n.y, n.z);
            const float length = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
            // A vertex only on degenerate faces has no normal; any unit vector will do.
            normal = (std::isfinite(length) && length > 0) ? normal / length : glm::vec3(0, 1, 0);
            mesh.vertices.push_back({glm::vec3(p.x, p.y, p.z), normal, glm::vec3(1)});
        }
        for (unsigned f = 0; f < part->mNumFaces; ++f) {
            const aiFace& face = part->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned i = 0; i < 3; ++i) mesh.indices.push_back(base + face.mIndices[i]);
        }
    }
    if (mesh.indices.empty()) {
        error = "the file has no triangles";
        return std::nullopt;
    }
    mesh.computeBounds();
    return mesh;
}

}  // namespace versor::scene
