#pragma once
// Overlays that show an object's rotation, made as objects of their own once
// a scene is loaded, so the renderer draws them in the same pass as the
// scene (depth-tested, anti-aliased) and the automatic camera frames them.
#include <string_view>

#include "versor/scene/scene.hpp"

namespace versor::overlays {

/// For every object with `show`, appends its overlay objects, each marked
/// with overlayOf, and extends scene.evaluationOrder to match:
/// - "axes": the built-in `axes` gizmo placed at the object's pivot and
///   turned by its rotation q(t) (not its fixed `orient`, not its scale),
///   1.5 times the radius of the object's scaled mesh long (1.5 units for a
///   group), as a child of the object's parent.
/// - "axis": per key segment (or the spin) the axis of q_(k+1) q̄_k through
///   the pivot, in the parent's frame, shown while its segment plays, and
///   the arc it has swept so far in 7.5° pieces that appear as the frames
///   pass them (a step scale curve of 0 and 1 on each).
/// - "trail": the path of the traced point over the frames' times (at most
///   2000 samples), and a marker that moves with the object.
/// - "ghosts": wireframe copies (the mesh's feature edges) at up to 12 key
///   poses, in a colour most of the way to the background.
/// The overlays are ordinary triangles, drawn in the same pass as the scene.
void addOverlayObjects(scene::Scene& scene);

/// How long the axes overlay of `object` is, in its parent's units.
double axesOverlayLength(const scene::Object& object);

}  // namespace versor::overlays
