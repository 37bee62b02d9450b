#pragma once
// The bounds every reader and writer of versor holds hostile input to: a
// scene, a mesh or an image may ask for at most this much of the machine.
// One table, below every library that reads files, so that a bound is
// spelled once and the renderer and the image code need no scene loader.
#include <cstddef>
#include <cstdint>

namespace versor::base {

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

}  // namespace versor::base
