// Evaluating rotation tracks and world transforms (the semantics are in
// animation.hpp and docs/scene-format.md).
#include "versor/scene/animation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "versor/quat/interpolation.hpp"
#include "versor/quat/rotation.hpp"

namespace versor::scene {

namespace {
constexpr double kPi = std::numbers::pi;

// Two axis-angle keys about one axis interpolate the written angle.
bool sameAxis(const Vec3& a, const Vec3& b) { return glm::dot(glm::normalize(a), glm::normalize(b)) > 1 - 1e-12; }

std::string degreesText(double radians) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g°", radians * 180 / kPi);
    return buffer;
}

Quatd evaluateSegment(const RotationTrack& track, std::size_t k, double t) {
    const Key& a = track.keys[k];
    const Key& b = track.keys[k + 1];
    const double dt = b.time - a.time;
    const double s = a.ease((t - a.time) / dt);
    switch (a.interp) {
        case Interpolation::Step: return a.rotation;
        case Interpolation::Linear: {
            const Segment& seg = track.segments[k];
            return a.rotation * fromAxisAngle(seg.axis, Radians<double>(seg.angle * s));
        }
        case Interpolation::Cubic:
            return cubicSegment(a.rotation, track.velocities[k], b.rotation, track.velocities[k + 1], dt, s);
    }
    return a.rotation;
}

// Sampled keys (a data file): a linear segment follows the arc between the
// samples as stored (the loader has put them on one hemisphere unless the
// scene keeps their signs); a cubic one takes Catmull-Rom velocities from
// the neighbouring samples, computed here rather than stored.
Quatd evaluateSample(const SampledRotations& samples, std::size_t k, double t) {
    const auto& times = samples.times;
    const auto& q = samples.rotations;
    const double dt = times[k + 1] - times[k];
    const double s = (t - times[k]) / dt;
    // q then -q (signs = "as-given"): one orientation, joined by a whole turn
    // about no defined axis. Every interpolation holds the pose, as TOML keys
    // do (their relative rotation is the identity); slerp alone would turn
    // half-way about an axis rounding picks.
    if (samples.interp != Interpolation::Step && dot(q[k], q[k + 1]) < -1 + 1e-12) return q[k];
    switch (samples.interp) {
        case Interpolation::Step: return q[k];
        case Interpolation::Linear: return slerpDirect(q[k], q[k + 1], s);
        case Interpolation::Cubic: {
            const std::size_t last = times.size() - 1;
            const auto velocity = [&](std::size_t i) {
                if (i == 0) return arcVelocity(q[0], q[1], times[1] - times[0]);
                if (i == last) return arcVelocity(q[last - 1], q[last], times[last] - times[last - 1]);
                return catmullRomVelocity(q[i - 1], q[i], q[i + 1], times[i] - times[i - 1], times[i + 1] - times[i]);
            };
            return cubicSegment(q[k], velocity(k), q[k + 1], velocity(k + 1), dt, s);
        }
    }
    return q[k];
}
}  // namespace

namespace {
// The segment k of a curve with t_k <= t < t_(k+1), and where t lies in it
// (0..1); `at` is set when t is on or outside the keys and key `k` holds.
template <class Value>
struct CurvePlace {
    std::size_t k = 0;
    double s = 0, dt = 0;
    bool at = true;
};

template <class Value>
CurvePlace<Value> placeOn(const Curve<Value>& curve, double t) {
    const auto& times = curve.times;
    const std::size_t n = times.size();
    if (n <= 1 || !(t > times.front())) return {};  // NaN holds the first key too
    if (t >= times.back()) return {n - 1};
    const std::size_t k = std::size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    if (t == times[k]) return {k};
    const double dt = times[k + 1] - times[k];
    return {k, (t - times[k]) / dt, dt, false};
}

// The cubic Hermite basis at s (glTF 2.0, Appendix C).
struct Hermite {
    double p0, m0, p1, m1;
    explicit Hermite(double s) {
        const double s2 = s * s, s3 = s2 * s;
        p0 = 2 * s3 - 3 * s2 + 1;
        m0 = s3 - 2 * s2 + s;
        p1 = -2 * s3 + 3 * s2;
        m1 = s3 - s2;
    }
};
}  // namespace

