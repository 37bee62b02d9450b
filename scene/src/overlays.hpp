#pragma once
// Overlays that show an object's rotation, made as objects of their own once
// a scene is loaded, so the renderer draws them in the same pass as the
// scene (depth-tested, anti-aliased) and the automatic camera frames them.
#include <string_view>

#include "versor/scene/scene.hpp"

namespace versor::scene {

/// Overlay names the issue tracker plans that versor does not draw yet
/// ("axis", "trail", "ghosts"), so the loader can say so rather than call
/// them unknown.
bool isPlannedOverlay(std::string_view name);

/// For every object with `show = ["axes"]`, appends an overlay object: the
/// built-in `axes` gizmo placed at the object's pivot and turned by its
/// rotation q(t) (not its fixed `orient`, not its scale), 1.5 times the
/// radius of the object's scaled mesh long (1.5 units for a group), as a
/// child of the object's parent. Extends scene.evaluationOrder to match.
void addOverlayObjects(Scene& scene);

/// How long the axes overlay of `object` is, in its parent's units.
double axesOverlayLength(const Object& object);

}  // namespace versor::scene
