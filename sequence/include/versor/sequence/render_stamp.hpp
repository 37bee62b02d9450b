#pragma once
// The render stamp: what a frame's pixels depend on, hashed, so that a frame
// left by an earlier run can be told from one this run would draw.
//
// Five parts, each a content hash (content_hash.hpp): the scene's text (with
// the frame rate it is drawn at, which --fps may change), every
// file the scene read while loading (meshes, glTF buffers, data files of
// keys, by content and in order, never by path, so shards on hosts that mount
// the shared folder at different paths agree), the options that change pixels
// (size, samples, the file format), versor's version, and the GL that draws
// (backend, GL_RENDERER and GL_VERSION, which names the Mesa release). The
// encoder's settings (PNG compression, filter) change bytes but not pixels and
// are left out. Each frame carries the stamp as the text attribute
// "versor:stamp"; the parts are kept apart so a mismatch can say what changed.
#include <optional>
#include <string>
#include <string_view>

#include "versor/base/result.hpp"
#include "versor/scene/scene.hpp"

namespace versor::sequence {

/// The GL that draws, as the stamp records it: the backend's name,
/// GL_RENDERER and GL_VERSION (render::GlContextInfo::identity()).
struct GlIdentity {
    std::string backend, renderer, version;
};

/// The options of a render that change its pixels.
struct PixelOptions {
    int width = 0, height = 0, samples = 0;
    std::string format;  ///< the pattern's extension, ".png"
    /// "640x480 samples=4 format=.png": what the options part hashes, and how
    /// a manifest records them.
    std::string text() const;
};

struct RenderStamp {
    std::string scene, files, options, versor, gl;  ///< each a hash's 32 hex digits
    bool operator==(const RenderStamp&) const = default;

    /// "versor-stamp/1 scene=... files=... options=... versor=... gl=...".
    std::string text() const;
    /// The stamp in `text` as text() writes it; empty for anything else.
    static std::optional<RenderStamp> parse(std::string_view text);
};

/// The text attribute of a frame that holds its stamp.
inline constexpr const char* kStampAttribute = "versor:stamp";

/// The stamp of `scene` drawn with `options` by `software` ("versor 0.1.0")
/// on `gl`. Reads every file the scene read again, in pieces, to hash it;
/// the hashing's error, naming the file, when one can no longer be read.
base::Result<RenderStamp> makeStamp(const scene::Scene& scene, const PixelOptions& options, const std::string& software,
                                    const GlIdentity& gl);

/// Why a frame stamped `found` is not what `expected` would draw, in a few
/// words ("scene changed", "a file the scene reads changed", "options
/// changed", "versor version changed", "GL renderer changed", "no stamp");
/// empty when they match.
std::optional<std::string> staleReason(const RenderStamp& expected, const std::optional<RenderStamp>& found);

}  // namespace versor::sequence
