#pragma once
// Any versor scene as a glTF 2.0 asset, so that every glTF viewer plays what
// versor renders (docs/gltf.md, "Export").
#include <optional>
#include <string>

#include "versor/scene/scene.hpp"

namespace versor::io {

/// Where an export puts its keys (`versor export --keys`): one a frame of
/// the scene's rate, or, for an object whose rotation comes from a data
/// file, at the file's own sample times (every other moving object still
/// one a frame).
enum class ExportKeys { Frames, Source };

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
///
/// With ExportKeys::Source, an object keyed at its samples is refused when
/// glTF would play it differently between them: a cubic or repeating
/// track, a pivot (whose arc the translation would cut), a path sampled at
/// other times or cubic, or sample times that float32 cannot tell apart.
std::optional<std::string> exportRefusal(const scene::Scene& scene, ExportKeys keys = ExportKeys::Frames);

/// The scene as glTF: a node per object (named as the object, with its
/// parent), its mesh with the object's colour, the scene's camera when it
/// sets one, and the whole animation baked as one LINEAR key per frame (and
/// for a looping scene one more, where the loop closes) for every channel
/// that changes. At a frame's time the asset's world matrices are versor's
/// to float32 rounding. `binary`: a GLB container, else glTF JSON with its
/// buffer as a data: URI. Sets `bytes`, or returns why it cannot.
///
/// ExportKeys::Source keys an object whose rotation comes from a data file
/// at the file's sample times that lie within the render (time 0 to the
/// last frame's), plus those two times where the samples span them, with
/// the track's own interpolation (LINEAR, or STEP for interp = "step").
std::optional<std::string> exportGltf(const scene::Scene& scene, bool binary, std::string& bytes,
                                      ExportKeys keys = ExportKeys::Frames);

}  // namespace versor::io
