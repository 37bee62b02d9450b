#pragma once
// The scene model: what a scene file says, validated and in versor's units
// (radians, seconds, unit quaternions). The loader builds it; animation
// evaluation and the renderer read it. Nothing here knows about TOML.
#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "versor/quat/quaternion.hpp"
#include "versor/scene/check_metrics.hpp"
#include "versor/base/diagnostics.hpp"
#include "versor/base/frame_range.hpp"
#include "versor/scene/easing.hpp"
#include "versor/scene/frame_label.hpp"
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
    /// The time the last frame is clamped to: the end of the animation when
    /// the frame count was derived from it (ceil(D·fps) + 1 frames put the
    /// last one at or past D, and it shows the pose at D, as glTF clamps
    /// after its last key); infinity when `frames` was given or the render
    /// loops without a seam.
    double endTime = std::numeric_limits<double>::infinity();
    /// `label = "..."`: text drawn onto every frame at a corner; none: no label.
    std::optional<FrameLabel> label;
    bool transparent() const { return background[3] < 1.0; }
    double timeOfFrame(std::int64_t frame) const { return std::min(double(frame) / fps, endTime); }
};

enum class Projection { Perspective, Orthographic };

/// The axes a log's positions and rotations are written in (`frame`), and
/// a vehicle's body axes (`body`): frames.hpp, docs/conventions.md.
enum class DataFrame { YUp, ZUp, Ned, Enu, Nwu };
enum class BodyAxes { Frd, Flu };

/// How a camera with a `parent` rides with it: its whole pose (turning as
/// it turns), or its position alone (a chase camera that keeps the world's axes).
enum class CameraFollow { Pose, Position };

struct Camera {
    /// Framed by versor (`fit` written, or no [camera] table): the position,
    /// target and up below are then computed from the animation's bounds.
    bool automatic = false;
    /// The share of the frame's shorter side the animation's bounding sphere
    /// spans when framed automatically (0 < fit <= 1).
    double fit = 0.9;
    Vec3 position{4, 3, 5};
    Vec3 target{0, 0, 0};
    Vec3 up{0, 1, 0};
    Projection projection = Projection::Perspective;
    double fovDegrees = 40;  ///< vertical field of view (perspective)
    double height = 3;       ///< world units visible vertically (orthographic)
    /// `parent = "name"`: position, target (when a point) and up are in this
    /// object's frame at each frame (its world origin and unit axes), so the
    /// camera rides with it; `follow` says whether it turns with it too.
    std::optional<std::size_t> parent;
    CameraFollow follow = CameraFollow::Pose;
    /// `target = "name"`: looks at `targetPoint`, in this object's frame.
    std::optional<std::size_t> targetObject;
    Vec3 targetPoint{0, 0, 0};
    /// Whether the pose changes from frame to frame (it follows an object).
    bool follows() const { return parent.has_value() || targetObject.has_value(); }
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
    base::SourceLocation where;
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
    /// The object's position at each sample, when the file gives one
    /// (`position = [...]`); the loader moves them into the object's
    /// translation curve, so this is empty once a scene is loaded.
    std::vector<Vec3> positions;
};

/// A glTF animation channel's keys (glTF 2.0, "Animations"): times, and per
/// key one value, or three for CUBICSPLINE (in-tangent, value, out-tangent).
/// Before the first key the first value holds, after the last the last;
/// exactly at a key time, that key's value.
enum class CurveInterpolation { Step, Linear, CubicSpline };
template <class Value>
struct Curve {
    std::vector<double> times;  ///< seconds, strictly increasing
    std::vector<Value> values;
    /// Values per key (per slot of a cubic spline's three): 1, or for a
    /// `weights` channel one per morph target.
    std::size_t width = 1;
    CurveInterpolation interp = CurveInterpolation::Linear;
    std::string channel;        ///< "animations[0].channels[2]", for messages
    /// When the asset is placed in a TOML scene: the scene time of the
    /// curve's time 0, and the curve's seconds per scene second.
    double start = 0, speed = 1;
    std::size_t keyCount() const { return times.size(); }
    double curveTime(double sceneTime) const { return (sceneTime - start) * speed; }
    double sceneTime(double curveTimeValue) const { return start + curveTimeValue / speed; }
    /// Key k's value (the middle of its three for a cubic spline).
    const Value& value(std::size_t k) const { return interp == CurveInterpolation::CubicSpline ? values[3 * k + 1] : values[k]; }
};
using Vec3Curve = Curve<Vec3>;
using QuatCurve = Curve<Quatd>;  ///< unit values; tangents as the file has them
using WeightsCurve = Curve<double>;  ///< `width` morph target weights a key

/// How an object's rotation q(t) varies with time: keys, sampled keys from
/// a file, a glTF channel, a spin, or constant.
struct RotationTrack {
    std::vector<Key> keys;        ///< times strictly increasing; empty when static or spinning
    std::shared_ptr<const SampledRotations> samples;  ///< keys from a data file, instead of `keys`
    std::shared_ptr<const QuatCurve> curve;           ///< a glTF rotation channel, instead of `keys`
    std::vector<Segment> segments;  ///< keys.size() - 1 of them
    std::vector<Vec3> velocities;   ///< body angular velocity at each key, for cubic segments
    std::optional<Spin> spin;
    Quatd rotation;               ///< the constant rotation when there are no keys and no spin
    LoopMode loop = LoopMode::Hold;

