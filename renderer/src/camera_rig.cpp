#include "versor/render/camera_rig.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "versor/quat/rotation.hpp"
#include "versor/scene/animation.hpp"

namespace versor::render {

BoundingSphere animationBounds(const scene::Scene& scene) {
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(std::numeric_limits<double>::lowest());
    std::vector<scene::ObjectState> states;
    const std::int64_t frames = scene.output.frameCount;
    const std::int64_t samples = std::min<std::int64_t>(frames, 512);
    for (std::int64_t i = 0; i < samples; ++i) {
        const std::int64_t frame = samples > 1 ? i * (frames - 1) / (samples - 1) : 0;
        scene::evaluateScene(scene, scene.output.timeOfFrame(frame), states);
        for (std::size_t o = 0; o < scene.objects.size(); ++o) {
            if (!scene.objects[o].mesh) continue;
            const scene::Bounds& b = scene.objects[o].mesh->bounds;
            for (int corner = 0; corner < 8; ++corner) {
                const glm::dvec3 local(corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y,
                                       corner & 4 ? b.max.z : b.min.z);
                const glm::dvec3 world(states[o].world * glm::dvec4(local, 1.0));
                lo = glm::min(lo, world);
                hi = glm::max(hi, world);
            }
        }
    }
    if (lo.x > hi.x) return {};  // nothing to bound
    return {(lo + hi) * 0.5, std::max(glm::length(hi - lo) * 0.5, 1e-6)};
}

View makeView(const scene::Scene& scene, const BoundingSphere& bounds, double aspect) {
    scene::Camera camera;
    if (scene.camera) {
        camera = *scene.camera;
    } else {
        // Three-quarter view: from the right, above and in front, looking at the centre,
        // far enough that the bounding sphere fits the narrower field of view.
        const double fov = glm::radians(camera.fovDegrees);
        const double narrow = aspect >= 1 ? fov : 2 * std::atan(std::tan(fov / 2) * aspect);
        const double distance = bounds.radius / std::sin(narrow / 2) * 1.05;
        camera.target = bounds.center;
        camera.position = bounds.center + distance * glm::normalize(glm::dvec3(1.0, 0.75, 1.35));
        camera.up = {0, 1, 0};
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
