#include "versor/render/camera_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"

namespace versor::render {

namespace {
// The largest factor by which `m` stretches any vector: the square root of
// the largest eigenvalue of mᵀm, in closed form (the trigonometric solution
// of a symmetric 3x3 eigenproblem), so a non-uniform scale under a rotated
// parent is bounded exactly.
double largestStretch(const glm::dmat3& m) {
    const glm::dmat3 a = glm::transpose(m) * m;
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double q = (a[0][0] + a[1][1] + a[2][2]) / 3;
    if (off <= 1e-300 * q * q) return std::sqrt(std::max({a[0][0], a[1][1], a[2][2], 0.0}));
    const double p2 = (a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) + 2 * off;
    const double p = std::sqrt(p2 / 6);
    const glm::dmat3 b = (a - q * glm::dmat3(1.0)) / p;
    const double r = std::clamp(glm::determinant(b) / 2, -1.0, 1.0);
    const double largest = q + 2 * p * std::cos(std::acos(r) / 3);
    return std::sqrt(std::max(largest, 0.0));
}

// A mesh's own bounding sphere: about its box's centre, as far as its farthest vertex.
BoundingSphere meshSphere(const scene::Mesh& mesh) {
    BoundingSphere sphere{mesh.bounds.center(), 0.0};
    for (const scene::Vertex& v : mesh.vertices)
        sphere.radius = std::max(sphere.radius, glm::length(glm::dvec3(v.position) - sphere.center));
    return sphere;
}

// A skinned mesh's spheres, one per joint, in that joint's space: about the
// vertices the joint moves, each carried by its inverse bind matrix. A
// skinned vertex is a weighted mean of those carried points placed by their
// joints, so it lies within the spheres placed in the world (glTF 2.0, "Skins").
std::vector<BoundingSphere> jointSpheres(const scene::Mesh& mesh, const scene::Skin& skin) {
    const std::size_t n = skin.joints.size();
    std::vector<glm::dvec3> lo(n, glm::dvec3(std::numeric_limits<double>::max())), hi(n, glm::dvec3(std::numeric_limits<double>::lowest()));
    const auto each = [&](const auto& visit) {
        for (std::size_t v = 0; v < mesh.vertices.size() && v < mesh.skin.size(); ++v)
            for (std::size_t c = 0; c < 4; ++c)
                if (mesh.skin[v].weights[c] > 0 && mesh.skin[v].joints[c] < n) {
                    const std::size_t j = mesh.skin[v].joints[c];
                    visit(j, glm::dvec3(skin.inverseBind[j] * glm::dvec4(glm::dvec3(mesh.vertices[v].position), 1.0)));
                }
    };
    each([&](std::size_t j, const glm::dvec3& p) { lo[j] = glm::min(lo[j], p), hi[j] = glm::max(hi[j], p); });
    std::vector<BoundingSphere> spheres(n, BoundingSphere{glm::dvec3(0), -1.0});  // radius < 0: the joint moves no vertex
    for (std::size_t j = 0; j < n; ++j)
        if (lo[j].x <= hi[j].x) spheres[j] = {(lo[j] + hi[j]) * 0.5, 0.0};
    each([&](std::size_t j, const glm::dvec3& p) { spheres[j].radius = std::max(spheres[j].radius, glm::length(p - spheres[j].center)); });
    return spheres;
}
// Where a glTF curve's values go: LINEAR and STEP stay within the keys'
// box; a cubic spline p = h00·v_k + h10·dt·b_k + h01·v_(k+1) + h11·dt·a_(k+1)
// is a convex blend of its two values (h00 + h01 = 1, both in [0, 1]) plus
// tangent terms whose weights are at most 4/27 (h10 at s = 1/3, −h11 at
// s = 2/3), so it strays from the box by at most 4/27·dt·(|b_k| + |a_(k+1)|).
template <class Value, class Size>
double cubicStray(const scene::Curve<Value>& curve, Size size) {
    if (curve.interp != scene::CurveInterpolation::CubicSpline) return 0;
    double stray = 0;
    for (std::size_t k = 0; k + 1 < curve.keyCount(); ++k)
        stray = std::max(stray, 4.0 / 27 * (curve.times[k + 1] - curve.times[k]) * (size(k, 2) + size(k + 1, 0)));
    return stray;
}

struct CurveBox {
    glm::dvec3 lo{std::numeric_limits<double>::max()}, hi{std::numeric_limits<double>::lowest()};
    double stray = 0;
};
CurveBox boxOf(const scene::Vec3Curve& c) {
    CurveBox box;
    for (std::size_t k = 0; k < c.keyCount(); ++k) box.lo = glm::min(box.lo, c.value(k)), box.hi = glm::max(box.hi, c.value(k));
    box.stray = cubicStray(c, [&](std::size_t k, std::size_t slot) { return glm::length(c.values[3 * k + slot]); });
    return box;
}

// The largest |weight i| a morph weights curve (or the fixed weights) reaches.
std::vector<double> largestWeights(const scene::Object& o) {
    if (!o.weightsCurve) {
        std::vector<double> w;
        for (const double v : o.morphWeights) w.push_back(std::abs(v));
        return w;
    }
    const scene::WeightsCurve& c = *o.weightsCurve;
    const std::size_t n = c.width, slots = c.interp == scene::CurveInterpolation::CubicSpline ? 3 : 1, value = slots == 3 ? 1 : 0;
    std::vector<double> w(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < c.keyCount(); ++k) w[i] = std::max(w[i], std::abs(c.values[(k * slots + value) * n + i]));
        w[i] += cubicStray(c, [&](std::size_t k, std::size_t slot) { return std::abs(c.values[(k * slots + slot) * n + i]); });
    }
    return w;
}

// A sphere holding `sphere` (in object o's space) carried to the world at
// every time at once, bounded from the transforms and their keys rather
// than from samples, so no motion can slip between sampled frames. Each
// level T(P(t) + pivot)·R(q(t))·R(orient)·S(s(t))·T(−pivot) on the way up:
// one that does not move maps the sphere exactly (a moving translation
// alone shifts it within the curve's reach); one that rotates or scales over
// time keeps it within its distance from the pivot, times the largest scale,
// about where the pivot can be. `mesh`, when given, is object o's own, and
// `grow` how far its vertices move on their own (morph targets): the level
// then sweeps its farthest vertex from the pivot, tighter than its sphere.
BoundingSphere sweptBounds(const scene::Scene& scene, std::size_t o, BoundingSphere sphere, const scene::Mesh* mesh, double grow) {
    for (std::optional<std::size_t> i = o; i; i = scene.objects[*i].parent) {
        const scene::Object& object = scene.objects[*i];
        glm::dvec3 place = object.position;
        double reach = 0;  // how far the translation strays from `place`
        if (object.translationCurve) {
            const CurveBox box = boxOf(*object.translationCurve);
            place = (box.lo + box.hi) * 0.5;
            reach = glm::length(box.hi - box.lo) * 0.5 + box.stray;
        }
        if (object.matrix || (!object.track.animated() && !object.scaleCurve)) {
            const glm::dmat4 m = scene::localTransform(object, scene::evaluateRotation(object.track, 0), 0);
            const glm::dvec3 atZero = object.translationCurve ? scene::evaluateCurve(*object.translationCurve, 0) : object.position;
            sphere = {glm::dvec3(m * glm::dvec4(sphere.center, 1.0)) - atZero + place,
                      (sphere.radius + (*i == o ? grow : 0)) * largestStretch(glm::dmat3(m)) + reach};
            continue;
        }
        double scale = std::max({std::abs(object.scale.x), std::abs(object.scale.y), std::abs(object.scale.z)});
        if (object.scaleCurve) {
            const CurveBox box = boxOf(*object.scaleCurve);
            scale = std::max({std::abs(box.lo.x), std::abs(box.lo.y), std::abs(box.lo.z), std::abs(box.hi.x), std::abs(box.hi.y),
                              std::abs(box.hi.z)}) + box.stray;
        }
        double radius = 0;
        if (*i == o && mesh) {
            for (const scene::Vertex& v : mesh->vertices) {
                const glm::dvec3 d = glm::dvec3(v.position) - object.pivot;
                radius = std::max(radius, object.scaleCurve ? scale * glm::length(d) : glm::length(object.scale * d));
            }
            radius += grow * scale;
        } else {
            radius = object.scaleCurve ? scale * glm::length(sphere.center - object.pivot) : glm::length(object.scale * (sphere.center - object.pivot));
            radius += (sphere.radius + (*i == o ? grow : 0)) * scale;
        }
        sphere = {place + object.pivot, radius + reach};
    }
    return sphere;
}
}  // namespace

