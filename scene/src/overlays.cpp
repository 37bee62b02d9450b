#include "overlays.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace versor::scene {

bool isPlannedOverlay(std::string_view name) { return name == "axis" || name == "trail" || name == "ghosts"; }

double axesOverlayLength(const Object& object) {
    const double scale = std::max({std::abs(object.scale.x), std::abs(object.scale.y), std::abs(object.scale.z)});
    if (!object.mesh) return 1.5 * scale;
    // The farthest vertex from the pivot, so the arrows clear the mesh on every side.
    double farthest = 0;
    for (const Vertex& v : object.mesh->vertices)
        farthest = std::max(farthest, glm::length(glm::dvec3(v.position) - object.pivot));
    return 1.5 * std::max(farthest, 1e-6) * scale;
}

void addOverlayObjects(Scene& scene) {
    std::shared_ptr<const Mesh> axes;
    const std::size_t n = scene.objects.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!scene.objects[i].showAxes) continue;
        if (!axes) axes = std::make_shared<const Mesh>(makeBuiltinMesh("axes"));
        const Object& shown = scene.objects[i];
        Object overlay;
        overlay.name = shown.name + " (axes)";
        overlay.mesh = axes;
        overlay.meshName = "axes";
        overlay.position = shown.position + shown.pivot;  // where its rotation turns about
        overlay.scale = Vec3(axesOverlayLength(shown));
        overlay.parent = shown.parent;
        overlay.track = shown.track;  // the same q(t); a data file's samples are shared, not copied
        overlay.overlayOf = i;
        scene.objects.push_back(std::move(overlay));
        scene.evaluationOrder.push_back(scene.objects.size() - 1);  // its parent is an object before it
    }
}

}  // namespace versor::scene
