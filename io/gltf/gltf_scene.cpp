// A glTF 2.0 asset as a versor scene: its node tree as objects (parents,
// translation, rotation, scale or a fixed matrix), each node's mesh in the
// node's own coordinates, one animation's channels as glTF curves, played
// exactly as the spec says (animation.hpp, evaluateCurve), and a camera node
// to look through. The lights are versor's default rig, the output its
// defaults, and the length the animation's last key time.
//
// Every message names the glTF's JSON path of the fault
// ("animations[0].samplers[1].input: ..."), never the file's bytes.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "gltf/gltf_document.hpp"
#include "gltf/gltf_geometry.hpp"
#include "src/mesh_readers.hpp"
#include "gltf/gltf_scene.hpp"
#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/names.hpp"
#include "versor/base/file_access.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

namespace fs = std::filesystem;

/// A channel may hold at most this many keys (as a TOML object may).
constexpr std::size_t kMaxChannelKeys = base::Limits::maxKeysPerObject;
/// Morph target weights (and their tangents) are at most this in size, so
/// displaced vertices stay within versor's extent bound.
constexpr double kMaxWeight = 1e3;

/// A sampler's interpolation; glTF 2.0 (3.11) reads an absent one as LINEAR.
std::optional<CurveInterpolation> samplerInterpolation(const tinygltf::AnimationSampler& sampler) {
    if (sampler.interpolation.empty()) return CurveInterpolation::Linear;
    return parseCurveInterpolation(sampler.interpolation);
}

class GltfScene {
public:
    GltfScene(const tinygltf::Model& model, const MeshSource& source, const std::string& file, const LoadOptions& options,
              base::Diagnostics& diagnostics)
        : model_(model), source_(source), file_(file), options_(options), diagnostics_(diagnostics) {}

    /// The asset's objects alone (parents before children, each root without
    /// a parent) and its animation's length in scene seconds, to place in a
    /// TOML scene: curves start at `start` and play at `speed`, and the
    /// triangles drawn stay within `maxTriangles`.
    std::optional<GltfObjects> objects(double start, double speed, std::size_t maxTriangles) {
        start_ = start;
        speed_ = speed;
        maxTriangles_ = maxTriangles;
        if (!collectNodes() || !loadAnimation() || diagnostics_.hasErrors()) return std::nullopt;
        return GltfObjects{std::move(scene_.objects), length_ > 0 ? start + length_ / speed : 0, triangles_};
    }

    std::optional<Scene> build() {
        if (!collectNodes()) return std::nullopt;
        if (!loadAnimation()) return std::nullopt;
        if (!checkWorldExtent()) return std::nullopt;
        if (diagnostics_.hasErrors()) return std::nullopt;
        scene_.evaluationOrder.resize(scene_.objects.size());
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) scene_.evaluationOrder[i] = i;  // parents come first
        if (!chooseCamera()) return std::nullopt;
        if (options_.fps) scene_.output.fps = *options_.fps;  // --fps, over the extras' and versor's default
        const double frames = length_ > 0 ? frameCountForDuration(length_, scene_.output.fps, false) : 1;
        if (!(frames <= double(base::Limits::maxFrames))) {
            error(animationPath_, "the animation lasts " + std::to_string(length_) + " s, more than " +
                                      std::to_string(base::Limits::maxFrames) + " frames at " +
                                      std::to_string(std::llround(scene_.output.fps)) + " fps");
            return std::nullopt;
        }
        scene_.output.frameCount = std::max<std::int64_t>(1, std::llround(frames));
        // The last frame reaches the last key or a little past it, where glTF holds the last key.
        if (length_ > 0) scene_.output.endTime = length_;
        // versor's export of a loop: its frames, the closing key not drawn again (at the asset's own rate only).
        if (loopFrames_ && !options_.fps && length_ > 0) {
            scene_.output.frameCount = *loopFrames_;
            scene_.output.endTime = std::numeric_limits<double>::infinity();
        }
        return std::move(scene_);
    }