BoundingSphere animationBounds(const scene::Scene& scene) {
    std::vector<BoundingSphere> own(scene.objects.size());
    std::vector<std::vector<BoundingSphere>> joints(scene.objects.size());
    std::vector<std::vector<double>> longestDisplacement(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        if (!scene.objects[o].mesh) continue;
        if (scene.objects[o].skin) joints[o] = jointSpheres(*scene.objects[o].mesh, *scene.objects[o].skin);
        else own[o] = meshSphere(*scene.objects[o].mesh);
        for (const scene::MorphTarget& t : scene.objects[o].mesh->morphTargets) {
            double longest = 0;
            for (const auto& d : t.positions) longest = std::max(longest, std::hypot(double(d[0]), double(d[1]), double(d[2])));
            longestDisplacement[o].push_back(longest);
        }
    }
    // Every mesh's sphere swept over all time (sweptBounds), then one sphere
    // about the middle of their extent that holds them all. A single object
    // turning about its own centre gives back its own sphere.
    std::vector<BoundingSphere> placed;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    const auto place = [&](const BoundingSphere& b) {
        placed.push_back(b);
        lo = glm::min(lo, b.center - b.radius);
        hi = glm::max(hi, b.center + b.radius);
    };
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh) continue;
        // Morph targets move vertices by at most Σ |wᵢ| · (targetᵢ's longest displacement).
        double morphReach = 0;
        const std::vector<double> weights = largestWeights(object);
        for (std::size_t t = 0; t < weights.size() && t < longestDisplacement[o].size(); ++t) morphReach += weights[t] * longestDisplacement[o][t];
        if (object.skin) {
            for (std::size_t j = 0; j < joints[o].size(); ++j)
                if (joints[o][j].radius >= 0)
                    place(sweptBounds(scene, object.skin->joints[j], {joints[o][j].center, joints[o][j].radius + morphReach}, nullptr, 0));
            continue;
        }
        place(sweptBounds(scene, o, own[o], object.mesh.get(), morphReach));
    }
    if (placed.empty()) return {};  // nothing to bound
    BoundingSphere all{(lo + hi) * 0.5, 0.0};
    for (const BoundingSphere& b : placed) all.radius = std::max(all.radius, glm::length(b.center - all.center) + b.radius);
    all.radius = std::max(all.radius, 1e-6);
    return all;
}

