// glTF 2.0 geometry, JSON (.gltf) and binary (.glb), as one mesh: the
// default scene (or scene 0), each node's matrix or TRS applied down the
// hierarchy into world-space triangles; TRIANGLES, TRIANGLE_STRIP and
// TRIANGLE_FAN primitives (points and lines skipped). Animation, skins and
// morph targets are not applied here (a glTF given as the scene itself is
// animated: gltf_scene.cpp). How the document is loaded, and what tinygltf
// is trusted with: gltf_document.cpp.
#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "gltf/gltf_document.hpp"
#include "gltf/gltf_geometry.hpp"
#include "versor/base/file_access.hpp"
#include "versor/quat/rotation.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

/// Morph targets of one mesh: each costs 24 bytes a vertex and a pass over
/// the vertices every frame.
constexpr std::size_t kMaxMorphTargets = 64;
/// Morph target displacements (targets × vertices) in one mesh: 24 bytes each.
constexpr std::size_t kMaxMorphValues = 8'000'000;

/// Pairs of a node's mesh and one of its primitives, triangles or not.
constexpr std::size_t kMaxPrimitiveInstances = 4'000'000;

class GltfGeometry {
public:
    GltfGeometry(const tinygltf::Model& model, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
                 std::string& error, CheckedAccessors& accessors, GltfImages* images = nullptr)
        : model_(model), source_(source), maxTriangles_(maxTriangles), mesh_(mesh), error_(error), accessors_(accessors),
          images_(images) {}

    bool build() {
        std::vector<Instance> instances;
        if (!collectInstances(instances)) return false;
        for (const Instance& instance : instances) {
            const tinygltf::Mesh& mesh = model_.meshes[std::size_t(instance.mesh)];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
                if (++primitiveInstances_ > kMaxPrimitiveInstances)
                    return fail("more than " + std::to_string(kMaxPrimitiveInstances) + " primitives in the scene's nodes");
                if (!addPrimitive(std::size_t(instance.mesh), p, instance.world)) return false;
            }
        }
        finishColors();
        return true;
    }

    /// Every primitive of mesh `meshIndex`, in the mesh's own coordinates.
    bool addMesh(std::size_t meshIndex) {
        if (meshIndex >= model_.meshes.size()) return fail("mesh " + std::to_string(meshIndex) + " does not exist");
        const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
            if (!addPrimitive(meshIndex, p, glm::dmat4(1))) return false;
        finishColors();
        if (!mesh_.skin.empty() && mesh_.skin.size() != mesh_.vertices.size())
            return fail("mesh " + std::to_string(meshIndex) + ": some primitives have JOINTS_0 and WEIGHTS_0 and others not; a skinned mesh's primitives must all have them");
        if (!mesh_.texcoords.empty()) mesh_.texcoords.resize(mesh_.vertices.size(), {0.0f, 0.0f});
        return true;
    }

    /// Node `index`'s matrix, or T·R·S, checked.
    bool nodeMatrix(std::size_t index, glm::dmat4& out) {
        if (index >= model_.nodes.size()) return fail("node " + std::to_string(index) + " does not exist");
        return localMatrix(model_.nodes[index], index, out);
    }

