// The frame-convention matrices and their application to an object (frames.hpp).
#include "versor/scene/frames.hpp"

#include "versor/quat/rotation.hpp"

namespace versor::scene {

namespace {
// Columns are the images of the data frame's x, y and z (glm is column-major).
glm::dmat3 columns(const Vec3& x, const Vec3& y, const Vec3& z) { return glm::dmat3(x, y, z); }
const Vec3 kEast{1, 0, 0}, kUp{0, 1, 0}, kSouth{0, 0, 1};
}  // namespace

glm::dmat3 worldFromFrame(DataFrame frame) {
    switch (frame) {
        case DataFrame::YUp: return glm::dmat3(1.0);
        case DataFrame::Ned: return columns(-kSouth, kEast, -kUp);  // north, east, down
        case DataFrame::Enu: return columns(kEast, -kSouth, kUp);   // east, north, up
        case DataFrame::Nwu: return columns(-kSouth, -kEast, kUp);  // north, west, up
        case DataFrame::ZUp: return columns(kEast, -kSouth, kUp);   // x right, y away from the viewer, z up (as ENU)
    }
    return glm::dmat3(1.0);
}

glm::dmat3 bodyFromModel(std::optional<BodyAxes> body) {
    // The model's forward (+X), up (+Y) and right (+Z) in the body's axes.
    const Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    if (!body) return glm::dmat3(1.0);
    switch (*body) {
        case BodyAxes::Frd: return columns(x, -z, y);  // forward x, up −z, right y
        case BodyAxes::Flu: return columns(x, z, -y);  // forward x, up z, right −y
    }
    return glm::dmat3(1.0);
}

void applyFrame(Object& object, const glm::dmat3& w, const glm::dmat3& b) {
    if (w == glm::dmat3(1.0) && b == glm::dmat3(1.0)) return;
    const auto turned = [&](const Quatd& q) { return Quatd::fromScalarVector(q.w(), w * q.vector()); };
    const glm::dmat3 wb = w * b;
    const Vec3 pivotShift = wb * object.pivot - object.pivot;
    object.position = w * object.position + pivotShift;
    object.orient = fromMatrix(wb) * object.orient;
    if (object.translationCurve) {
        auto curve = std::make_shared<Vec3Curve>(*object.translationCurve);
        const bool cubic = curve->interp == CurveInterpolation::CubicSpline;
        for (std::size_t i = 0; i < curve->values.size(); ++i) {
            // A cubic spline's tangents (slots 0 and 2) are directions: turned, not shifted.
            const bool value = !cubic || i % 3 == 1;
            curve->values[i] = w * curve->values[i] + (value ? pivotShift : Vec3(0));
        }
        object.translationCurve = std::move(curve);
    }
    RotationTrack& track = object.track;
    track.rotation = turned(track.rotation);
    for (Key& key : track.keys) {
        key.rotation = turned(key.rotation);
        if (key.axis) key.axis = w * *key.axis;
    }
    // Segment axes and angular velocities are in the body frame of their key,
    // which W q Wᵀ turns by W as well.
    for (Segment& s : track.segments) s.axis = w * s.axis;
    for (Vec3& v : track.velocities) v = w * v;
    if (track.spin) track.spin->axis = w * track.spin->axis;
    if (track.samples) {
        auto samples = std::make_shared<SampledRotations>(*track.samples);
        for (Quatd& q : samples->rotations) q = turned(q);
        for (Vec3& p : samples->positions) p = w * p;
        track.samples = std::move(samples);
    }
}

}  // namespace versor::scene
