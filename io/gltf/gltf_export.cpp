// Writing a scene as glTF 2.0 with tinygltf (the library that reads it).
//
// Each object is one node with translation, rotation and scale. versor's
// local transform T(p + c)·R(q)·R(o)·S(s)·T(−c) (pivot c, orient o) is one
// glTF TRS: rotation q·o, scale s, and translation p + c − (q·o)·(s ⊙ c),
// since T(a)·R·S·T(−c) = T(a − R·S·c)·R·S. No helper nodes are needed.
// Animated nodes get that TRS sampled at every frame time, as LINEAR keys.
#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"
#include "versor/base/number_text.hpp"
#include "versor/io/gltf_export.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/names.hpp"
#include "versor/io/scene_loader.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// Colours in versor's scenes are sRGB; glTF's factors and COLOR_0 are linear.
double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

class Writer {
public:
    Writer(const Scene& scene, ExportKeys keys) : scene_(scene), keys_(keys) {
        model_.asset.version = "2.0";
        model_.asset.generator = "versor";
        model_.buffers.emplace_back();
    }

    tinygltf::Model build() {
        writeNodes();
        writeAnimation();
        writeCamera();
        tinygltf::Scene s;
        for (std::size_t i = 0; i < scene_.objects.size(); ++i)
            if (!scene_.objects[i].parent) s.nodes.push_back(int(i));
        if (cameraNode_ >= 0) s.nodes.push_back(cameraNode_);
        // The frame rate and size, which glTF has no place for, as the scene's
        // extras: versor renders the asset as it rendered the scene, and other
        // players ignore them.
        tinygltf::Value::Object output;
        output["fps"] = tinygltf::Value(scene_.output.fps);
        // A looping scene's clip ends with the key that closes the loop (at
        // N / fps, the pose frame 0 shows again), so versor is told to draw
        // N frames, not N + 1.
        if (loops(scene_) && scene_.output.frameCount >= 2)
            output["loop_frames"] = tinygltf::Value(int(scene_.output.frameCount));
        output["size"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(scene_.output.width), tinygltf::Value(scene_.output.height)});
        tinygltf::Value::Object extras;
        extras["versor"] = tinygltf::Value(std::move(output));
        s.extras = tinygltf::Value(std::move(extras));
        model_.scenes.push_back(s);
        model_.defaultScene = 0;
        return std::move(model_);
    }