    /// The number of keys, written or sampled.
    std::size_t keyCount() const { return samples ? samples->times.size() : curve ? curve->keyCount() : keys.size(); }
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
    /// glTF channels that move `position` and `scale` over time (a glTF node
    /// has no pivot and no orient); null: the constant values above.
    std::shared_ptr<const Vec3Curve> translationCurve, scaleCurve;
    /// A glTF node's fixed `matrix` (column-major), which replaces the whole
    /// local transform; such a node is never animated.
    std::optional<std::array<double, 16>> matrix;
    Quatd orient;                 ///< fixed rotation applied to the mesh before the animated one
    std::optional<std::size_t> parent;  ///< index into Scene::objects
    /// The frame its data were written in and its body axes, as the scene
    /// says (the loader has already turned position and track into versor's axes).
    DataFrame frame = DataFrame::YUp;
    std::optional<BodyAxes> body;
    Shading shading = Shading::Smooth;
    RotationTrack track;
    /// A glTF skin its mesh follows: the mesh is drawn by its joints, and
    /// this object's own transform is not applied to it.
    std::shared_ptr<const Skin> skin;
    /// Its mesh's morph target weights (glTF: the node's `weights`, else the
    /// mesh's, else 0), and a `weights` channel that moves them.
    std::vector<double> morphWeights;
    std::shared_ptr<const WeightsCurve> weightsCurve;
    /// `show = ["axes"]`: drawn with its rotation's frame as red, green and
    /// blue arrows (an overlay object after the scene's own).
    bool showAxes = false;
    /// `show = ["axis"]`: the rotation axis of the current key segment (or
    /// of the spin) through the pivot, with the arc swept so far.
    bool showAxis = false;
    /// `show = ["trail"]`: the path `trailPoint` traces, and where it is now.
    bool showTrail = false;
    /// `trail = { point = [x, y, z] }`, in the mesh's coordinates; none: the
    /// corner of the mesh's bounds farthest from the pivot.
    std::optional<Vec3> trailPoint;
    /// `show = ["ghosts"]`: faint copies of the object at its key poses.
    bool showGhosts = false;
    /// Set on an overlay: the index of the object it shows. Overlays are
    /// drawn like any object but are not the scene's: listings, samples and
    /// plots leave them out.
    std::optional<std::size_t> overlayOf;
};

/// A rectangle of pixels, from the top left of the frame.
struct PixelRect {
    std::int64_t x = 0, y = 0, width = 0, height = 0;
    bool operator==(const PixelRect&) const = default;
};

/// Where each of a table's tolerances (in the order of kCheckMetrics) was
/// written, so that a CI policy that refuses one can name its line; line 0
/// where the key is absent.
using ToleranceSources = std::array<base::SourceLocation, kCheckMetrics.size()>;

/// Where a [check] setting was written, for messages at check time (a mask
/// of the wrong size is found only when the frames are drawn).
struct CheckSource {
    base::SourceLocation where;
    std::string path;  ///< "check.region[1].mask"
};

/// A part of the frame `versor check` judges with its own tolerances, or
/// leaves out ([[check.region]]). Its pixels are those of `rect`, or of
/// `mask`'s light pixels, or every pixel when neither is given; on the frames
/// of `frames`, or every frame.
struct CheckRegion {
    CheckSource source;                 ///< the [[check.region]] table
    std::optional<PixelRect> rect;
    std::string mask;                   ///< a mask image, resolved; empty: none
    CheckSource maskSource;
    /// Its frames (the grammar of `render --frames`), sorted, disjoint; none: every frame.
    std::optional<std::vector<base::FrameRange>> frames;
    bool ignore = false;                ///< not compared at all
    std::optional<double> fail, failPercent, hardFail, meanFail, ssimFail;  ///< unset: the scene's
    std::optional<AntialiasingMode> antialiasing;  ///< unset: the scene's
    std::optional<CompareMetric> metric;           ///< unset: the scene's
    ToleranceSources toleranceSources;
    base::SourceLocation antialiasingWhere, metricWhere;  ///< line 0 where absent
    bool appliesTo(std::int64_t frame) const { return !frames || base::rangesContain(*frames, frame); }
};

/// A scene's own tolerances for `versor check` (its [check] table); unset
/// values keep versor's defaults.
struct CheckSettings {
    std::optional<double> fail, failPercent, hardFail, meanFail, ssimFail;
    std::optional<AntialiasingMode> antialiasing;  ///< unset: strict, or the command line's
    std::optional<CompareMetric> metric;           ///< unset: pixels, or the command line's
    ToleranceSources toleranceSources;
    base::SourceLocation antialiasingWhere, metricWhere;  ///< line 0 where absent
    /// The frames `versor check` compares ([check] frames, the grammar of
    /// `render --frames`), sorted, each once; none: every frame of the scene.
    std::optional<std::vector<std::int64_t>> frames;
    std::string framesText;  ///< as written, for messages
    /// Regions whose pixels `versor check` does not compare (a clock, a
    /// watermark); the parts outside the frame are ignored.
    std::vector<PixelRect> ignore;
    std::vector<CheckSource> ignoreSources;  ///< where each of `ignore` was written
    /// A mask image (resolved) whose light pixels are not compared; empty: none.
    std::string ignoreMask;
    CheckSource ignoreMaskSource;
    /// In file order; where regions overlap, the later one judges the pixel.
    std::vector<CheckRegion> regions;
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
    std::optional<Camera> camera;  ///< none: framed automatically, as Camera{.automatic = true}
    std::vector<Light> lights;     ///< empty: the default rig
    CheckSettings check;
    std::vector<Object> objects;   ///< in file order
    std::vector<std::size_t> evaluationOrder;  ///< indices into objects, every parent before its children
};

}  // namespace versor::scene