private:
    bool error(const std::string& path, std::string message) {
        diagnostics_.error({file_, 0, 0}, path, std::move(message));
        return false;
    }
    void warning(const std::string& path, std::string message) { diagnostics_.warning({file_, 0, 0}, path, std::move(message)); }
    // A reader's message names the file first ("anim.gltf: ..."): the diagnostic names it already.
    std::string withoutFileName(const std::string& message) const {
        const std::string prefix = base::printable(source_.name) + ": ";
        return message.starts_with(prefix) ? message.substr(prefix.size()) : message;
    }

    // --- Nodes ---------------------------------------------------------------

    // R of a matrix T·R·S (column-major): its first three columns with their
    // lengths (the scale) divided out, orthonormalized against rounding; a
    // mirroring matrix (negative determinant) counts its x scale negative.
    // Identity when the columns span no volume.
    static Quatd rotationOfMatrix(const std::array<double, 16>& m) {
        Vec3 x(m[0], m[1], m[2]);
        const Vec3 y0(m[4], m[5], m[6]), z0(m[8], m[9], m[10]);
        const double det = glm::dot(x, glm::cross(y0, z0));
        if (!std::isfinite(det) || !(std::abs(det) > 1e-300) || !(glm::length(x) > 0) || !(glm::length(y0) > 0)) return Quatd();
        if (det < 0) x = -x;
        x = glm::normalize(x);
        const Vec3 y = glm::normalize(y0 - x * glm::dot(x, y0));
        const Vec3 z = glm::cross(x, y);
        return fromMatrix(glm::dmat3(x, y, z));
    }

    // An asset versor exported keeps its frame rate and size in the scene's
    // extras ({"versor": {"fps": F, "size": [W, H]}}); values out of versor's
    // range are ignored with a warning, as another tool may have written them.
    void readOutputExtras(const tinygltf::Value& extras, const std::string& path) {
        if (!extras.IsObject() || !extras.Has("versor")) return;
        const tinygltf::Value& v = extras.Get("versor");
        if (!v.IsObject()) return;
        if (v.Has("fps")) {
            const tinygltf::Value& fps = v.Get("fps");
            if (fps.IsNumber() && fps.GetNumberAsDouble() > 0 && fps.GetNumberAsDouble() <= base::Limits::maxFps)
                scene_.output.fps = fps.GetNumberAsDouble();
            else warning(path + ".extras.versor.fps", "expected frames a second above 0 and at most 1000; ignored");
        }
        // A looping scene's export: N frames, its last key closing the loop at N / fps.
        if (v.Has("loop_frames")) {
            const tinygltf::Value& n = v.Get("loop_frames");
            if (n.IsInt() && n.GetNumberAsInt() >= 1 && n.GetNumberAsInt() <= base::Limits::maxFrames) loopFrames_ = n.GetNumberAsInt();
            else warning(path + ".extras.versor.loop_frames", "expected a frame count from 1 to " + std::to_string(base::Limits::maxFrames) + "; ignored");
        }
        if (v.Has("size")) {
            const tinygltf::Value& size = v.Get("size");
            const auto side = [&](int i) {
                return size.IsArray() && size.ArrayLen() == 2 && size.Get(i).IsInt() ? size.Get(i).GetNumberAsInt() : 0;
            };
            const int w = side(0), h = side(1);
            if (w >= 1 && h >= 1 && w <= base::Limits::maxSide && h <= base::Limits::maxSide && std::int64_t(w) * h <= base::Limits::maxPixels)
                scene_.output.width = w, scene_.output.height = h;
            else warning(path + ".extras.versor.size", "expected [width, height] in pixels versor can draw; ignored");
        }
    }

    bool collectNodes() {
        const std::size_t nodeCount = model_.nodes.size();
        std::vector<int> roots;
        if (!model_.scenes.empty()) {
            const int chosen = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(chosen) >= model_.scenes.size()) return error("scene", "the default scene does not exist");
            roots = model_.scenes[std::size_t(chosen)].nodes;
            readOutputExtras(model_.scenes[std::size_t(chosen)].extras, "scenes[" + std::to_string(chosen) + "]");
        } else {
            roots = parentlessNodes(model_);
            if (roots.empty() && nodeCount > 0) return error("nodes", "every node is another's child, so they form a cycle and no tree");
        }
        if (nodeCount > base::Limits::maxObjects)
            return error("nodes", "at most " + std::to_string(base::Limits::maxObjects) + " nodes, found " + std::to_string(nodeCount));
        objectOfNode_.assign(nodeCount, kNone);
        // Depth first without recursion, parents before children, each node
        // at most once (glTF nodes form trees: a node reached twice is an error).
        std::vector<std::pair<int, std::size_t>> stack;
        for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, kNone);
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || std::size_t(index) >= nodeCount)
                return error("nodes", "a scene or node names node " + std::to_string(index) + ", which does not exist");
            if (objectOfNode_[std::size_t(index)] != kNone)
                return error(nodePath(std::size_t(index)), "reached twice: glTF nodes must form trees, each with one parent");
            if (!addNode(std::size_t(index), parent)) return false;
            const std::size_t object = objectOfNode_[std::size_t(index)];
            const tinygltf::Node& node = model_.nodes[std::size_t(index)];
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.emplace_back(*c, object);
        }
        for (const std::size_t n : skinnedNodes_)
            if (!attachSkin(n)) return false;
        return true;
    }

    // --- Skins -------------------------------------------------------------------

    // Node `n`'s skin (glTF 2.0, "Skins"), once every node is an object: its
    // joints as objects, its inverse bind matrices (the identity when the
    // file gives none), and a check that the mesh names only joints it has.
    bool attachSkin(std::size_t n) {
        const tinygltf::Node& node = model_.nodes[n];
        const std::string path = "skins[" + std::to_string(node.skin) + "]";
        if (std::size_t(node.skin) >= model_.skins.size())
            return error(nodePath(n) + ".skin", "names skin " + std::to_string(node.skin) + ", which does not exist");
        Object& object = scene_.objects[objectOfNode_[n]];
        if (!object.mesh) {
            if (node.mesh < 0) warning(nodePath(n) + ".skin", "the node has a skin but no mesh; the skin is not used");
            return true;
        }
        if (object.mesh->skin.empty()) {
            warning(nodePath(n) + ".skin", "its mesh has no JOINTS_0 and WEIGHTS_0, so it is drawn as a mesh without a skin");
            return true;
        }
        auto& shared = skins_[std::size_t(node.skin)];
        if (!shared) {
            const tinygltf::Skin& skin = model_.skins[std::size_t(node.skin)];
            if (skin.joints.empty()) return error(path + ".joints", "a skin needs at least one joint");
            if (skin.joints.size() > base::Limits::maxJoints)
                return error(path + ".joints", "has " + std::to_string(skin.joints.size()) + " joints; versor skins with at most " +
                                                   std::to_string(base::Limits::maxJoints) + " joints a skin");
            auto out = std::make_shared<Skin>();
            out->path = path;
            for (std::size_t j = 0; j < skin.joints.size(); ++j) {
                const int joint = skin.joints[j];
                if (joint < 0 || std::size_t(joint) >= model_.nodes.size())
                    return error(path + ".joints[" + std::to_string(j) + "]", "names node " + std::to_string(joint) + ", which does not exist");
                if (objectOfNode_[std::size_t(joint)] == kNone)
                    return error(path + ".joints[" + std::to_string(j) + "]",
                                 "names node " + std::to_string(joint) + ", which is not in the scene drawn");
                out->joints.push_back(objectOfNode_[std::size_t(joint)]);
            }
            out->inverseBind.assign(skin.joints.size(), glm::dmat4(1));
            if (skin.inverseBindMatrices >= 0) {
                const std::string where = path + ".inverseBindMatrices";
                AccessorData m;
                if (const auto problem = accessors_.get(skin.inverseBindMatrices, 16, [&] { return where; }, m))
                    return error(where, stripUse(*problem, where));
                if (m.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return error(where, "inverse bind matrices must be floats");
                if (m.count < skin.joints.size())
                    return error(where, "holds " + std::to_string(m.count) + " matrices for " + std::to_string(skin.joints.size()) + " joints");
                for (std::size_t j = 0; j < skin.joints.size(); ++j)
                    for (int c = 0; c < 4; ++c)
                        for (int r = 0; r < 4; ++r) {
                            const double v = m.value(j, 4 * c + r);  // column-major, as every glTF matrix
                            if (!(std::abs(v) <= base::Limits::maxCoordinate))
                                return error(where, "matrix " + std::to_string(j) + " has a value that is not finite or beyond 1e9");
                            out->inverseBind[j][c][r] = v;
                        }
            }
            shared = std::move(out);
        }
        if (object.mesh->maxJoint >= shared->joints.size())
            return error(nodePath(n) + ".skin", "its mesh (" + object.meshName + ") names joint " + std::to_string(object.mesh->maxJoint) +
                                                    " of " + path + ", which has " + std::to_string(shared->joints.size()));
        object.skin = shared;
        return true;
    }

    static std::string nodePath(std::size_t i) { return "nodes[" + std::to_string(i) + "]"; }

    bool addNode(std::size_t index, std::size_t parent) {
        const tinygltf::Node& node = model_.nodes[index];
        Object object;
        object.name = node.name.empty() ? "node_" + std::to_string(index) : base::printable(node.name, 200);
        if (parent != kNone) object.parent = parent;
        std::string problem;
        glm::dmat4 local(1);
        if (!gltfLocalMatrix(model_, index, source_, local, problem)) return error(nodePath(index), withoutFileName(problem));
        if (!node.matrix.empty()) {
            std::array<double, 16> m{};
            for (std::size_t i = 0; i < 16; ++i) m[i] = node.matrix[i];
            object.matrix = m;
            // The matrix draws the node; its rotation is kept too, for what
            // reports rotations (sample, plot): glTF matrices are T·R·S.
            object.track.rotation = rotationOfMatrix(m);
        } else {
            if (!node.translation.empty()) object.position = {node.translation[0], node.translation[1], node.translation[2]};
            if (!node.scale.empty()) object.scale = {node.scale[0], node.scale[1], node.scale[2]};
            if (!node.rotation.empty())
                object.track.rotation =
                    *normalized(Quatd::fromXyzw(node.rotation[0], node.rotation[1], node.rotation[2], node.rotation[3]));
        }
        if (!withinLimits(nodePath(index), object.position, object.scale)) return false;
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model_.meshes.size())
                return error(nodePath(index) + ".mesh", "names mesh " + std::to_string(node.mesh) + ", which does not exist");
            object.mesh = meshOf(std::size_t(node.mesh), nodePath(index));
            if (diagnostics_.hasErrors()) return false;
            object.meshName = "meshes[" + std::to_string(node.mesh) + "]";
            object.color = baseColor(std::size_t(node.mesh));
            // Morph target weights: the node's, else the mesh's, else 0 (glTF 2.0, "Morph Targets").
            const std::size_t targets = object.mesh ? object.mesh->morphTargets.size() : 0;
            const std::vector<double>& given = !node.weights.empty() ? node.weights : model_.meshes[std::size_t(node.mesh)].weights;
            const std::string from = !node.weights.empty() ? nodePath(index) + ".weights" : object.meshName + ".weights";
            if (!given.empty() && given.size() != targets)
                return error(from, "holds " + std::to_string(given.size()) + " weights for " + std::to_string(targets) + " morph targets");
            for (const double w : given)
                if (!(std::abs(w) <= kMaxWeight)) return error(from, "a weight that is not finite or beyond 1e3");
            if (targets > 0) object.morphWeights = given.empty() ? std::vector<double>(targets, 0.0) : given;
        }
        if (node.camera >= 0) cameraNodes_.push_back(index);
        if (node.skin >= 0) skinnedNodes_.push_back(index);
        objectOfNode_[index] = scene_.objects.size();
        scene_.objects.push_back(std::move(object));
        return true;
    }

    bool withinLimits(const std::string& path, const Vec3& position, const Vec3& scale) {
        for (int a = 0; a < 3; ++a) {
            if (!(std::abs(position[a]) <= base::Limits::maxCoordinate))
                return error(path, "a translation beyond " + std::to_string(std::llround(base::Limits::maxCoordinate)) + " units");
            if (!(std::abs(scale[a]) <= base::Limits::maxScale)) return error(path, "a scale beyond 1e6");
        }
        return true;
    }

    // Each glTF mesh is read once, however many nodes draw it; every
    // instance counts against the scene's triangle budget.
    std::shared_ptr<const Mesh> meshOf(std::size_t meshIndex, const std::string& nodePathText) {
        auto it = meshes_.find(meshIndex);
        if (it == meshes_.end()) {
            Mesh mesh;
            std::string problem;
            const std::size_t left = maxTriangles_ - std::min(triangles_, maxTriangles_);
            if (!appendGltfMesh(model_, meshIndex, source_, left, mesh, problem, accessors_, images_) ||
                (!mesh.indices.empty() && !finishMesh(mesh, source_, left, problem))) {
                error("meshes[" + std::to_string(meshIndex) + "]", withoutFileName(problem));
                return nullptr;
            }
            it = meshes_.emplace(meshIndex, mesh.indices.empty() ? nullptr : std::make_shared<const Mesh>(std::move(mesh))).first;
        }
        if (it->second) {
            triangles_ += it->second->triangleCount();
            if (triangles_ > maxTriangles_) {
                error(nodePathText, "the scene's nodes draw more than " + std::to_string(maxTriangles_) + " triangles");
                return nullptr;
            }
        }
        return it->second;
    }

    // The mesh's colour: its first primitive's material's baseColorFactor
    // (versor shades an object in one colour; textures are not read).
    Vec3 baseColor(std::size_t meshIndex) const {
        const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
        if (mesh.primitives.empty()) return {0.8, 0.8, 0.8};
        const int material = mesh.primitives.front().material;
        if (material < 0 || std::size_t(material) >= model_.materials.size()) return {0.8, 0.8, 0.8};
        const std::vector<double>& f = model_.materials[std::size_t(material)].pbrMetallicRoughness.baseColorFactor;
        if (f.size() < 3 || !std::all_of(f.begin(), f.begin() + 3, [](double v) { return v >= 0 && v <= 1; })) return {0.8, 0.8, 0.8};
        // glTF's factors are linear; versor's colours are sRGB, as scene files write them.
        const auto srgb = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
        return {srgb(f[0]), srgb(f[1]), srgb(f[2])};
    }

    // --- The camera ------------------------------------------------------------

    // The camera node to look through: the one `--camera` names (a camera's
    // name, its node's name, or an index into `cameras`), else the first in
    // the node tree; none with "auto" or when the asset has none.
    bool chooseCamera() {
        const std::string& wanted = options_.camera;
        if (wanted == "auto") return true;
        std::optional<std::size_t> node;
        for (const std::size_t n : cameraNodes_) {
            const int camera = model_.nodes[n].camera;
            if (std::size_t(camera) >= model_.cameras.size())
                return error(nodePath(n) + ".camera", "names camera " + std::to_string(camera) + ", which does not exist");
            const bool named = wanted.empty() || model_.nodes[n].name == wanted || model_.cameras[std::size_t(camera)].name == wanted ||
                               wanted == std::to_string(camera);
            if (named && !node) node = n;
        }
        if (!node) {
            if (wanted.empty()) return true;
            std::string have;
            for (std::size_t i = 0; i < model_.cameras.size() && i < 20; ++i)
                have += (i ? ", " : "") + std::to_string(i) +
                        (model_.cameras[i].name.empty() ? "" : " (\"" + base::printable(model_.cameras[i].name, 60) + "\")");
            return error("cameras", "no camera in the scene's nodes is named or numbered " + base::printable(wanted) +
                                        (have.empty() ? "; the file has none" : "; the file has " + have) + " (or use --camera auto)");
        }
        const std::size_t n = *node;
        const std::size_t cameraIndex = std::size_t(model_.nodes[n].camera);
        const tinygltf::Camera& c = model_.cameras[cameraIndex];
        const std::string path = "cameras[" + std::to_string(cameraIndex) + "]";
        Camera camera;
        const auto projection = parseProjection(c.type);
        if (projection == Projection::Perspective) {
            const double yfov = c.perspective.yfov * 180 / 3.14159265358979323846;
            if (!(yfov > 0 && yfov < 180)) return error(path + ".perspective.yfov", "expected a vertical field of view above 0 and below pi");
            camera.fovDegrees = yfov;
        } else if (projection == Projection::Orthographic) {
            if (!(std::abs(c.orthographic.ymag) > 0 && std::abs(c.orthographic.ymag) <= base::Limits::maxCoordinate))
                return error(path + ".orthographic.ymag", "expected a half height above 0");
            camera.projection = Projection::Orthographic;
            camera.height = 2 * std::abs(c.orthographic.ymag);
        } else {
            return error(path + ".type", "expected " + base::listIn(kProjections, "\""));
        }
        // The node's pose at t = 0: glTF cameras look down their -z with +y up.
        std::vector<ObjectState> states;
        evaluateScene(scene_, 0, states);
        const glm::dmat4& world = states[objectOfNode_[n]].world;
        const glm::dvec3 position(world[3]);
        const glm::dvec3 forward = -glm::dvec3(world[2]), up = glm::dvec3(world[1]);
        if (!(glm::length(forward) > 1e-12) || !(glm::length(glm::cross(glm::normalize(forward), up)) > 1e-9))
            return error(nodePath(n), "the camera's node transform leaves it no view direction or no up");
        camera.position = position;
        camera.target = position + glm::normalize(forward);
        camera.up = glm::normalize(up);
        scene_.camera = camera;
        const Object& o = scene_.objects[objectOfNode_[n]];
        bool moving = o.track.curve || o.translationCurve || o.scaleCurve;
        for (std::size_t p = o.parent ? *o.parent : kNone; p != kNone && !moving; p = scene_.objects[p].parent.value_or(kNone))
            moving = scene_.objects[p].track.curve || scene_.objects[p].translationCurve || scene_.objects[p].scaleCurve;
        // An animated camera node carries the camera as a [camera] parent
        // does (follow = "pose"): its eye at the node's origin, looking down
        // the node's −z with its +y up, at every frame.
        if (moving) {
            scene_.camera->parent = objectOfNode_[n];
            scene_.camera->position = {0, 0, 0};
            scene_.camera->target = {0, 0, -1};
            scene_.camera->up = {0, 1, 0};
        }
        return true;
    }

    // --- The animation ---------------------------------------------------------

    bool loadAnimation() {
        if (model_.animations.empty()) {
            if (!options_.animation.empty()) return error("animations", "the file has no animations, so none named " + base::printable(options_.animation));
            return true;
        }
        std::size_t chosen = 0;
        if (!options_.animation.empty()) {
            const auto byName = std::find_if(model_.animations.begin(), model_.animations.end(),
                                             [&](const tinygltf::Animation& a) { return a.name == options_.animation; });
            std::size_t index = 0;
            const bool isIndex = std::all_of(options_.animation.begin(), options_.animation.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
                                 options_.animation.size() <= 9;
            if (byName != model_.animations.end()) chosen = std::size_t(byName - model_.animations.begin());
            else if (isIndex && (index = std::stoul(options_.animation)) < model_.animations.size()) chosen = index;
            else return error("animations", "no animation named or numbered " + base::printable(options_.animation) + "; the file has " +
                                                animationNames());
        }
        animationPath_ = "animations[" + std::to_string(chosen) + "]";
        const tinygltf::Animation& animation = model_.animations[chosen];
        std::map<std::pair<std::size_t, std::string>, std::string> targeted;  // node and path: the channel that animates it
        for (std::size_t c = 0; c < animation.channels.size(); ++c)
            if (!loadChannel(animation, c, targeted)) return false;
        return true;
    }

    std::string animationNames() const {
        std::string out;
        for (std::size_t i = 0; i < model_.animations.size() && i < 20; ++i)
            out += (i ? ", " : "") + std::to_string(i) +
                   (model_.animations[i].name.empty() ? "" : " (\"" + base::printable(model_.animations[i].name, 60) + "\")");
        return out;
    }

    bool loadChannel(const tinygltf::Animation& animation, std::size_t c,
                     std::map<std::pair<std::size_t, std::string>, std::string>& targeted) {
        const tinygltf::AnimationChannel& channel = animation.channels[c];
        const std::string path = animationPath_ + ".channels[" + std::to_string(c) + "]";
        const std::string& property = channel.target_path;
        if (channel.target_node < 0) return true;  // no node: an extension's target, which versor does not play
        if (std::size_t(channel.target_node) >= model_.nodes.size())
            return error(path + ".target.node", "names node " + std::to_string(channel.target_node) + ", which does not exist");
        const std::size_t nodeIndex = std::size_t(channel.target_node);
        if (property == "weights") return loadWeightsChannel(animation, channel, path, nodeIndex, targeted);
        if (property != "translation" && property != "rotation" && property != "scale")
            return error(path + ".target.path", "expected \"translation\", \"rotation\", \"scale\" or \"weights\"");
        if (!targeted.emplace(std::pair{nodeIndex, property}, path).second)
            return error(path, "animates the " + property + " of node " + std::to_string(nodeIndex) + " as " +
                                   targeted[{nodeIndex, property}] + " does; a node's property has one channel");
        const std::size_t object = objectOfNode_[nodeIndex];
        if (object == kNone) return true;  // a node outside the scene drawn: nothing moves
        if (!model_.nodes[nodeIndex].matrix.empty())
            return error(path, "animates node " + std::to_string(nodeIndex) + ", which has a matrix; glTF animates only nodes given by translation, rotation and scale");
        if (channel.sampler < 0 || std::size_t(channel.sampler) >= animation.samplers.size())
            return error(path + ".sampler", "names a sampler that does not exist");
        const std::string samplerPath = animationPath_ + ".samplers[" + std::to_string(channel.sampler) + "]";
        const tinygltf::AnimationSampler& sampler = animation.samplers[std::size_t(channel.sampler)];

        const auto interpolation = samplerInterpolation(sampler);
        if (!interpolation) return error(samplerPath + ".interpolation", "expected " + base::listIn(kCurveInterpolations, "\""));
        const CurveInterpolation interp = *interpolation;

        std::vector<double> times;
        if (!readTimes(sampler.input, samplerPath + ".input", times)) return false;
        const std::size_t perKey = interp == CurveInterpolation::CubicSpline ? 3 : 1;
        const int components = property == "rotation" ? 4 : 3;
        AccessorData out;
        if (const auto problem = accessors_.get(sampler.output, components, [&] { return samplerPath + ".output"; }, out))
            return error(samplerPath + ".output", stripUse(*problem, samplerPath + ".output"));
        if (out.count != times.size() * perKey)
            return error(samplerPath + ".output", "holds " + std::to_string(out.count) + " values for " + std::to_string(times.size()) +
                                                      " key times; " + sampler.interpolation + " needs " +
                                                      std::to_string(times.size() * perKey));
        if (property == "rotation" && out.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !out.normalized)
            return error(samplerPath + ".output", "rotations must be floats or normalized integers");
        length_ = std::max(length_, times.back());
        Object& target = scene_.objects[object];
        if (property == "rotation") {
            auto curve = std::make_shared<QuatCurve>();
            curve->times = std::move(times);
            curve->interp = interp;
            curve->channel = path;
            curve->start = start_;
            curve->speed = speed_;
            curve->values.resize(out.count);
            for (std::size_t i = 0; i < out.count; ++i) {
                const Quatd q = Quatd::fromXyzw(out.value(i, 0), out.value(i, 1), out.value(i, 2), out.value(i, 3));
                const bool tangent = perKey == 3 && i % 3 != 1;
                if (!std::isfinite(q.w()) || !std::isfinite(q.x()) || !std::isfinite(q.y()) || !std::isfinite(q.z()))
                    return error(samplerPath + ".output", "value " + std::to_string(i) + " is not finite");
                if (tangent) {
                    curve->values[i] = q;
                    continue;
                }
                const auto unit = normalized(q);
                if (!unit) return error(samplerPath + ".output", "key " + std::to_string(i / perKey) + " is the zero quaternion, which is no rotation");
                // Quantized keys sit slightly off the unit sphere: normalized
                // before a slerp (STEP and LINEAR need unit keys); a cubic
                // spline takes them as decoded and normalizes its result only
                // (glTF 2.0, Appendix C).
                curve->values[i] = perKey == 3 ? q : *unit;
            }
            target.track.curve = std::move(curve);
            return true;
        }
        auto curve = std::make_shared<Vec3Curve>();
        curve->times = std::move(times);
        curve->interp = interp;
        curve->channel = path;
        curve->start = start_;
        curve->speed = speed_;
        curve->values.resize(out.count);
        for (std::size_t i = 0; i < out.count; ++i) {
            const Vec3 v{out.value(i, 0), out.value(i, 1), out.value(i, 2)};
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                return error(samplerPath + ".output", "value " + std::to_string(i) + " is not finite");
            curve->values[i] = v;
        }
        for (std::size_t k = 0; k < curve->keyCount(); ++k) {
            const Vec3& v = curve->value(k);
            if (!withinLimits(samplerPath + ".output", property == "translation" ? v : Vec3{0, 0, 0},
                              property == "scale" ? v : Vec3{1, 1, 1}))
                return false;
        }
        (property == "translation" ? target.translationCurve : target.scaleCurve) = std::move(curve);
        return true;
    }

    // A `weights` channel: per key one weight per morph target of the node's
    // mesh (three sets for CUBICSPLINE), played like any channel.
    bool loadWeightsChannel(const tinygltf::Animation& animation, const tinygltf::AnimationChannel& channel, const std::string& path,
                            std::size_t nodeIndex, std::map<std::pair<std::size_t, std::string>, std::string>& targeted) {
        if (!targeted.emplace(std::pair{nodeIndex, std::string("weights")}, path).second)
            return error(path, "animates the weights of node " + std::to_string(nodeIndex) + " as " + targeted[{nodeIndex, "weights"}] +
                                   " does; a node's property has one channel");
        const std::size_t object = objectOfNode_[nodeIndex];
        if (object == kNone) return true;
        Object& target = scene_.objects[object];
        const std::size_t width = target.morphWeights.size();
        if (width == 0) return error(path, "animates the weights of node " + std::to_string(nodeIndex) + ", whose mesh has no morph targets");
        if (channel.sampler < 0 || std::size_t(channel.sampler) >= animation.samplers.size())
            return error(path + ".sampler", "names a sampler that does not exist");
        const std::string samplerPath = animationPath_ + ".samplers[" + std::to_string(channel.sampler) + "]";
        const tinygltf::AnimationSampler& sampler = animation.samplers[std::size_t(channel.sampler)];
        auto curve = std::make_shared<WeightsCurve>();
        const auto interpolation = samplerInterpolation(sampler);
        if (!interpolation) return error(samplerPath + ".interpolation", "expected " + base::listIn(kCurveInterpolations, "\""));
        curve->interp = *interpolation;
        if (!readTimes(sampler.input, samplerPath + ".input", curve->times)) return false;
        const std::size_t perKey = (curve->interp == CurveInterpolation::CubicSpline ? 3 : 1) * width;
        AccessorData out;
        if (const auto problem = accessors_.get(sampler.output, 1, [&] { return samplerPath + ".output"; }, out))
            return error(samplerPath + ".output", stripUse(*problem, samplerPath + ".output"));
        if (out.count != curve->times.size() * perKey)
            return error(samplerPath + ".output", "holds " + std::to_string(out.count) + " weights for " + std::to_string(curve->times.size()) +
                                                      " key times of " + std::to_string(width) + " morph targets; " +
                                                      std::string(nameOf(curve->interp)) +
                                                      " needs " + std::to_string(curve->times.size() * perKey));
        curve->values.resize(out.count);
        for (std::size_t i = 0; i < out.count; ++i) {
            curve->values[i] = out.value(i, 0);
            if (!(std::abs(curve->values[i]) <= kMaxWeight))
                return error(samplerPath + ".output", "weight " + std::to_string(i) + " is not finite or beyond 1e3");
        }
        curve->width = width;
        curve->channel = path;
        curve->start = start_;
        curve->speed = speed_;
        length_ = std::max(length_, curve->times.back());
        target.weightsCurve = std::move(curve);
        return true;
    }

    // checkAccessor names the use first; the diagnostic's path does already.
    static std::string stripUse(const std::string& problem, const std::string& use) {
        if (!problem.starts_with(use)) return problem;
        std::string rest = problem.substr(use.size());
        if (rest.starts_with(": ")) rest = rest.substr(2);
        else if (rest.starts_with(" ")) rest = rest.substr(1);
        return rest;
    }

    bool readTimes(int accessor, const std::string& path, std::vector<double>& times) {
        AccessorData in;
        if (const auto problem = accessors_.get(accessor, 1, [&] { return path; }, in)) return error(path, stripUse(*problem, path));
        if (in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return error(path, "key times must be floats");
        if (in.count == 0) return error(path, "has no key times");
        if (in.count > kMaxChannelKeys)
            return error(path, "at most " + std::to_string(kMaxChannelKeys) + " keys a channel, found " + std::to_string(in.count));
        times.resize(in.count);
        for (std::size_t i = 0; i < in.count; ++i) {
            times[i] = in.value(i, 0);
            if (!std::isfinite(times[i]) || times[i] < 0)
                return error(path, "key time " + std::to_string(i) + " is not a finite number of seconds from 0");
            if (i > 0 && !(times[i] > times[i - 1]))
                return error(path, "key times must increase strictly; time " + std::to_string(i) + " does not");
        }
        return true;
    }

    // Every vertex stays within maxWorldExtent of the origin at every time,
    // bounded from each node's largest translation and scale over its keys
    // (animation.hpp, localReach), as the TOML loader bounds its objects.
    bool checkWorldExtent() {
        std::vector<LocalReach> reach(scene_.objects.size());
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
            const Object& o = scene_.objects[i];
            const LocalReach parent = o.parent ? reach[*o.parent] : LocalReach{};
            const LocalReach local = localReach(o);
            reach[i] = {parent.scale * local.scale, parent.offset + parent.scale * local.offset};
            double meshRadius = 0;
            if (o.mesh) {
                for (const glm::dvec3& corner : {o.mesh->bounds.min, o.mesh->bounds.max}) meshRadius = std::max(meshRadius, glm::length(corner));
                // Each morph target adds at most its longest displacement times
                // 2·kMaxWeight (a cubic spline can overshoot its keys).
                for (const MorphTarget& t : o.mesh->morphTargets) {
                    double longest = 0;
                    for (const auto& d : t.positions) longest = std::max(longest, std::hypot(double(d[0]), double(d[1]), double(d[2])));
                    meshRadius += 2 * kMaxWeight * longest;
                }
            }
            const double extent = reach[i].offset + reach[i].scale * meshRadius;
            if (!(extent <= base::Limits::maxWorldExtent))
                return error(o.matrix || !o.translationCurve ? "nodes" : o.translationCurve->channel,
                             "with its parents' transforms, \"" + o.name + "\" may reach beyond 1e+12 units from the origin; versor draws scenes within that");
        }
        return true;
    }

    static constexpr std::size_t kNone = std::size_t(-1);
    const tinygltf::Model& model_;
    const MeshSource& source_;
    const std::string& file_;
    const LoadOptions& options_;
    base::Diagnostics& diagnostics_;
    Scene scene_;
    std::vector<std::size_t> objectOfNode_;
    std::vector<std::size_t> cameraNodes_;  ///< nodes with a camera, in tree order
    std::vector<std::size_t> skinnedNodes_;  ///< nodes with a skin, in tree order
    std::map<std::size_t, std::shared_ptr<const Skin>> skins_;  ///< each skin made once
    GltfImages images_;
    std::map<std::size_t, std::shared_ptr<const Mesh>> meshes_;
    std::size_t triangles_ = 0;
    double length_ = 0;
    std::optional<std::int64_t> loopFrames_;  ///< extras.versor.loop_frames of a looping export
    double start_ = 0, speed_ = 1;
    std::size_t maxTriangles_ = base::Limits::maxTriangles;
    CheckedAccessors accessors_{model_};
    std::string animationPath_ = "animations";
};
}  // namespace