private:
    // --- Buffer, views and accessors ------------------------------------------

    template <class T>
    int view(const std::vector<T>& data, int target) {
        auto& bytes = model_.buffers[0].data;
        while (bytes.size() % 4) bytes.push_back(0);  // every component aligned (glTF 2.0, "Data Alignment")
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = bytes.size();
        v.byteLength = data.size() * sizeof(T);
        v.target = target;
        bytes.resize(bytes.size() + v.byteLength);
        std::memcpy(bytes.data() + v.byteOffset, data.data(), v.byteLength);
        model_.bufferViews.push_back(v);
        return int(model_.bufferViews.size()) - 1;
    }

    int accessor(int bufferView, int componentType, std::size_t count, int type, std::vector<double> min = {},
                 std::vector<double> max = {}) {
        tinygltf::Accessor a;
        a.bufferView = bufferView;
        a.componentType = componentType;
        a.count = count;
        a.type = type;
        a.minValues = std::move(min);
        a.maxValues = std::move(max);
        model_.accessors.push_back(a);
        return int(model_.accessors.size()) - 1;
    }

    int floats(const std::vector<float>& values, int type, int components, int target = 0, bool minMax = false) {
        std::vector<double> lo, hi;
        if (minMax && !values.empty()) {  // required for POSITION and animation inputs
            lo.assign(std::size_t(components), std::numeric_limits<double>::max());
            hi.assign(std::size_t(components), std::numeric_limits<double>::lowest());
            for (std::size_t i = 0; i < values.size(); ++i) {
                const std::size_t c = i % std::size_t(components);
                lo[c] = std::min(lo[c], double(values[i]));
                hi[c] = std::max(hi[c], double(values[i]));
            }
        }
        return accessor(view(values, target), TINYGLTF_COMPONENT_TYPE_FLOAT, values.size() / std::size_t(components), type, lo, hi);
    }

    // --- Meshes ---------------------------------------------------------------

    struct Geometry {
        int position = -1, normal = -1, color = -1, indices = -1;
    };

    // A mesh's accessors, written once however many objects draw it.
    const Geometry& geometryOf(const Mesh& mesh) {
        auto it = geometry_.find(&mesh);
        if (it != geometry_.end()) return it->second;
        std::vector<float> positions, normals, colors;
        positions.reserve(mesh.vertices.size() * 3);
        normals.reserve(mesh.vertices.size() * 3);
        for (const Vertex& v : mesh.vertices) {
            positions.insert(positions.end(), {v.position.x, v.position.y, v.position.z});
            normals.insert(normals.end(), {v.normal.x, v.normal.y, v.normal.z});
            if (mesh.hasVertexColors)
                colors.insert(colors.end(), {float(linear(v.color.x)), float(linear(v.color.y)), float(linear(v.color.z))});
        }
        Geometry g;
        g.position = floats(positions, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer, true);
        g.normal = floats(normals, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer);
        if (mesh.hasVertexColors) g.color = floats(colors, TINYGLTF_TYPE_VEC3, 3, kArrayBuffer);
        g.indices = accessor(view(mesh.indices, kElementArrayBuffer), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, mesh.indices.size(),
                             TINYGLTF_TYPE_SCALAR);
        return geometry_.emplace(&mesh, g).first->second;
    }

    // A glTF mesh holds its material, so a mesh drawn in two colours is two
    // glTF meshes over the same accessors.
    int meshOf(const Object& o) {
        const auto key = std::pair{o.mesh.get(), std::array<double, 3>{o.color.x, o.color.y, o.color.z}};
        if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;
        const Geometry& g = geometryOf(*o.mesh);
        tinygltf::Material material;
        material.name = o.name;
        material.pbrMetallicRoughness.baseColorFactor = {linear(o.color.x), linear(o.color.y), linear(o.color.z), 1};
        material.pbrMetallicRoughness.metallicFactor = 0;  // versor shades matte
        material.pbrMetallicRoughness.roughnessFactor = 1;
        // versor culls the back faces of closed meshes, and of a glTF part whose material is single-sided.
        material.doubleSided = o.mesh->parts.empty() ? !o.mesh->closed : o.mesh->parts.front().doubleSided;
        model_.materials.push_back(material);
        tinygltf::Primitive p;
        p.attributes["POSITION"] = g.position;
        p.attributes["NORMAL"] = g.normal;
        if (g.color >= 0) p.attributes["COLOR_0"] = g.color;
        p.indices = g.indices;
        p.material = int(model_.materials.size()) - 1;
        p.mode = TINYGLTF_MODE_TRIANGLES;
        tinygltf::Mesh mesh;
        mesh.name = o.meshName;
        mesh.primitives.push_back(p);
        model_.meshes.push_back(mesh);
        return meshes_[key] = int(model_.meshes.size()) - 1;
    }

    // --- Nodes and their motion -------------------------------------------------

    struct Trs {
        Vec3 translation, scale;
        Quatd rotation;
    };

    // The object's local transform at time t as one glTF TRS (see the top of this file).
    static Trs trsAt(const Object& o, double t) {
        const Quatd q = evaluateRotation(o.track, t);
        const Vec3 position = o.translationCurve ? evaluateCurve(*o.translationCurve, t) : o.position;
        const Vec3 scale = o.scaleCurve ? evaluateCurve(*o.scaleCurve, t) : o.scale;
        const Quatd r = q * o.orient;
        return {position + o.pivot - rotate(r, scale * o.pivot), scale, r};
    }

    static bool moves(const Object& o) { return !o.matrix && (o.track.animated() || o.translationCurve || o.scaleCurve); }

public:
    // Whether --keys source keys the object at its data file's samples.
    static bool keyedAtSamples(const Object& o) { return !o.overlayOf && o.track.samples && moves(o); }

    // The sample times within the render, [0, the last frame's time], and
    // those two ends where the samples span them: the asset then holds the
    // poses the render starts and ends with.
    static std::vector<std::pair<double, float>> sampleKeyTimes(const Scene& scene, const Object& o) {
        const std::vector<double>& samples = o.track.samples->times;
        const double end = scene.output.timeOfFrame(scene.output.frameCount - 1);
        std::vector<std::pair<double, float>> times;
        const auto add = [&](double t) {
            if (times.empty() || t > times.back().first) times.emplace_back(t, float(t));
        };
        if (samples.front() < 0 && samples.back() > 0) add(0);
        for (const double t : samples)
            if (t >= 0 && t <= end) add(t);
        if (samples.front() < end && samples.back() > end) add(end);
        if (times.empty()) add(std::clamp(0.0, samples.front(), samples.back()));  // every sample outside the render: its held pose
        return times;
    }

