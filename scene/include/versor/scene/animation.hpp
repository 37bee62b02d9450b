#pragma once
// Evaluating a scene at a time: every object's rotation q(t) and world matrix.
//
//   world = parent_world · T(position) · T(pivot) · R(q(t)) · R(orient) · S(scale) · T(−pivot)
//
// Between keys k and k+1, with s = ease((t − t_k) / (t_{k+1} − t_k)):
//   step    q_k until t_{k+1}
//   linear  q_k · R(axis, angle · s): the shortest arc, or the written angle
//           when both keys are axis-angle about one axis, plus `turns`
//   cubic   a C1 curve through the keys (Catmull-Rom angular velocities)
// Before the first key the first holds; after the last, the loop mode decides.
#include <vector>

#include <glm/mat4x4.hpp>

#include "versor/scene/scene.hpp"

namespace versor::scene {

/// The rotation of a track at time t (seconds). Exactly the key's quaternion
/// at a key's time.
Quatd evaluateRotation(const RotationTrack& track, double t);

/// A glTF channel's value at time t (glTF 2.0, "Animations"): STEP holds
/// v_k, LINEAR lerps, CUBICSPLINE is the Hermite spline through the values
/// with the tangents scaled by t_(k+1) − t_k.
Vec3 evaluateCurve(const Vec3Curve& curve, double t);
/// The same for rotations: LINEAR is the slerp along the shorter arc
/// (v_(k+1) negated when dot(v_k, v_(k+1)) < 0; at exactly 0, not), exact
/// at every angle; CUBICSPLINE is the Hermite spline of the four components
/// as decoded (values and tangents alike), and only its result normalized,
/// as the spec says: a quantized key's value is not normalized before the
/// Hermite step, which would bend the spline off the spec's.
Quatd evaluateCurve(const QuatCurve& curve, double t);
/// Key k's rotation, unit: the value itself (STEP, LINEAR keys are
/// normalized when read), or a CUBICSPLINE value normalized.
Quatd keyRotation(const QuatCurve& curve, std::size_t k);

/// T(position) · T(pivot) · R(q) · R(orient) · S(scale) · T(−pivot), with
/// position and scale from their glTF curves at time t when the object has
/// them; a glTF node's fixed matrix as it is.
glm::dmat4 localTransform(const Object& object, const Quatd& rotation, double t);

/// Bounds on an object's local transform over all time: it maps a point
/// within r of the object's origin to within offset + scale·r of its
/// parent's origin (rotations keep lengths; curves are bounded by their
/// values and tangents).
struct LocalReach {
    double scale = 1, offset = 0;
};
LocalReach localReach(const Object& object);

struct ObjectState {
    Quatd rotation;    ///< q(t), the animated rotation
    glm::dmat4 world;  ///< the full transform, parents included
    /// The morph target weights at t; empty unless the object's mesh has morph targets.
    std::vector<double> morphWeights;
};

/// A `weights` channel at scene time t into `out` (curve.width values):
/// STEP, LINEAR or CUBICSPLINE per weight, as evaluateCurve for vectors.
void evaluateWeights(const WeightsCurve& curve, double t, std::vector<double>& out);

/// Every object's state at time t, in the order of scene.objects. Reuses
/// `states`' storage, so a render loop allocates nothing per frame.
void evaluateScene(const Scene& scene, double t, std::vector<ObjectState>& states);

/// The angle in degrees turned along the arc from a to b as interpolation
/// follows it (as given, so more than 180° when dot(a, b) < 0).
double pathDegrees(const Quatd& a, const Quatd& b);

/// Computes a track's segments (axis and angle of each) and the velocities
/// cubic segments need, after its keys are loaded. Reports what the keys
/// cannot mean: a 180° segment (ambiguous: warning), turns or multi-turn
/// angles on a cubic segment, turns between equal orientations (errors).
void prepareTrack(RotationTrack& track, base::Diagnostics& diagnostics);

/// The number of frames for a duration: round(D·fps) when the animation
/// loops without a seam (so the first frame is not drawn twice), otherwise
/// ceil(D·fps − ε) + 1 so a frame falls at or past D and the last pose is
/// drawn (the caller clamps that frame's time to D: Output::endTime). ε
/// (1e-6 of a frame) keeps a D·fps that rounding left a hair above a whole
/// number from adding a frame. A double, so that a length beyond any integer
/// (a spin of 1e-300 °/s) can be compared with the limit.
double frameCountForDuration(double duration, double fps, bool seamlessLoop);

}  // namespace versor::scene