std::optional<GltfObjects> importGltfObjects(std::string_view bytes, bool binary, const MeshSource& source,
                                             const std::string& animation, double start, double speed, std::size_t maxTriangles,
                                             base::Diagnostics& diagnostics) {
    const std::string file = source.name;
    try {
        tinygltf::Model model;
        std::string error;
        if (!loadGltfDocument(bytes, binary, source, model, error)) {
            const std::string prefix = base::printable(source.name) + ": ";
            diagnostics.error({file, 0, 0}, "", error.starts_with(prefix) ? error.substr(prefix.size()) : error);
            return std::nullopt;
        }
        LoadOptions options;
        options.animation = animation;
        return GltfScene(model, source, file, options, diagnostics).objects(start, speed, maxTriangles);
    } catch (const std::bad_alloc&) {
        diagnostics.error({file, 0, 0}, "", "not enough memory to read it");
        return std::nullopt;
    }
}

LoadResult loadGltfScene(std::string_view bytes, bool binary, const std::string& file, const std::string& baseDirectory,
                         const LoadOptions& options) {
    LoadResult result;
    base::ReadPolicy policy;
    for (const std::string& folder : options.allowRead)
        if (const base::Status allowed = policy.allow(folder); !allowed) result.diagnostics.error({file, 0, 0}, "", allowed.error().message);
    (void)policy.allow(baseDirectory);
    if (result.diagnostics.hasErrors()) return result;
    const MeshSource source{.name = fs::path(file).filename().string(), .folder = baseDirectory, .policy = &policy};
    try {
        tinygltf::Model model;
        std::string error;
        if (!loadGltfDocument(bytes, binary, source, model, error)) {
            const std::string prefix = base::printable(source.name) + ": ";
            result.diagnostics.error({file, 0, 0}, "", error.starts_with(prefix) ? error.substr(prefix.size()) : error);
            return result;
        }
        auto scene = GltfScene(model, source, file, options, result.diagnostics).build();
        if (scene) {
            scene->file = file;
            scene->name = outputNameFor(file);
            // What the render stamp hashes: the asset's bytes, and every file its uris named.
            scene->source = std::string(bytes);
            scene->inputFiles = policy.resolvedFiles();
            result.scene = std::move(scene);
        }
    } catch (const std::bad_alloc&) {
        result.diagnostics.error({file, 0, 0}, "", "not enough memory to read it");
    }
    return result;
}

}  // namespace versor::io::detail
