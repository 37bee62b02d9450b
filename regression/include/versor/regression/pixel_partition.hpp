#pragma once
// Which pixels of a frame `versor check` compares, and by which tolerances.
// The scene's [check] ignore rectangles and ignore_mask leave pixels out;
// each [[check.region]] that applies to the frame judges its pixels by its
// own tolerances (or leaves them out), the later region where two overlap.
// Every other pixel is judged by the scene's tolerances.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "versor/regression/tolerances.hpp"
#include "versor/scene/scene.hpp"

namespace versor::regression {

struct JudgedPart {
    std::string name;  ///< "check.region[0] (scene.toml:12)"; empty for the rest of the frame
    Tolerances tolerances;
};

struct PixelPartition {
    static constexpr std::uint16_t kIgnored = 0xffff;
    int width = 0, height = 0;
    std::vector<JudgedPart> parts;      ///< parts[0]: every pixel no region takes
    std::vector<std::uint16_t> partOf;  ///< per pixel, rows from the top; empty: every pixel in parts[0]
    /// What leaves pixels of this frame out, each as "check.ignore[0]
    /// (scene.toml:5:10)", in file order: what a message about a frame that
    /// ignores too much names.
    std::vector<std::string> ignoredBy;
    /// Where the first of those was written, for a CI policy's error.
    base::SourceLocation firstIgnoredAt;

    /// Every pixel of any size judged by `t`.
    static PixelPartition whole(const Tolerances& t) { return {0, 0, {{"", t}}, {}, {}, {}}; }
    std::uint16_t at(std::size_t pixel) const { return partOf.empty() ? std::uint16_t(0) : partOf[pixel]; }
};

/// A decoded mask image: which pixels it selects (its light pixels: the
/// first channel, and alpha if it has one, at least one half).
struct MaskImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> selected;  ///< per pixel, rows from the top
};
using MaskImages = std::map<std::string, MaskImage>;

/// Reads every mask image `pixels` names (ignore_mask and the regions'
/// masks), once each. Throws base::UnsupportedRequest, with the scene
/// file's line and the key, for a mask that cannot be read or is not
/// `width`×`height`.
MaskImages readMasks(const scene::CheckSettings& pixels, int width, int height);

/// The partition of frame `frame` (of `width`×`height` pixels) under the
/// ignore rectangles, mask and regions of `pixels`, with `base` as the
/// tolerances of every pixel no region takes and beneath each region's own.
/// `masks` holds what readMasks read.
PixelPartition partitionFor(const scene::CheckSettings& pixels, const Tolerances& base, std::int64_t frame, int width,
                            int height, const MaskImages& masks);

}  // namespace versor::regression