private:

    // The frames keyed: every frame, and for a looping scene the frame after
    // the last too (time N / fps, where the loop closes), so a player that
    // loops over the key range turns through the seam. A key whose float
    // time would not follow the one before (the last frame clamped a hair
    // after the one before it) is left out: glTF times strictly increase.
    static std::vector<std::pair<double, float>> keyTimes(const Scene& scene) {
        const std::int64_t frames = scene.output.frameCount + (loops(scene) ? 1 : 0);
        std::vector<std::pair<double, float>> times;
        for (std::int64_t f = 0; f < frames; ++f) {
            const double t = loops(scene) ? double(f) / scene.output.fps : scene.output.timeOfFrame(f);
            if (times.empty() || float(t) > times.back().second) times.emplace_back(t, float(t));
        }
        return times;
    }

    void writeNodes() {
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
            const Object& o = scene_.objects[i];
            tinygltf::Node node;
            node.name = o.name;
            if (o.matrix) {
                node.matrix.assign(o.matrix->begin(), o.matrix->end());
            } else {
                const Trs trs = trsAt(o, 0);
                node.translation = {trs.translation.x, trs.translation.y, trs.translation.z};
                node.rotation = {trs.rotation.x(), trs.rotation.y(), trs.rotation.z(), trs.rotation.w()};
                node.scale = {trs.scale.x, trs.scale.y, trs.scale.z};
            }
            if (o.mesh) node.mesh = meshOf(o);
            model_.nodes.push_back(node);
        }
        for (std::size_t i = 0; i < scene_.objects.size(); ++i)
            if (const auto parent = scene_.objects[i].parent) model_.nodes[*parent].children.push_back(int(i));
    }

    void writeAnimation() {
        if (scene_.output.frameCount < 2) return;
        const std::vector<std::pair<double, float>> frameKeys = keyTimes(scene_);
        tinygltf::Animation animation;
        animation.name = scene_.name;
        int frameInput = -1;  // the frame times' accessor, shared by every channel keyed at them
        for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
            const Object& o = scene_.objects[i];
            if (!moves(o)) continue;
            const bool atSamples = keys_ == ExportKeys::Source && keyedAtSamples(o);
            const std::vector<std::pair<double, float>> keys = atSamples ? sampleKeyTimes(scene_, o) : frameKeys;
            std::vector<float> times;
            for (const auto& key : keys) times.push_back(key.second);
            int ownInput = -1;
            int& input = atSamples ? ownInput : frameInput;
            const CurveInterpolation interp =
                atSamples && o.track.samples->interp == Interpolation::Step ? CurveInterpolation::Step : CurveInterpolation::Linear;
            std::vector<float> translation, rotation, scale;
            Quatd previous;
            for (std::size_t f = 0; f < keys.size(); ++f) {
                const Trs trs = trsAt(o, keys[f].first);
                // Consecutive keys on one hemisphere: the same rotations, and
                // a player that skips glTF's shorter-arc rule still turns right.
                const Quatd r = f > 0 && dot(previous, trs.rotation) < 0 ? -trs.rotation : trs.rotation;
                previous = r;
                translation.insert(translation.end(), {float(trs.translation.x), float(trs.translation.y), float(trs.translation.z)});
                rotation.insert(rotation.end(), {float(r.x()), float(r.y()), float(r.z()), float(r.w())});
                scale.insert(scale.end(), {float(trs.scale.x), float(trs.scale.y), float(trs.scale.z)});
            }
            const auto channel = [&](const std::vector<float>& values, int type, int components, const char* path) {
                // A channel whose keys never change is left out: the node's own TRS holds that value.
                bool changes = false;
                for (std::size_t k = std::size_t(components); k < values.size() && !changes; ++k)
                    changes = values[k] != values[k % std::size_t(components)];
                if (!changes) return;
                if (input < 0) input = floats(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);
                tinygltf::AnimationSampler sampler;
                sampler.input = input;
                sampler.output = floats(values, type, components);
                sampler.interpolation = nameOf(interp);
                animation.samplers.push_back(sampler);
                tinygltf::AnimationChannel c;
                c.sampler = int(animation.samplers.size()) - 1;
                c.target_node = int(i);
                c.target_path = path;
                animation.channels.push_back(c);
            };
            channel(translation, TINYGLTF_TYPE_VEC3, 3, "translation");
            channel(rotation, TINYGLTF_TYPE_VEC4, 4, "rotation");
            channel(scale, TINYGLTF_TYPE_VEC3, 3, "scale");
        }
        if (!animation.channels.empty()) model_.animations.push_back(animation);
    }

    // The scene's own camera, when it sets one; automatic framing depends on
    // the frame's aspect and is the renderer's, so it is not written.
    void writeCamera() {
        if (!scene_.camera) return;
        const Camera& c = *scene_.camera;
        tinygltf::Camera camera;
        const double aspect = double(scene_.output.width) / double(scene_.output.height);
        const double distance = glm::length(c.target - c.position);
        if (c.projection == Projection::Perspective) {
            camera.type = nameOf(Projection::Perspective);
            camera.perspective.yfov = c.fovDegrees * 3.14159265358979323846 / 180;
            camera.perspective.aspectRatio = aspect;
            // glTF requires znear; versor fits its own clip planes to the scene, so these only need to hold it.
            camera.perspective.znear = std::max(1e-6, distance * 1e-3);
            camera.perspective.zfar = std::max(1.0, distance * 1e4);
        } else {
            camera.type = nameOf(Projection::Orthographic);
            camera.orthographic.ymag = c.height / 2;
            camera.orthographic.xmag = c.height / 2 * aspect;
            camera.orthographic.znear = 0;
            camera.orthographic.zfar = std::max(1.0, distance * 1e3);
        }
        model_.cameras.push_back(camera);
        tinygltf::Node node;
        node.name = "camera";
        node.camera = 0;
        const Quatd pose = lookAt(c.target - c.position, c.up);  // looking down its -z, +y up, as glTF's cameras
        node.translation = {c.position.x, c.position.y, c.position.z};
        node.rotation = {pose.x(), pose.y(), pose.z(), pose.w()};
        model_.nodes.push_back(node);
        cameraNode_ = int(model_.nodes.size()) - 1;
    }

    const Scene& scene_;
    tinygltf::Model model_;
    std::map<const Mesh*, Geometry> geometry_;
    std::map<std::pair<const Mesh*, std::array<double, 3>>, int> meshes_;
    int cameraNode_ = -1;
    ExportKeys keys_;
};

}  // namespace

