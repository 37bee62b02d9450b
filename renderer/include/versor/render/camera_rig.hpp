#pragma once
// Where the camera is and what lights the scene: from the scene file, or,
// when it gives none, framed and lit automatically.
#include <vector>

#include <glm/mat4x4.hpp>

#include "versor/scene/animation.hpp"
#include "versor/scene/scene.hpp"

namespace versor::render {

/// The sphere that holds every object over the whole animation.
struct BoundingSphere {
    glm::dvec3 center{0};
    double radius = 1;
};

/// Bounds every object at every frame (at most 512 evenly spaced frames of
/// a longer animation, which is plenty to frame it): each mesh's own sphere
/// (about its box's centre, out to its farthest vertex) carried by its world
/// transform, then one sphere that holds them all.
BoundingSphere animationBounds(const scene::Scene& scene);

struct View {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::dvec3 eye{0};
    glm::dvec3 forward{0, 0, -1};  ///< unit view direction
    bool orthographic = false;
};

/// Where the camera stands, what it looks at and its up, in the world.
struct CameraPose {
    glm::dvec3 position{0}, target{0, 0, -1}, up{0, 1, 0};
};

/// The camera's pose with the objects as `states` places them (evaluateScene
/// at the frame's time): a `parent` carries position, target and up from its
/// frame (its world origin and unit axes, or the origin alone with
/// follow = "position"), and `target = "name"` aims at a point of that
/// object. An automatic camera is framed from `bounds` and does not move.
CameraPose cameraPose(const scene::Scene& scene, const BoundingSphere& bounds, double aspect,
                      const std::vector<scene::ObjectState>& states);

/// The scene's camera, or, when it is automatic (no [camera], or [camera]
/// with `fit`), a three-quarter view from above and to the right in which
/// the bounds' sphere spans `fit` of the frame's shorter side, in
/// perspective or orthographic projection. Near and far planes hug the
/// bounds, for depth precision.
/// A camera that follows an object is placed as at time 0 unless `states`
/// gives the frame's poses.
View makeView(const scene::Scene& scene, const BoundingSphere& bounds, double aspect,
              const std::vector<scene::ObjectState>* states = nullptr);

struct DirectionalLight {
    glm::dvec3 towardLight;  ///< unit, world space
    glm::dvec3 radiance;     ///< colour × intensity
};

struct Lighting {
    std::vector<DirectionalLight> directional;
    glm::dvec3 ambient{0};
};

/// The scene's lights, or the default rig: a warm key light from the upper
/// left of the camera, a cool fill from its right, and ambient, placed
/// relative to the view so every camera sees the form.
Lighting makeLighting(const scene::Scene& scene, const View& view);

}  // namespace versor::render
