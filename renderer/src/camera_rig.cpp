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
// A sphere holding `sphere` (in object o's space) carried to the world at
// every time at once, bounded from the transforms themselves rather than
// from samples, so no motion can slip between sampled frames: a transform
// that does not move maps the sphere exactly; one that rotates, with
// T(position + pivot)·R(q(t))·R(orient)·S(scale)·T(−pivot), keeps it within
// its distance from the pivot whatever q(t) is, which the keys' spins and
// loops cannot escape. Empty when a level moves otherwise (glTF translation
// or scale channels), whose object is then sampled.
// `mesh`, when given, is object o's own: its rotation sweeps the farthest
// vertex from the pivot, a tighter radius than its sphere's.
std::optional<BoundingSphere> sweptBounds(const scene::Scene& scene, std::size_t o, BoundingSphere sphere, const scene::Mesh* mesh) {
    for (std::optional<std::size_t> i = o; i; i = scene.objects[*i].parent) {
        const scene::Object& object = scene.objects[*i];
        if (object.translationCurve || object.scaleCurve) return std::nullopt;
        if (object.matrix || !object.track.animated()) {
            const glm::dmat4 m = scene::localTransform(object, scene::evaluateRotation(object.track, 0), 0);
            sphere = {glm::dvec3(m * glm::dvec4(sphere.center, 1.0)), sphere.radius * largestStretch(glm::dmat3(m))};
            continue;
        }
        double radius = 0;
        if (*i == o && mesh) {
            for (const scene::Vertex& v : mesh->vertices) radius = std::max(radius, glm::length(object.scale * (glm::dvec3(v.position) - object.pivot)));
        } else {
            const double stretch = std::max({std::abs(object.scale.x), std::abs(object.scale.y), std::abs(object.scale.z)});
            radius = glm::length(object.scale * (sphere.center - object.pivot)) + sphere.radius * stretch;
        }
        sphere = {object.position + object.pivot, radius};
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
    // Every mesh's sphere swept over all time (sweptBounds), or where that
    // cannot be bounded from the transforms (glTF translation and scale
    // channels, morph weights) carried to the world at every sampled frame;
    // then one sphere about the middle of their extent that holds them all.
    // A single object turning about its own centre gives back its own sphere.
    std::vector<BoundingSphere> placed;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    const auto place = [&](const BoundingSphere& b) {
        placed.push_back(b);
        lo = glm::min(lo, b.center - b.radius);
        hi = glm::max(hi, b.center + b.radius);
    };
    std::vector<char> sampled(scene.objects.size(), 0);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const scene::Object& object = scene.objects[o];
        if (!object.mesh) continue;
        std::vector<BoundingSphere> swept;
        bool bounded = object.mesh->morphTargets.empty();
        if (bounded && object.skin) {
            for (std::size_t j = 0; j < joints[o].size() && bounded; ++j) {
                if (joints[o][j].radius < 0) continue;
                const auto b = sweptBounds(scene, object.skin->joints[j], joints[o][j], nullptr);
                if (b) swept.push_back(*b);
                bounded = b.has_value();
            }
        } else if (bounded) {
            const auto b = sweptBounds(scene, o, own[o], object.mesh.get());
            if (b) swept.push_back(*b);
            bounded = b.has_value();
        }
        if (!bounded) sampled[o] = 1;
        else for (const BoundingSphere& b : swept) place(b);
    }
    std::vector<scene::ObjectState> states;
    const std::int64_t frames = scene.output.frameCount;
    const std::int64_t samples = std::min<std::int64_t>(frames, 512);
    for (std::int64_t i = 0; i < samples; ++i) {
        const std::int64_t frame = samples > 1 ? i * (frames - 1) / (samples - 1) : 0;
        scene::evaluateScene(scene, scene.output.timeOfFrame(frame), states);
        if (std::find(sampled.begin(), sampled.end(), 1) == sampled.end()) break;  // every object bounded from its transforms
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            if (!scene.objects[o].mesh || !sampled[o]) continue;
            // Morph targets move vertices by at most Σ |wᵢ| · (targetᵢ's longest displacement).
            double morphReach = 0;
            const auto& targets = scene.objects[o].mesh->morphTargets;
            for (std::size_t t = 0; t < targets.size() && t < states[o].morphWeights.size(); ++t)
                morphReach += std::abs(states[o].morphWeights[t]) * longestDisplacement[o][t];
            if (const auto& skin = scene.objects[o].skin) {
                for (std::size_t j = 0; j < joints[o].size(); ++j) {
                    if (joints[o][j].radius < 0) continue;
                    const glm::dmat4& world = states[skin->joints[j]].world;
                    const glm::dvec3 centre(world * glm::dvec4(joints[o][j].center, 1.0));
                    const double radius = (joints[o][j].radius + morphReach) * largestStretch(glm::dmat3(world));
                    place({centre, radius});
                }
                continue;
            }
            const glm::dvec3 centre(states[o].world * glm::dvec4(own[o].center, 1.0));
            const double radius = (own[o].radius + morphReach) * largestStretch(glm::dmat3(states[o].world));
            place({centre, radius});
        }
    }
    if (placed.empty()) return {};  // nothing to bound
    BoundingSphere all{(lo + hi) * 0.5, 0.0};
    for (const BoundingSphere& b : placed) all.radius = std::max(all.radius, glm::length(b.center - all.center) + b.radius);
    all.radius = std::max(all.radius, 1e-6);
    return all;
}

View makeView(const scene::Scene& scene, const BoundingSphere& bounds, double aspect) {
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
    View v;
    v.eye = camera.position;
    v.forward = glm::normalize(camera.target - camera.position);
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