Vec3 evaluateCurve(const Vec3Curve& curve, double t) {
    const CurvePlace<Vec3> p = placeOn(curve, curve.curveTime(t));
    if (p.at) return curve.value(p.k);
    const std::size_t k = p.k;
    switch (curve.interp) {
        case CurveInterpolation::Step: return curve.values[k];
        case CurveInterpolation::Linear: return curve.values[k] + p.s * (curve.values[k + 1] - curve.values[k]);
        case CurveInterpolation::CubicSpline: {
            const Hermite h(p.s);
            const auto& v = curve.values;  // a_k, v_k, b_k at 3k, 3k+1, 3k+2
            return h.p0 * v[3 * k + 1] + h.m0 * p.dt * v[3 * k + 2] + h.p1 * v[3 * k + 4] + h.m1 * p.dt * v[3 * k + 3];
        }
    }
    return curve.value(k);
}

void evaluateWeights(const WeightsCurve& curve, double t, std::vector<double>& out) {
    const std::size_t w = curve.width;
    const std::size_t slots = curve.interp == CurveInterpolation::CubicSpline ? 3 : 1;
    out.resize(w);
    const CurvePlace<double> p = placeOn(curve, curve.curveTime(t));
    // Value i of key k's slot (0 in-tangent, 1 value, 2 out-tangent for a cubic spline).
    const auto at = [&](std::size_t k, std::size_t slot, std::size_t i) { return curve.values[(k * slots + slot) * w + i]; };
    const std::size_t valueSlot = slots == 3 ? 1 : 0;
    for (std::size_t i = 0; i < w; ++i) {
        if (p.at || curve.interp == CurveInterpolation::Step) {
            out[i] = at(p.k, valueSlot, i);
        } else if (curve.interp == CurveInterpolation::Linear) {
            out[i] = at(p.k, 0, i) + p.s * (at(p.k + 1, 0, i) - at(p.k, 0, i));
        } else {
            const Hermite h(p.s);
            out[i] = h.p0 * at(p.k, 1, i) + h.m0 * p.dt * at(p.k, 2, i) + h.p1 * at(p.k + 1, 1, i) + h.m1 * p.dt * at(p.k + 1, 0, i);
        }
    }
}

Quatd keyRotation(const QuatCurve& curve, std::size_t k) {
    if (curve.interp != CurveInterpolation::CubicSpline) return curve.value(k);
    return normalized(curve.value(k)).value_or(Quatd());  // the reader refuses a zero value
}

Quatd evaluateCurve(const QuatCurve& curve, double t) {
    const CurvePlace<Quatd> p = placeOn(curve, curve.curveTime(t));
    if (p.at) return keyRotation(curve, p.k);
    const std::size_t k = p.k;
    switch (curve.interp) {
        case CurveInterpolation::Step: return curve.values[k];
        case CurveInterpolation::Linear: {
            const Quatd& a = curve.values[k];
            const Quatd& b = curve.values[k + 1];
            return slerpDirect(a, dot(a, b) < 0 ? -b : b, p.s);
        }
        case CurveInterpolation::CubicSpline: {
            const Hermite h(p.s);
            const auto& v = curve.values;
            const Quatd q = h.p0 * v[3 * k + 1] + (h.m0 * p.dt) * v[3 * k + 2] + h.p1 * v[3 * k + 4] + (h.m1 * p.dt) * v[3 * k + 3];
            // A spline leaves the sphere between its keys; a zero sum
            // (tangents that cancel the keys) holds the key before.
            return normalized(q).value_or(keyRotation(curve, k));
        }
    }
    return keyRotation(curve, k);
}

