#pragma once
// The scene model: what a scene file says, validated and in versor's units
// (radians, seconds, unit quaternions). The loader builds it; animation
// evaluation and the renderer read it. Nothing here knows about TOML.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "versor/quat/quaternion.hpp"
#include "versor/scene/diagnostics.hpp"
#include "versor/scene/easing.hpp"
#include "versor/scene/mesh.hpp"

namespace versor::scene {

using Vec3 = Vector3<double>;

struct Output {
    int width = 640;
    int height = 480;
    double fps = 30;
    std::int64_t frameCount = 1;  ///< resolved from frames, duration or the last key
    int samples = 4;              ///< anti-aliasing samples per pixel
    std::array<double, 4> background = {0.1, 0.1, 0.12, 1.0};  ///< RGBA in 0..1
    bool transparent() const { return background[3] < 1.0; }
    double timeOfFrame(std::int64_t frame) const { return double(frame) / fps; }
};

enum class Projection { Perspective, Orthographic };

struct Camera {
    Vec3 position{4, 3, 5};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    Projection projection = Projection::Perspective;
    double fovDegrees = 40;  ///< vertical field of view (perspective)
    double height = 3;       ///< world units visible vertically (orthographic)
};

enum class LightType { Directional, Ambient };

struct Light {
    LightType type = LightType::Directional;
    Vec3 direction{-1, -2, -1};  ///< the direction the light travels (directional)
    Vec3 color{1, 1, 1};
    double intensity = 1;
};

enum class Interpolation { Step, Linear, Cubic };
enum class LoopMode { Hold, Repeat, PingPong, Continue };
enum class Shading { Smooth, Flat };

/// One keyframe of a rotation track.
struct Key {
    double time = 0;       ///< seconds
    Quatd rotation;        ///< unit
    /// Set when the key was written as axis + angle, which keeps the angle
    /// beyond ±180° (two consecutive keys about one axis turn through it).
    std::optional<Vec3> axis;
    double angle = 0;      ///< radians, meaningful with `axis`
    Interpolation interp = Interpolation::Linear;  ///< of the segment leaving this key
    Easing ease;           ///< of the segment leaving this key
    int turns = 0;         ///< whole turns added to the segment leaving this key
    std::string path;      ///< "object[0].keys[2]", for messages
    SourceLocation where;
};

/// The motion of the segment from key k to key k+1 when it is a rotation
/// about one body axis: q(s) = q_k · R(axis, angle · s).
struct Segment {
    Vec3 axis{1, 0, 0};  ///< unit, in the body frame of key k
    double angle = 0;    ///< radians, any size (turns included)
};

struct Spin {
    Vec3 axis{0, 1, 0};  ///< unit
    double speed = 0;    ///< radians per second
};

/// Rotations sampled at given times, as an attitude log holds them: keys
/// read from a data file. Kept as two flat arrays (40 bytes a sample, no
/// per-sample heap object), so an hour of a 1 kHz log fits in 144 MB and a
/// time is found by binary search.
struct SampledRotations {
    std::vector<double> times;     ///< seconds in the scene, strictly increasing
    std::vector<Quatd> rotations;  ///< unit; consecutive ones on one hemisphere unless the scene keeps the signs
    Interpolation interp = Interpolation::Linear;
    std::string file;              ///< the data file as the scene names it
    std::size_t signFlips = 0;     ///< samples negated to take the shorter path
};

/// How an object's rotation q(t) varies with time: keys, sampled keys from
/// a file, a spin, or constant.
struct RotationTrack {
    std::vector<Key> keys;        ///< times strictly increasing; empty when static or spinning
    std::shared_ptr<const SampledRotations> samples;  ///< keys from a data file, instead of `keys`
    std::vector<Segment> segments;  ///< keys.size() - 1 of them
    std::vector<Vec3> velocities;   ///< body angular velocity at each key, for cubic segments
    std::optional<Spin> spin;
    Quatd rotation;               ///< the constant rotation when there are no keys and no spin
    LoopMode loop = LoopMode::Hold;

    /// The number of keys, written or sampled.
    std::size_t keyCount() const { return samples ? samples->times.size() : keys.size(); }
    bool animated() const { return keyCount() > 1 || spin.has_value(); }
    /// Repeats forever without a seam: spins, and key tracks that repeat or continue.
    bool endless() const {
        return spin.has_value() || (keyCount() > 1 && (loop == LoopMode::Repeat || loop == LoopMode::Continue));
    }
};

struct Object {
    std::string name;
    std::shared_ptr<const Mesh> mesh;  ///< none for a group: a transform its children follow
    std::string meshName;         ///< as written: a built-in's name or a file path
    Vec3 color{0.8, 0.8, 0.8};
    Vec3 position{0, 0, 0};
    Vec3 scale{1, 1, 1};
    Vec3 pivot{0, 0, 0};          ///< in the object's own (mesh) coordinates
    Quatd orient;                 ///< fixed rotation applied to the mesh before the animated one
    std::optional<std::size_t> parent;  ///< index into Scene::objects
    Shading shading = Shading::Smooth;
    RotationTrack track;
};

/// A scene's own tolerances for `versor check` (its [check] table); unset
/// values keep versor's defaults.
/// A rectangle of pixels, from the top left of the frame.
struct PixelRect {
    std::int64_t x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelRect&) const = default;
};

struct CheckSettings {
    std::optional<double> fail, failPercent, hardFail, meanFail;
    /// Regions whose pixels `versor check` does not compare (a clock, a
    /// watermark); the parts outside the frame are ignored.
    std::vector<PixelRect> ignore;
};

struct Scene {
    std::string file;  ///< where it was loaded from ("<demo>" for the built-in)
    std::string name;  ///< the file's stem, used for the default output folder
    /// The scene's text and the canonical paths of every file it read while
    /// loading (meshes, glTF buffers, data files of keys), in the order first
    /// read: what a frame depends on besides versor, for the render stamp.
    std::string source;
    std::vector<std::filesystem::path> inputFiles;
    Output output;
    std::optional<Camera> camera;  ///< none: framed automatically
    std::vector<Light> lights;     ///< empty: the default rig
    CheckSettings check;
    std::vector<Object> objects;   ///< in file order
    std::vector<std::size_t> evaluationOrder;  ///< indices into objects, every parent before its children
};

}  // namespace versor::scene
