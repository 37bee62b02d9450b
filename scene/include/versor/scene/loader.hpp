#pragma once
// Reading scene files (TOML; the format is docs/scene-format.md).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/scene/diagnostics.hpp"
#include "versor/scene/scene.hpp"

namespace versor::scene {

/// Maxima that guard the machine against a scene that asks for too much.
struct Limits {
    static constexpr int maxSide = 16384;                      ///< pixels, width and height
    static constexpr std::int64_t maxPixels = 8192LL * 8192;   ///< width × height
    static constexpr std::int64_t maxFrames = 1'000'000;
    static constexpr double maxFps = 1000;
    static constexpr int maxSamples = 16;                      ///< the GL implementation may allow fewer
    static constexpr std::size_t maxObjects = 10'000;
    /// [[light]] tables; each directional light is one loop pass per fragment.
    static constexpr std::size_t maxLights = 64;
    /// [check] ignore rectangles, and [[check.region]] tables: each is a
    /// pass over a frame's pixels.
    static constexpr std::size_t maxCheckRegions = 1000;
    static constexpr std::size_t maxKeysPerObject = 100'000;
    static constexpr std::size_t maxTriangles = 20'000'000;    ///< the whole scene
    /// Joints of one glTF skin: the renderer keeps their matrices in a
    /// uniform block, and 256 matrices fill the 16 KiB every OpenGL offers.
    static constexpr std::size_t maxJoints = 256;
    /// A glTF texture's decoded pixels, width × height (each side at most 8192).
    static constexpr int maxTextureSide = 8192;
    /// Positions, pivots and camera points, per component.
    static constexpr double maxCoordinate = 1e9;
    /// An object's scale factors lie within [1/maxScale, maxScale] in size.
    static constexpr double maxScale = 1e6;
    /// How far from the origin any vertex may reach in world space, with
    /// every parent's scale and position applied (float32 holds it, and
    /// derived quantities such as the camera's distance stay finite).
    static constexpr double maxWorldExtent = 1e12;
    static constexpr int maxSubdivisions = 8;                  ///< icosphere: 1,310,720 triangles
    static constexpr int maxSegments = 4096;
    /// Levels of tables, dotted keys, arrays and inline tables in the TOML
    /// text, checked before parsing (the parser recurses on each level).
    static constexpr std::size_t maxNesting = 32;
};

struct LoadResult {
    std::optional<Scene> scene;  ///< set when there were no errors
    Diagnostics diagnostics;     ///< errors and warnings, in file order
};

/// What a load may read besides the scene file itself.
struct LoadOptions {
    /// Folders whose files the scene may read, beside its own folder
    /// (`--allow-read`).
    std::vector<std::string> allowRead;
    /// For a glTF asset given as the scene: the animation to play, by name
    /// or index (`--animation`); empty: the first.
    std::string animation;
    /// For a glTF asset given as the scene: the camera to look through, by
    /// its name, its node's name or its index (`--camera`); "auto": versor's
    /// automatic framing; empty: the first camera in the node tree, if any.
    std::string camera;
    /// `--fps F`: the frame rate instead of the scene's own (0 < F <= 1000).
    /// The animation keeps its times in seconds: keys written by frame
    /// number stay at N / the scene's fps, and a `frames = N` count is
    /// taken as the seconds it spans at the scene's fps, counted again at F.
    std::optional<double> fps;
};

/// Loads and validates a scene file: TOML, or a glTF 2.0 asset (.gltf,
/// .glb) played as a scene. Mesh paths are relative to its folder, and only
/// files under that folder (or `options.allowRead`) may be read.
LoadResult loadSceneFile(const std::string& path, const LoadOptions& options = {});

/// Loads a scene from text; `file` names it in messages and `baseDirectory`
/// resolves mesh paths and is the folder the scene may read from.
LoadResult loadSceneText(std::string_view text, const std::string& file, const std::string& baseDirectory = ".",
                         const LoadOptions& options = {});

}  // namespace versor::scene
