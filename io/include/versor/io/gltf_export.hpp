#pragma once
// Any versor scene as a glTF 2.0 asset, so that every glTF viewer plays what
// versor renders (docs/gltf.md, "Export").
#include <optional>
#include <string>

#include "versor/scene/scene.hpp"

namespace versor::io {

/// Whether the scene's animation loops without a seam (every animated
/// object repeats, continues or spins, and no glTF channel plays once): its
/// export then closes the loop with a key at N / fps.
bool loops(const scene::Scene& scene);

/// Why the scene cannot be exported faithfully, or nothing.
///
/// versor exports no skins, morph targets, textures, transparent or unlit
/// materials, nor a mesh with both single- and double-sided parts (an asset
/// with them would play differently elsewhere), so such a scene is refused
/// whole.
///
/// A scene is also refused when its baked animation needs more keys a
/// channel than versor's own glTF reader takes (Limits::maxKeysPerObject).
std::optional<std::string> exportRefusal(const scene::Scene& scene);

/// The scene as glTF: a node per object (named as the object, with its
/// parent), its mesh with the object's colour, the scene's camera when it
/// sets one, and the whole animation baked as one LINEAR key per frame (and
/// for a looping scene one more, where the loop closes) for every channel
/// that changes. At a frame's time the asset's world matrices are versor's
/// to float32 rounding. `binary`: a GLB container, else glTF JSON with its
/// buffer as a data: URI. Sets `bytes`, or returns why it cannot.
std::optional<std::string> exportGltf(const scene::Scene& scene, bool binary, std::string& bytes);

}  // namespace versor::io