Quatd evaluateRotation(const RotationTrack& track, double t) {
    if (track.curve) return evaluateCurve(*track.curve, t);
    if (track.spin) return fromAxisAngle(track.spin->axis, Radians<double>(track.spin->speed * t));
    const std::size_t n = track.keyCount();
    if (n == 0) return track.rotation;
    const SampledRotations* samples = track.samples.get();
    const auto timeAt = [&](std::size_t k) { return samples ? samples->times[k] : track.keys[k].time; };
    const auto rotationAt = [&](std::size_t k) -> const Quatd& { return samples ? samples->rotations[k] : track.keys[k].rotation; };
    const double t0 = timeAt(0), tn = timeAt(n - 1);
    if (n == 1 || t <= t0) return rotationAt(0);
    const double length = tn - t0;
    Quatd carried;  // net rotation of the cycles already played (loop = continue)
    // repeat wraps at t_n too: q(t0 + (t - t0) mod L) is the first key at
    // every t0 + cL, c >= 1, the first wrap included (the other modes give
    // the last key at t_n, as their formulas do).
    if (t > tn || (t == tn && track.loop == LoopMode::Repeat)) {
        switch (track.loop) {
            case LoopMode::Hold: return rotationAt(n - 1);
            case LoopMode::Repeat:
                t = t0 + std::fmod(t - t0, length);
                if (t >= tn || !(t >= t0)) t = t0;  // rounding put it at the seam, which is t0
                break;
            case LoopMode::PingPong: {
                const double phase = std::fmod(t - t0, 2 * length);
                t = phase <= length ? t0 + phase : t0 + 2 * length - phase;
                break;
            }
            case LoopMode::Continue: {
                const double cycles = std::floor((t - t0) / length);
                // Keys so close together (1e-320 s apart) that a time holds more
                // cycles than a double counts: no cycle can be placed, so the
                // last key holds rather than a rotation made of infinities.
                if (!std::isfinite(cycles)) return rotationAt(n - 1);
                t = t0 + ((t - t0) - cycles * length);
                if (t >= tn || !(t >= t0)) t = t0;  // rounding put it at the seam, which is cycle + 1 at t0
                const Quatd net = rotationAt(n - 1) * conjugate(rotationAt(0));
                carried = normalized(pow(net, cycles)).value_or(Quatd());
                break;
            }
        }
    }
    // The segment k with t_k <= t < t_{k+1}: O(log n), for logs of millions of samples too.
    std::size_t k;
    if (samples) {
        k = std::size_t(std::upper_bound(samples->times.begin(), samples->times.end(), t) - samples->times.begin()) - 1;
    } else {
        const auto after = std::upper_bound(track.keys.begin(), track.keys.end(), t,
                                            [](double time, const Key& key) { return time < key.time; });
        k = std::size_t(after - track.keys.begin()) - 1;
    }
    if (k + 1 >= n) return carried * rotationAt(n - 1);
    if (t == timeAt(k)) return carried * rotationAt(k);
    return carried * (samples ? evaluateSample(*samples, k, t) : evaluateSegment(track, k, t));
}

double pathDegrees(const Quatd& a, const Quatd& b) {
    const Quatd d = a - b, sum = a + b;
    return 4 * std::atan2(std::sqrt(dot(d, d)), std::sqrt(dot(sum, sum))) * 180 / kPi;
}

glm::dmat4 localTransform(const Object& object, const Quatd& rotation, double t) {
    if (object.matrix) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = (*object.matrix)[std::size_t(4 * c + r)];
        return m;
    }
    const Vec3 position = object.translationCurve ? evaluateCurve(*object.translationCurve, t) : object.position;
    const Vec3 scale = object.scaleCurve ? evaluateCurve(*object.scaleCurve, t) : object.scale;
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), position + object.pivot);
    m = m * toMatrix4(rotation) * toMatrix4(object.orient);
    m = glm::scale(m, scale);
    return glm::translate(m, -object.pivot);
}

LocalReach localReach(const Object& o) {
    // The largest length among a curve's values (tangents, which a cubic
    // spline scales by its key interval, counted at the longest interval:
    // the Hermite basis keeps the curve within values + tangent·dt).
    const auto largest = [](const Vec3Curve* curve, const Vec3& fixed) {
        if (!curve) return glm::length(fixed);
        double span = 0, m = 0;
        for (std::size_t k = 0; k + 1 < curve->keyCount(); ++k) span = std::max(span, curve->times[k + 1] - curve->times[k]);
        for (std::size_t i = 0; i < curve->values.size(); ++i) {
            const bool tangent = curve->interp == CurveInterpolation::CubicSpline && i % 3 != 1;
            m = std::max(m, glm::length(curve->values[i]) * (tangent ? span : 1.0));
        }
        return m;
    };
    if (o.matrix) {
        // Column-major: the first three columns stretch a length at most by the sum of their entries' sizes.
        const auto& m = *o.matrix;
        double stretch = 0;
        for (std::size_t k = 0; k < 12; ++k) stretch += std::abs(m[k]);
        return {stretch, glm::length(Vec3(m[12], m[13], m[14]))};
    }
    const double scale = o.scaleCurve ? largest(o.scaleCurve.get(), o.scale)
                                      : std::max({std::abs(o.scale.x), std::abs(o.scale.y), std::abs(o.scale.z)});
    const double translation = largest(o.translationCurve.get(), o.position + o.pivot);
    return {scale, translation + scale * glm::length(o.pivot)};
}