bool loops(const Scene& scene) {
    bool any = false;
    for (const Object& o : scene.objects) {
        if (o.overlayOf || o.matrix) continue;
        if (o.translationCurve || o.scaleCurve || o.track.curve) return false;  // glTF channels play once
        if (!o.track.animated()) continue;
        any = true;
        if (!o.track.endless()) return false;
    }
    return any;
}

namespace {
// Why an object keyed at its samples would play differently in glTF, or nothing.
std::optional<std::string> sampleKeysRefusal(const Scene& scene, const Object& o) {
    const std::string which = "\"" + o.name + "\"";
    const std::string instead = "; export with --keys frames, which bakes it one key a frame";
    const SampledRotations& samples = *o.track.samples;
    if (samples.interp == Interpolation::Cubic)
        return "--keys source: " + which + " interpolates its samples cubically, which glTF's CUBICSPLINE does not reproduce" + instead;
    if (o.track.loop != LoopMode::Hold)
        return "--keys source: " + which + " plays its samples with loop = \"" + std::string(nameOf(o.track.loop)) +
               "\", and keys at its samples play them once" + instead;
    if (o.pivot != Vec3(0, 0, 0))
        return "--keys source: " + which + " turns about a pivot, which moves its glTF translation along an arc between samples" + instead;
    if (o.scaleCurve) return "--keys source: " + which + " scales over time" + instead;
    if (const Vec3Curve* path = o.translationCurve.get()) {
        if (path->interp == CurveInterpolation::CubicSpline)
            return "--keys source: " + which + " moves along a cubic path (position_interp = \"cubic\"), which glTF's LINEAR keys cut" + instead;
        if (path->times != samples.times || path->interp != (samples.interp == Interpolation::Step ? CurveInterpolation::Step : CurveInterpolation::Linear))
            return "--keys source: " + which + " moves along a path keyed at other times or interpolated otherwise than its rotation" + instead;
    }
    const auto times = Writer::sampleKeyTimes(scene, o);
    if (times.size() > base::Limits::maxKeysPerObject)
        return "--keys source: " + which + " has " + std::to_string(times.size()) + " samples within the render, and glTF assets versor reads hold at most " +
               std::to_string(base::Limits::maxKeysPerObject) + " keys a channel; export a part with [output] frames or duration, or use --keys frames";
    for (std::size_t k = 1; k < times.size(); ++k)
        if (!(times[k].second > times[k - 1].second))
            return "--keys source: " + which + "'s samples at " + base::roundTripText(times[k - 1].first) + " s and " +
                   base::roundTripText(times[k].first) + " s are one time in glTF's float32 seconds" + instead +
                   ", or move the samples nearer time 0 with time_offset";
    return std::nullopt;
}
}  // namespace