namespace {
// The camera settings with an automatic camera framed from the bounds.
scene::Camera placedCamera(const scene::Scene& scene, const BoundingSphere& bounds, double aspect) {
    scene::Camera camera;
    camera.automatic = true;
    if (scene.camera) camera = *scene.camera;
    if (camera.automatic) {
        // Three-quarter view: from the right, above and in front, looking at the centre.
        // The bounding sphere's outline spans `fit` of the frame's shorter side:
        // perspective sees the sphere under the half angle α with
        // tan α = fit · tan(half the narrower field of view), so it stands at r / sin α.
        const double fov = glm::radians(camera.fovDegrees);
        const double halfNarrow = std::atan(std::tan(fov / 2) * std::min(aspect, 1.0));
        const double alpha = std::atan(camera.fit * std::tan(halfNarrow));
        const double distance = bounds.radius / std::sin(alpha);
        camera.target = bounds.center;
        camera.position = bounds.center + distance * glm::normalize(glm::dvec3(1.0, 0.75, 1.35));
        camera.up = {0, 1, 0};
        // Orthographic: the sphere's radius is `fit` of half the shorter side.
        camera.height = 2 * bounds.radius / camera.fit / std::min(aspect, 1.0);
    }
    return camera;
}

// An object's frame: its world origin, and its world axes at unit length (a
// scale does not stretch the camera's offset).
struct Frame {
    glm::dvec3 origin{0};
    glm::dmat3 axes{1.0};
    glm::dvec3 point(const glm::dvec3& p) const { return origin + axes * p; }
};
Frame frameOf(const scene::ObjectState& state, bool turning) {
    Frame f;
    f.origin = glm::dvec3(state.world[3]);
    if (turning)
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3 axis(state.world[c]);
            const double length = glm::length(axis);
            f.axes[c] = length > 0 ? axis / length : axis;
        }
    return f;
}
}  // namespace