void evaluateScene(const Scene& scene, double t, std::vector<ObjectState>& states) {
    states.resize(scene.objects.size());
    for (std::size_t i : scene.evaluationOrder) {
        const Object& object = scene.objects[i];
        ObjectState& state = states[i];
        state.rotation = evaluateRotation(object.track, t);
        const glm::dmat4 local = localTransform(object, state.rotation, t);
        state.world = object.parent ? states[*object.parent].world * local : local;
        if (object.weightsCurve) evaluateWeights(*object.weightsCurve, t, state.morphWeights);
        else state.morphWeights.assign(object.morphWeights.begin(), object.morphWeights.end());
    }
}

void prepareTrack(RotationTrack& track, base::Diagnostics& diagnostics) {
    track.segments.clear();
    track.velocities.clear();
    if (track.keys.size() < 2) return;
    for (std::size_t k = 0; k + 1 < track.keys.size(); ++k) {
        const Key& a = track.keys[k];
        const Key& b = track.keys[k + 1];
        Segment seg;
        if (a.axis && b.axis && sameAxis(*a.axis, *b.axis)) {
            seg.axis = glm::normalize(*a.axis);
            seg.angle = b.angle - a.angle;
        } else {
            Quatd relative = conjugate(a.rotation) * b.rotation;
            if (relative.w() < 0) relative = -relative;
            const AxisAngle<double> aa = toAxisAngle(relative);
            seg.axis = aa.axis;
            seg.angle = aa.angle.value;
            if (std::abs(seg.angle - kPi) < 1e-9 && a.turns == 0 && a.interp != Interpolation::Step)
                diagnostics.warning(a.where, a.path,
                                    "the rotation from this key to " + b.path +
                                        " is exactly 180°, so the direction of the turn is ambiguous; versor "
                                        "turns about the axis it computes, which float rounding can flip. Add a "
                                        "key in between, or write both keys as axis + angle");
            if (a.turns != 0 && seg.angle == 0)
                diagnostics.error(a.where, a.path + ".turns",
                                  "turns between two equal orientations have no axis to turn about; write this "
                                  "key and " + b.path + " as axis + angle");
        }
        if (a.turns != 0) {
            seg.angle += (seg.angle < 0 ? -1.0 : 1.0) * 2 * kPi * a.turns;
        }
        if (a.interp == Interpolation::Cubic && std::abs(seg.angle) > kPi + 1e-12)
            diagnostics.error(a.where, a.path + ".interp",
                              "cubic interpolation follows the shortest path, but the segment to " + b.path +
                                  " turns " + degreesText(std::abs(seg.angle)) +
                                  "; use interp = \"linear\" for turns beyond 180°");
        track.segments.push_back(seg);
    }
    // Body angular velocities at the keys, for cubic segments (Catmull-Rom,
    // weighted for uneven spacing; the chord velocity at the ends).
    const std::size_t n = track.keys.size();
    const auto chord = [&](std::size_t k) {
        return (track.segments[k].angle / (track.keys[k + 1].time - track.keys[k].time)) * track.segments[k].axis;
    };
    track.velocities.resize(n);
    track.velocities[0] = chord(0);
    track.velocities[n - 1] = chord(n - 2);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double dtIn = track.keys[k].time - track.keys[k - 1].time;
        const double dtOut = track.keys[k + 1].time - track.keys[k].time;
        track.velocities[k] = (dtOut * chord(k - 1) + dtIn * chord(k)) / (dtIn + dtOut);
    }
}

double frameCountForDuration(double duration, double fps, bool seamlessLoop) {
    if (seamlessLoop) return std::max(std::round(duration * fps), 1.0);
    constexpr double kFrameEpsilon = 1e-6;
    return std::max(std::ceil(duration * fps - kFrameEpsilon), 0.0) + 1;
}


}  // namespace versor::scene