std::optional<std::string> exportRefusal(const Scene& scene, ExportKeys keys) {
    // One limit for the writer and versor's own reader: an asset it writes, it reads.
    const std::int64_t frameKeys = scene.output.frameCount + (loops(scene) ? 1 : 0);
    const bool animated = std::any_of(scene.objects.begin(), scene.objects.end(), [](const Object& o) {
        return !o.overlayOf && !o.matrix && (o.track.animated() || o.translationCurve || o.scaleCurve);
    });
    const bool frameKeyed = std::any_of(scene.objects.begin(), scene.objects.end(), [&](const Object& o) {
        return !o.overlayOf && !o.matrix && (o.track.animated() || o.translationCurve || o.scaleCurve) &&
               !(keys == ExportKeys::Source && Writer::keyedAtSamples(o));
    });
    if (keys == ExportKeys::Source && scene.output.frameCount >= 2)
        for (const Object& o : scene.objects)
            if (Writer::keyedAtSamples(o))
                if (auto refusal = sampleKeysRefusal(scene, o)) return refusal;
    if (animated && frameKeyed && scene.output.frameCount >= 2 && frameKeys > std::int64_t(base::Limits::maxKeysPerObject))
        return "the animation is " + std::to_string(scene.output.frameCount) + " frames, a key each (" + std::to_string(frameKeys) +
               " keys a channel), and glTF assets versor reads hold at most " + std::to_string(base::Limits::maxKeysPerObject) +
               " keys a channel; export a part with [output] frames or duration, or fewer frames with --fps";
    // glTF has no camera that chases a node without turning with it, and a
    // camera written at one pose would show another animation than versor draws.
    if (scene.camera && scene.camera->follows())
        return "the camera follows an object (parent or target); versor export does not write a camera that moves";
    for (const Object& o : scene.objects) {
        if (o.overlayOf || !o.mesh) continue;
        const std::string which = "\"" + o.name + "\"";
        if (o.skin) return which + " is skinned (" + o.skin->path + "); versor export does not write skins";
        if (!o.mesh->morphTargets.empty()) return which + " has morph targets; versor export does not write morph targets";
        for (const MeshPart& part : o.mesh->parts) {
            if (part.texture) return which + " has a base colour texture; versor export does not write textures";
            if (part.alphaMode != AlphaMode::Opaque || part.alpha < 1)
                return which + " has a material that is not opaque; versor export writes opaque materials only";
            if (part.unlit) return which + " has an unlit material (KHR_materials_unlit); versor export writes lit ones only";
            if (part.doubleSided != o.mesh->parts.front().doubleSided)
                return which + " has single- and double-sided parts; versor export writes one material a mesh";
        }
    }
    return std::nullopt;
}

std::optional<std::string> exportGltf(const Scene& scene, bool binary, std::string& bytes, ExportKeys keys) {
    try {
        tinygltf::Model model = Writer(scene, keys).build();
        if (model.buffers[0].data.empty()) model.buffers.clear();  // nothing to store: no empty buffer (the spec forbids it)
        std::ostringstream out;
        tinygltf::TinyGLTF writer;
        if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) return std::string("the glTF writer failed");
        bytes = out.str();
        return std::nullopt;
    } catch (const std::bad_alloc&) {
        return std::string("not enough memory to write the glTF");
    }
}

}  // namespace versor::io