private:
    struct Instance {
        int mesh;
        glm::dmat4 world;
    };

    // The material's baseColorFactor (linear RGB); white without a usable one.
    glm::dvec3 baseColorFactor(int material) const {
        if (material < 0 || std::size_t(material) >= model_.materials.size()) return glm::dvec3(1);
        const std::vector<double>& f = model_.materials[std::size_t(material)].pbrMetallicRoughness.baseColorFactor;
        if (f.size() < 3 || !std::all_of(f.begin(), f.begin() + 3, [](double v) { return v >= 0 && v <= 1; })) return glm::dvec3(1);
        return {f[0], f[1], f[2]};
    }

    // versor's vertex colours are sRGB, as its scene files' colours are.
    static double srgb(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; }

    // Primitives of more than one colour, or with COLOR_0, make a mesh of
    // vertex colours; primitives of one colour leave the object's colour to
    // the scene.
    void noteColor(const glm::dvec3& factor) {
        if (!firstColor_) firstColor_ = factor;
        else if (*firstColor_ != factor) vertexColors_ = true;
    }
    void finishColors() { mesh_.hasVertexColors = mesh_.hasVertexColors || vertexColors_; }

    bool fail(const std::string& what) {
        error_ = at(source_, what);
        return false;
    }

    // What an accessor is for ("mesh 0 primitive 1 POSITION"), made into
    // text only for a message: a file may have millions of primitives.
    struct Use {
        std::size_t mesh, primitive;
        const char* attribute;  ///< null: the primitive itself
        std::string text() const {
            return "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive) +
                   (attribute ? " " + std::string(attribute) : "");
        }
    };

    // --- Nodes -------------------------------------------------------------

    bool collectInstances(std::vector<Instance>& out) {
        const std::size_t nodeCount = model_.nodes.size();
        std::vector<int> roots;
        if (!model_.scenes.empty()) {
            const int chosen = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(chosen) >= model_.scenes.size()) return fail("the default scene does not exist");
            roots = model_.scenes[std::size_t(chosen)].nodes;
        } else {
            roots = parentlessNodes(model_);  // no scene: every node that is no node's child
        }
        // Depth first without recursion (a chain of nodes can be as long as
        // the file allows); each node at most once, so the hierarchy is a
        // forest as glTF requires and no cycle or shared child can multiply
        // the work.
        std::vector<char> visited(nodeCount, 0);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, glm::dmat4(1));
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || std::size_t(index) >= nodeCount) return fail("a scene or node names node " + std::to_string(index) + ", which does not exist");
            if (visited[std::size_t(index)])
                return fail("node " + std::to_string(index) + " is reached twice: glTF nodes must form trees");
            visited[std::size_t(index)] = 1;
            const tinygltf::Node& node = model_.nodes[std::size_t(index)];
            glm::dmat4 local(1);
            if (!localMatrix(node, std::size_t(index), local)) return false;
            const glm::dmat4 world = parent * local;
            if (node.mesh >= 0) {
                if (std::size_t(node.mesh) >= model_.meshes.size())
                    return fail("node " + std::to_string(index) + " names a mesh that does not exist");
                out.push_back({node.mesh, world});
            }
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.emplace_back(*c, world);
        }
        return true;
    }

    // A node's matrix, or T·R·S (glTF 2.0, "Transformations").
    bool localMatrix(const tinygltf::Node& node, std::size_t index, glm::dmat4& out) {
        const auto which = [&] { return "node " + std::to_string(index) + ": "; };  // built only for a message
        const auto finite = [](const std::vector<double>& v) {
            return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        };
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16 || !finite(node.matrix)) return fail(which() + "matrix must be 16 finite numbers");
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) out[c][r] = node.matrix[std::size_t(4 * c + r)];  // column-major
            return true;
        }
        glm::dvec3 t(0), s(1);
        glm::dmat3 rotation(1);
        if (!node.translation.empty()) {
            if (node.translation.size() != 3 || !finite(node.translation)) return fail(which() + "translation must be 3 finite numbers");
            t = {node.translation[0], node.translation[1], node.translation[2]};
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3 || !finite(node.scale)) return fail(which() + "scale must be 3 finite numbers");
            s = {node.scale[0], node.scale[1], node.scale[2]};
        }
        if (!node.rotation.empty()) {
            const auto& q = node.rotation;  // x, y, z, w
            const std::optional<Quatd> unit =
                q.size() == 4 ? normalized(Quatd::fromXyzw(q[0], q[1], q[2], q[3])) : std::nullopt;
            if (!unit) return fail(which() + "rotation must be a quaternion x, y, z, w of non-zero finite length");
            rotation = toMatrix3(*unit);
        }
        out = glm::dmat4(1);
        for (int c = 0; c < 3; ++c) out[c] = glm::dvec4(rotation[c] * s[c], 0);
        out[3] = glm::dvec4(t, 1);
        return true;
    }

    // --- Accessors -----------------------------------------------------------

    bool accessor(int index, int components, const Use& use, AccessorData& out) {
        if (const auto problem = accessors_.get(index, components, [&] { return use.text(); }, out)) return fail(*problem);
        return true;
    }

    // --- Materials, textures and skins (a scene's meshes only) ---------------

    static bool finiteIn(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

    // The image `index` as the scene keeps it: its encoded bytes, read once
    // for every material that samples it.
    std::shared_ptr<const TextureImage> image(int index, const std::string& use) {
        const std::string path = "images[" + std::to_string(index) + "]";
        if (index < 0 || std::size_t(index) >= model_.images.size()) {
            fail(use + " names image " + std::to_string(index) + ", which does not exist");
            return nullptr;
        }
        if (const auto it = images_->find(index); it != images_->end()) return it->second;
        const tinygltf::Image& img = model_.images[std::size_t(index)];
        std::vector<unsigned char> bytes;
        if (img.bufferView >= 0) {
            if (const auto problem = imageBytes(img.bufferView, bytes)) {
                fail(path + ": " + *problem);
                return nullptr;
            }
        } else {
            bytes = img.image;
        }
        if (bytes.empty()) {
            fail(path + ": no image bytes could be read (" +
                 (img.bufferView >= 0 ? std::string("its bufferView is empty")
                  : img.uri.starts_with("data:") ? std::string("its data: URI is not base64")
                                                 : std::string("the file its uri names does not exist or is empty")) + ")");
            return nullptr;
        }
        auto out = std::make_shared<TextureImage>();
        out->path = path;
        out->file = img.bufferView >= 0 || img.uri.empty() || img.uri.starts_with("data:")
                        ? base::printable(source_.name)
                        : base::printable((source_.folder / img.uri).lexically_normal().string());
        out->mimeType = base::printable(img.mimeType, 40);
        out->bytes = std::move(bytes);
        images_->emplace(index, out);
        return out;
    }

    // The bytes of bufferView `view` for an image, checked to lie inside its
    // buffer; why not, or nothing.
    std::optional<std::string> imageBytes(int view, std::vector<unsigned char>& out) const {
        const std::string name = "bufferViews[" + std::to_string(view) + "]";
        if (std::size_t(view) >= model_.bufferViews.size()) return "its bufferView " + std::to_string(view) + " does not exist";
        const tinygltf::BufferView& v = model_.bufferViews[std::size_t(view)];
        if (v.buffer < 0 || std::size_t(v.buffer) >= model_.buffers.size()) return name + " names a buffer that does not exist";
        const std::vector<unsigned char>& data = model_.buffers[std::size_t(v.buffer)].data;
        if (v.byteOffset > data.size() || v.byteLength > data.size() - v.byteOffset)
            return name + ": byteOffset " + std::to_string(v.byteOffset) + " + byteLength " + std::to_string(v.byteLength) +
                   " lies past the end of its buffer (" + std::to_string(data.size()) + " bytes)";
        out.assign(data.begin() + std::ptrdiff_t(v.byteOffset), data.begin() + std::ptrdiff_t(v.byteOffset + v.byteLength));
        return std::nullopt;
    }

    // glTF sampler values are OpenGL's enums; any other is an error.
    bool readSampler(int index, TextureSampler& out) {
        if (index < 0) return true;  // glTF: repeat, filtering up to the viewer (versor: linear, mipmapped)
        const std::string path = "samplers[" + std::to_string(index) + "]";
        if (std::size_t(index) >= model_.samplers.size()) return fail("a texture names " + path + ", which does not exist");
        const tinygltf::Sampler& s = model_.samplers[std::size_t(index)];
        const auto wrap = [&](int v, int& slot, const char* key) {
            if (v != 33071 && v != 33648 && v != 10497)
                return fail(path + "." + key + ": expected 33071 (CLAMP_TO_EDGE), 33648 (MIRRORED_REPEAT) or 10497 (REPEAT)");
            slot = v;
            return true;
        };
        if (!wrap(s.wrapS, out.wrapS, "wrapS") || !wrap(s.wrapT, out.wrapT, "wrapT")) return false;
        if (s.magFilter != -1) {
            if (s.magFilter != 9728 && s.magFilter != 9729) return fail(path + ".magFilter: expected 9728 (NEAREST) or 9729 (LINEAR)");
            out.magFilter = s.magFilter;
        }
        if (s.minFilter != -1) {
            if (s.minFilter != 9728 && s.minFilter != 9729 && (s.minFilter < 9984 || s.minFilter > 9987))
                return fail(path + ".minFilter: expected 9728, 9729 or 9984 to 9987 (the MIPMAP filters)");
            out.minFilter = s.minFilter;
        }
        return true;
    }

    // A primitive's material as a part, and which texcoord set (with its
    // KHR_texture_transform) its base colour texture samples.
    struct TextureUse {
        int texCoord = -1;  ///< -1: no texture
        glm::dmat3 transform{1};
    };
    bool readMaterial(int index, MeshPart& part, TextureUse& use) {
        if (index < 0) return true;  // glTF's default material: opaque, single-sided, white
        const std::string path = "materials[" + std::to_string(index) + "]";
        if (std::size_t(index) >= model_.materials.size()) return fail("a primitive names " + path + ", which does not exist");
        const tinygltf::Material& m = model_.materials[std::size_t(index)];
        const std::vector<double>& f = m.pbrMetallicRoughness.baseColorFactor;
        if (f.size() == 4 && finiteIn(f[3], 0, 1)) part.alpha = float(f[3]);
        if (m.alphaMode == "OPAQUE" || m.alphaMode.empty()) part.alphaMode = AlphaMode::Opaque;
        else if (m.alphaMode == "MASK") part.alphaMode = AlphaMode::Mask;
        else if (m.alphaMode == "BLEND") part.alphaMode = AlphaMode::Blend;
        else return fail(path + ".alphaMode: expected \"OPAQUE\", \"MASK\" or \"BLEND\"");
        if (!finiteIn(m.alphaCutoff, 0, 1e9)) return fail(path + ".alphaCutoff: expected a number of at least 0");
        part.alphaCutoff = float(m.alphaCutoff);
        part.doubleSided = m.doubleSided;
        part.unlit = m.extensions.count("KHR_materials_unlit") > 0;
        const tinygltf::TextureInfo& info = m.pbrMetallicRoughness.baseColorTexture;
        if (info.index < 0) return true;
        const std::string texturePath = "textures[" + std::to_string(info.index) + "]";
        if (std::size_t(info.index) >= model_.textures.size())
            return fail(path + ".pbrMetallicRoughness.baseColorTexture names " + texturePath + ", which does not exist");
        const tinygltf::Texture& texture = model_.textures[std::size_t(info.index)];
        if (texture.source < 0) return fail(texturePath + " has no source image versor can read (only PNG and JPEG)");
        part.texture = image(texture.source, texturePath);
        if (!part.texture || !readSampler(texture.sampler, part.sampler)) return false;
        use.texCoord = info.texCoord;
        // KHR_texture_transform: uv' = T(offset) · R(rotation) · S(scale) · uv,
        // R turning (u, v) to (u cos r − v sin r, u sin r + v cos r); its
        // texCoord replaces the textureInfo's.
        if (const auto ext = info.extensions.find("KHR_texture_transform"); ext != info.extensions.end()) {
            const tinygltf::Value& t = ext->second;
            const std::string where = path + ".pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform";
            const auto pair = [&](const char* key, glm::dvec2& out) {
                if (!t.Has(key)) return true;
                const tinygltf::Value& v = t.Get(key);
                if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber() ||
                    !finiteIn(v.Get(0).GetNumberAsDouble(), -1e6, 1e6) || !finiteIn(v.Get(1).GetNumberAsDouble(), -1e6, 1e6))
                    return fail(where + "." + key + ": expected two numbers within 1e6");
                out = {v.Get(0).GetNumberAsDouble(), v.Get(1).GetNumberAsDouble()};
                return true;
            };
            glm::dvec2 offset(0), scale(1);
            double rotation = 0;
            if (!pair("offset", offset) || !pair("scale", scale)) return false;
            if (t.Has("rotation")) {
                const tinygltf::Value& r = t.Get("rotation");
                if (!r.IsNumber() || !finiteIn(r.GetNumberAsDouble(), -1e6, 1e6)) return fail(where + ".rotation: expected radians");
                rotation = r.GetNumberAsDouble();
            }
            if (t.Has("texCoord")) {
                const tinygltf::Value& c = t.Get("texCoord");
                if (!c.IsInt() || c.GetNumberAsInt() < 0) return fail(where + ".texCoord: expected a texcoord set, 0 or more");
                use.texCoord = c.GetNumberAsInt();
            }
            const double cr = std::cos(rotation), sr = std::sin(rotation);
            // Column-major: columns (sx cos, sx sin), (−sy sin, sy cos), (ox, oy).
            use.transform = glm::dmat3(glm::dvec3(scale.x * cr, scale.x * sr, 0), glm::dvec3(-scale.y * sr, scale.y * cr, 0),
                                       glm::dvec3(offset, 1));
        }
        if (use.texCoord < 0 || use.texCoord > 7) return fail(path + ": its base colour texture's texCoord must be 0 to 7");
        return true;
    }

    // A primitive's morph targets (glTF 2.0, "Morph Targets"): POSITION and
    // NORMAL displacements, as many targets as the mesh's other primitives.
    bool readTargets(const tinygltf::Primitive& primitive, std::size_t meshIndex, std::size_t primitiveIndex, std::size_t vertices,
                     std::vector<AccessorData>& positions, std::vector<AccessorData>& normals) {
        const auto name = [&] { return Use{meshIndex, primitiveIndex, nullptr}.text(); };
        const std::size_t n = primitive.targets.size();
        if (n > kMaxMorphTargets)
            return fail(name() + ": " + std::to_string(n) + " morph targets; versor draws at most " + std::to_string(kMaxMorphTargets));
        if (n > 0 && n * (mesh_.vertices.size() + vertices) > kMaxMorphValues)
            return fail(name() + ": its morph targets would hold more than " + std::to_string(kMaxMorphValues) +
                        " displacements (targets times vertices) in the mesh");
        if (mesh_.vertices.empty() && mesh_.morphTargets.empty()) mesh_.morphTargets.resize(n);
        if (n != mesh_.morphTargets.size())
            return fail(name() + ": has " + std::to_string(n) + " morph targets where the mesh's first primitive has " +
                        std::to_string(mesh_.morphTargets.size()) + "; glTF requires the same number in every primitive");
        positions.assign(n, AccessorData{});
        normals.assign(n, AccessorData{});
        for (std::size_t t = 0; t < n; ++t) {
            for (const auto& [attribute, index] : primitive.targets[t]) {
                if (attribute != "POSITION" && attribute != "NORMAL") continue;  // TANGENT and others: not drawn
                AccessorData& out = attribute == "POSITION" ? positions[t] : normals[t];
                if (!accessor(index, 3, Use{meshIndex, primitiveIndex, attribute == "POSITION" ? "morph target POSITION" : "morph target NORMAL"}, out))
                    return false;
                if (out.count != vertices) return fail(name() + ": morph target " + std::to_string(t) + " " + attribute + " and POSITION have different counts");
            }
        }
        return true;
    }

    // --- Primitives ----------------------------------------------------------

    bool addPrimitive(std::size_t meshIndex, std::size_t primitiveIndex, const glm::dmat4& world) {
        const tinygltf::Primitive& primitive = model_.meshes[meshIndex].primitives[primitiveIndex];
        const auto name = [&] { return Use{meshIndex, primitiveIndex, nullptr}.text(); };  // only for a message
        const int mode = primitive.mode;
        if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
            mode == TINYGLTF_MODE_LINE_STRIP)
            return true;  // nothing to shade
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return fail(name() + " has a mode glTF 2.0 does not define");
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) return true;  // glTF: skip a primitive without positions
        AccessorData positions, normals, indices;
        if (!accessor(position->second, 3, Use{meshIndex, primitiveIndex, "POSITION"}, positions)) return false;
        const auto normal = primitive.attributes.find("NORMAL");
        const bool haveNormals = normal != primitive.attributes.end();
        if (haveNormals) {
            if (!accessor(normal->second, 3, Use{meshIndex, primitiveIndex, "NORMAL"}, normals)) return false;
            if (normals.count != positions.count) return fail(name() + ": NORMAL and POSITION have different counts");
        }
        // The primitive's colour: its material's baseColorFactor times COLOR_0
        // (glTF 2.0, "Metallic-Roughness Material"), both linear.
        const glm::dvec3 factor = baseColorFactor(primitive.material);
        noteColor(factor);
        AccessorData colors;
        const auto color0 = primitive.attributes.find("COLOR_0");
        const bool haveColors = color0 != primitive.attributes.end();
        if (haveColors) {
            const int index = color0->second;
            const bool rgba = index >= 0 && std::size_t(index) < model_.accessors.size() &&
                              model_.accessors[std::size_t(index)].type == TINYGLTF_TYPE_VEC4;
            if (!accessor(index, rgba ? 4 : 3, Use{meshIndex, primitiveIndex, "COLOR_0"}, colors)) return false;
            if (colors.count != positions.count) return fail(name() + ": COLOR_0 and POSITION have different counts");
            if (colors.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !colors.normalized)
                return fail(name() + ": COLOR_0 must be floats or normalized unsigned bytes or shorts");
            vertexColors_ = true;
        }
        const bool indexed = primitive.indices >= 0;
        if (indexed) {
            if (!accessor(primitive.indices, 1, Use{meshIndex, primitiveIndex, "indices"}, indices)) return false;
            if (indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
                return fail(name() + " indices must be unsigned bytes, shorts or ints");
        }
        // A scene's mesh also carries the primitive's material, texcoords and skin.
        MeshPart part;
        TextureUse textureUse;
        AccessorData texcoords, joints, weights;
        /// Per morph target; count 0: the target has no such attribute (a
        /// vertex is read only when POSITION has some, so the counts are then above 0).
        std::vector<AccessorData> targetPositions, targetNormals;
        bool skinned = false;
        if (images_) {
            if (!readMaterial(primitive.material, part, textureUse)) return false;
            if (textureUse.texCoord >= 0) {
                const std::string attribute = "TEXCOORD_" + std::to_string(textureUse.texCoord);
                const auto found = primitive.attributes.find(attribute);
                if (found == primitive.attributes.end())
                    return fail(name() + ": its material's base colour texture samples " + attribute + ", which it does not have");
                if (!accessor(found->second, 2, Use{meshIndex, primitiveIndex, "TEXCOORD"}, texcoords)) return false;
                if (texcoords.count != positions.count) return fail(name() + ": " + attribute + " and POSITION have different counts");
                // Any component type: KHR_mesh_quantization allows integers, normalized or
                // not (a texture transform then scales them), and value() decodes each.
            }
            const auto j = primitive.attributes.find("JOINTS_0"), w = primitive.attributes.find("WEIGHTS_0");
            if ((j == primitive.attributes.end()) != (w == primitive.attributes.end()))
                return fail(name() + ": JOINTS_0 and WEIGHTS_0 must be given together");
            if (primitive.attributes.count("JOINTS_1") || primitive.attributes.count("WEIGHTS_1"))
                return fail(name() + ": more than four joints a vertex (JOINTS_1, WEIGHTS_1); versor skins with four");
            skinned = j != primitive.attributes.end();
            if (skinned) {
                if (!accessor(j->second, 4, Use{meshIndex, primitiveIndex, "JOINTS_0"}, joints)) return false;
                if (!accessor(w->second, 4, Use{meshIndex, primitiveIndex, "WEIGHTS_0"}, weights)) return false;
                if ((joints.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                     joints.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) || joints.normalized)
                    return fail(name() + ": JOINTS_0 must be unsigned bytes or shorts, not normalized");
                if (weights.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
                    !(weights.normalized && (weights.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                                             weights.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)))
                    return fail(name() + ": WEIGHTS_0 must be floats or normalized unsigned bytes or shorts");
                if (joints.count != positions.count || weights.count != positions.count)
                    return fail(name() + ": JOINTS_0, WEIGHTS_0 and POSITION have different counts");
                if (mesh_.skin.size() != mesh_.vertices.size())
                    return fail(name() + ": some primitives have JOINTS_0 and WEIGHTS_0 and others not; a skinned mesh's primitives must all have them");
            } else if (!mesh_.skin.empty()) {
                return fail(name() + ": some primitives have JOINTS_0 and WEIGHTS_0 and others not; a skinned mesh's primitives must all have them");
            }
            if (textureUse.texCoord >= 0) mesh_.texcoords.resize(mesh_.vertices.size(), {0.0f, 0.0f});
            if (!readTargets(primitive, meshIndex, primitiveIndex, positions.count, targetPositions, targetNormals)) return false;
        }
        part.firstIndex = mesh_.indices.size();

        const std::size_t corners = indexed ? indices.count : positions.count;
        const std::size_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners >= 3 ? corners - 2 : 0;
        if (triangles == 0) return true;
        // Refused before anything is taken for it.
        if (!withinBudget(mesh_.triangleCount(), triangles, maxTriangles_)) return fail(tooManyTriangles(maxTriangles_));

        // Only the vertices the triangles use are taken (and checked), each
        // once: a primitive's cost is bounded by its triangles, however large
        // (or shared between primitives) its POSITION accessor is.
        constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
        const bool dense = positions.count <= 2 * corners + 1024;
        std::vector<std::uint32_t> denseMap(dense ? positions.count : 0, kUnseen);
        std::unordered_map<std::size_t, std::uint32_t> sparseMap;
        if (!dense) sparseMap.reserve(std::min(corners, std::size_t(1) << 24));

        const glm::dmat3 linear(world);
        const double determinant = glm::determinant(linear);
        const bool normalsTransform = haveNormals && std::isfinite(determinant) && determinant != 0;
        const glm::dmat3 normalMatrix = normalsTransform ? glm::transpose(glm::inverse(linear)) : glm::dmat3(1);
        // A mirroring transform turns counter-clockwise into clockwise (glTF 2.0, "Transformations").
        const bool flip = determinant < 0;

        const auto vertexFor = [&](std::size_t corner, std::uint32_t& out) {
            const std::size_t v = indexed ? indices.index(corner) : corner;
            if (v >= positions.count)
                return fail(name() + ": index " + std::to_string(corner) + " is past the " + std::to_string(positions.count) +
                            " vertices of POSITION");
            std::uint32_t* slot = dense ? &denseMap[v] : &sparseMap.try_emplace(v, kUnseen).first->second;
            if (*slot != kUnseen) {
                out = *slot;
                return true;
            }
            const glm::dvec3 local(positions.value(v, 0), positions.value(v, 1), positions.value(v, 2));
            if (!std::isfinite(local.x) || !std::isfinite(local.y) || !std::isfinite(local.z))
                return fail(name() + ": POSITION vertex " + std::to_string(v) + " is not finite");
            const glm::dvec3 placed = glm::dvec3(world * glm::dvec4(local, 1));
            Vertex vertex{glm::vec3(0), glm::vec3(0), glm::vec3(1)};
            for (int c = 0; c < 3; ++c) {
                const double shade = factor[c] * (haveColors ? colors.value(v, c) : 1.0);
                vertex.color[c] = float(srgb(std::isfinite(shade) ? std::clamp(shade, 0.0, 1.0) : 0.0));
            }
            for (int axis = 0; axis < 3; ++axis)
                if (!toFiniteFloat(placed[axis], vertex.position[axis]))
                    return fail(name() + ": POSITION vertex " + std::to_string(v) + " is not finite once its node's transform is applied");
            if (normalsTransform) {
                const glm::dvec3 n = normalMatrix * glm::dvec3(normals.value(v, 0), normals.value(v, 1), normals.value(v, 2));
                // Not finite, or out of a float's range: left zero, computed later.
                for (int axis = 0; axis < 3; ++axis)
                    if (!toFiniteFloat(n[axis], vertex.normal[axis])) vertex.normal = glm::vec3(0);
            }
            if (textureUse.texCoord >= 0) {
                const glm::dvec3 uv = textureUse.transform * glm::dvec3(texcoords.value(v, 0), texcoords.value(v, 1), 1);
                std::array<float, 2> at{0.0f, 0.0f};
                if (!toFiniteFloat(uv.x, at[0]) || !toFiniteFloat(uv.y, at[1]))
                    return fail(name() + ": TEXCOORD vertex " + std::to_string(v) + " is not finite");
                mesh_.texcoords.resize(mesh_.vertices.size(), {0.0f, 0.0f});
                mesh_.texcoords.push_back(at);
            }
            if (skinned) {
                // Weights normalized to sum 1 (glTF 2.0, "Skinned Mesh
                // Attributes"); a vertex whose weights are all 0 follows no
                // joint, which no picture can show.
                VertexSkin s;
                double sum = 0;
                for (int c = 0; c < 4; ++c) {
                    const double weight = weights.value(v, c);
                    if (!(weight >= 0 && weight <= 1e6))
                        return fail(name() + ": WEIGHTS_0 vertex " + std::to_string(v) + " has a weight that is negative or not finite");
                    sum += weight;
                }
                if (!(sum > 0)) return fail(name() + ": WEIGHTS_0 vertex " + std::to_string(v) + " has no weight above 0");
                for (int c = 0; c < 4; ++c) {
                    s.weights[std::size_t(c)] = float(weights.value(v, c) / sum);
                    const double index = joints.value(v, c);
                    // A joint of weight 0 may be any index: it is not used.
                    const std::uint16_t j = s.weights[std::size_t(c)] > 0 ? std::uint16_t(index) : 0;
                    if (s.weights[std::size_t(c)] > 0) mesh_.maxJoint = std::max(mesh_.maxJoint, j);
                    s.joints[std::size_t(c)] = j;
                }
                mesh_.skin.push_back(s);
            }
            for (std::size_t t = 0; t < targetPositions.size(); ++t) {
                MorphTarget& target = mesh_.morphTargets[t];
                std::array<float, 3> d{0, 0, 0}, n{0, 0, 0};
                for (int c = 0; c < 3; ++c) {
                    if (targetPositions[t].count > 0 && !toFiniteFloat(targetPositions[t].value(v, c), d[std::size_t(c)]))
                        return fail(name() + ": morph target " + std::to_string(t) + " POSITION vertex " + std::to_string(v) + " is not finite");
                    if (targetNormals[t].count > 0 && !toFiniteFloat(targetNormals[t].value(v, c), n[std::size_t(c)]))
                        return fail(name() + ": morph target " + std::to_string(t) + " NORMAL vertex " + std::to_string(v) + " is not finite");
                }
                target.positions.push_back(d);
                target.normals.push_back(n);
            }
            *slot = out = std::uint32_t(mesh_.vertices.size());
            mesh_.vertices.push_back(vertex);
            return true;
        };

        // No reserve() here: it allocates exactly what it is asked for, so
        // one per primitive would copy the whole mesh for each of many small
        // instances; insert() grows geometrically.
        for (std::size_t t = 0; t < triangles; ++t) {
            // The corners of triangle t (glTF 2.0, "Meshes", topology types).
            std::size_t c[3];
            if (mode == TINYGLTF_MODE_TRIANGLES) c[0] = 3 * t, c[1] = 3 * t + 1, c[2] = 3 * t + 2;
            else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) c[0] = t, c[1] = t + 1 + t % 2, c[2] = t + 2 - t % 2;
            else c[0] = t + 1, c[1] = t + 2, c[2] = 0;  // fan
            std::uint32_t v[3];
            for (int k = 0; k < 3; ++k)
                if (!vertexFor(c[k], v[k])) return false;
            if (flip) std::swap(v[1], v[2]);
            mesh_.indices.insert(mesh_.indices.end(), {v[0], v[1], v[2]});
        }
        if (images_) {
            part.indexCount = mesh_.indices.size() - part.firstIndex;
            mesh_.parts.push_back(std::move(part));
        }
        return true;
    }

    const tinygltf::Model& model_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    Mesh& mesh_;
    std::string& error_;
    std::size_t primitiveInstances_ = 0;
    CheckedAccessors& accessors_;
    GltfImages* images_;  ///< set for a scene's meshes: parts, texcoords and skins are read
    std::optional<glm::dvec3> firstColor_;
    bool vertexColors_ = false;
};

}  // namespace

bool readGltf(std::string_view bytes, bool binary, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
              std::string& error) {
    tinygltf::Model model;
    if (!loadGltfDocument(bytes, binary, source, model, error)) return false;
    CheckedAccessors accessors(model);
    return GltfGeometry(model, source, maxTriangles, mesh, error, accessors).build();
}

bool appendGltfMesh(const tinygltf::Model& model, std::size_t meshIndex, const MeshSource& source, std::size_t maxTriangles,
                    Mesh& mesh, std::string& error, CheckedAccessors& accessors, GltfImages& images) {
    return GltfGeometry(model, source, maxTriangles, mesh, error, accessors, &images).addMesh(meshIndex);
}

bool gltfLocalMatrix(const tinygltf::Model& model, std::size_t nodeIndex, const MeshSource& source, glm::dmat4& out,
                     std::string& error) {
    Mesh unused;
    CheckedAccessors accessors(model);
    return GltfGeometry(model, source, 0, unused, error, accessors).nodeMatrix(nodeIndex, out);
}

}  // namespace versor::io::detail
