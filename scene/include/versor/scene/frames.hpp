#pragma once
// Frame conventions of data (docs/conventions.md, "Frames of data"): the
// fixed rotations that take a log's axes (NED, ENU, ...) to versor's Y-up
// world and versor's model axes to a vehicle's body axes (FRD, FLU).
//
//   drawn rotation = W · R_data · B · R(orient),   drawn position = W · p_data
//
// Each matrix is a signed permutation with determinant +1, so applying one
// moves numbers without rounding them.
#include <glm/mat3x3.hpp>

#include "versor/scene/scene.hpp"

namespace versor::scene {

/// W: a vector in the data frame's axes to versor's world (+Y up, +X east,
/// −Z north, right-handed).
glm::dmat3 worldFromFrame(DataFrame frame);

/// B: a vector in versor's model axes (+X forward, +Y up, +Z right, the
/// built-in arrow's nose along +X) to the body axes; the identity without a
/// body convention (the mesh is then read in the data frame's axes).
glm::dmat3 bodyFromModel(std::optional<BodyAxes> body);

/// Rewrites an object's position, translation curve and rotation track (keys,
/// samples, spin, constant rotation) from the data frame into versor's axes,
/// so evaluation, bounds, overlays and `sample` see the drawn transform:
///   q'(t) = W q(t) Wᵀ (the vector part turned by W: exact),
///   orient' = (W B) · orient,   position' = W p + (W B − I) · pivot
/// (the pivot, in the mesh's coordinates, stays where W B puts it). Then
/// T(position' + pivot) R(q') R(orient') … = T(W p + W B pivot) · W R B R(orient) ….
/// A glTF channel (`track.curve`) is left alone: glTF assets are Y-up.
void applyFrame(Object& object, const glm::dmat3& w, const glm::dmat3& b);

}  // namespace versor::scene