CameraPose cameraPose(const scene::Scene& scene, const BoundingSphere& bounds, double aspect,
                      const std::vector<scene::ObjectState>& states) {
    const scene::Camera camera = placedCamera(scene, bounds, aspect);
    CameraPose pose{camera.position, camera.target, camera.up};
    if (camera.parent && *camera.parent < states.size()) {
        const Frame f = frameOf(states[*camera.parent], camera.follow == scene::CameraFollow::Pose);
        pose.position = f.point(camera.position);
        pose.target = f.point(camera.target);
        pose.up = f.axes * camera.up;
    }
    if (camera.targetObject && *camera.targetObject < states.size())
        pose.target = frameOf(states[*camera.targetObject], true).point(camera.targetPoint);
    return pose;
}

View makeView(const scene::Scene& scene, const BoundingSphere& bounds, double aspect, const std::vector<scene::ObjectState>* states) {
    scene::Camera camera = placedCamera(scene, bounds, aspect);
    if (camera.follows()) {
        std::vector<scene::ObjectState> atZero;
        if (!states) scene::evaluateScene(scene, 0, atZero);
        const CameraPose pose = cameraPose(scene, bounds, aspect, states ? *states : atZero);
        camera.position = pose.position;
        camera.target = pose.target;
        camera.up = pose.up;
    }
    View v;
    v.eye = camera.position;
    // A camera that follows an object can reach its target's place; it then
    // keeps looking down the world's −Z rather than nowhere.
    const glm::dvec3 view = camera.target - camera.position;
    const bool degenerate = !(glm::length(view) > 1e-12);
    v.forward = degenerate ? glm::dvec3(0, 0, -1) : glm::normalize(view);
    if (degenerate) camera.target = camera.position + v.forward;
    // lookAt with versor's fallback when up is parallel to the view.
    const Quatd orientation = lookAt(v.forward, camera.up);
    const glm::dvec3 up = rotate(orientation, glm::dvec3(0, 1, 0));
    v.view = glm::lookAt(camera.position, camera.target, up);
    const double centreDistance = glm::dot(bounds.center - v.eye, v.forward);
    const double margin = bounds.radius * 1.05 + 1e-6;
    double far = std::max(centreDistance + margin, 1e-3);
    v.orthographic = camera.projection == scene::Projection::Orthographic;
    if (v.orthographic) {
        const double halfHeight = camera.height / 2, halfWidth = halfHeight * aspect;
        const double near = centreDistance - margin;  // may be behind the eye: orthographic allows it
        v.projection = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, near, far);
    } else {
        const double near = std::max(centreDistance - margin, far * 1e-4);
        v.projection = glm::perspective(glm::radians(camera.fovDegrees), aspect, near, far);
    }
    return v;
}

Lighting makeLighting(const scene::Scene& scene, const View& view) {
    Lighting lighting;
    if (!scene.lights.empty()) {
        for (const scene::Light& l : scene.lights) {
            const glm::dvec3 radiance = l.color * l.intensity;
            if (l.type == scene::LightType::Ambient) lighting.ambient += radiance;
            else lighting.directional.push_back({-glm::normalize(l.direction), radiance});
        }
        return lighting;
    }
    // The default rig in camera space (x right, y up, z toward the viewer), then to world.
    const glm::dmat3 cameraToWorld = glm::transpose(glm::dmat3(view.view));
    lighting.directional.push_back({glm::normalize(cameraToWorld * glm::dvec3(-0.55, 0.75, 0.6)), {0.95, 0.9, 0.85}});
    lighting.directional.push_back({glm::normalize(cameraToWorld * glm::dvec3(0.8, 0.1, 0.35)), {0.22, 0.25, 0.3}});
    lighting.ambient = {0.16, 0.16, 0.18};
    return lighting;
}

}  // namespace versor::render
