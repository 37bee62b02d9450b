#pragma once
// Frame numbers: how many a scene has, and ranges given on the command line.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace versor::scene {

struct FrameRange {
    std::int64_t first = 0;
    std::int64_t last = 0;  ///< inclusive
    std::int64_t count() const { return last - first + 1; }
};

/// Parses "A-B" (inclusive) or "N"; on failure `error` says what was expected.
std::optional<FrameRange> parseFrameRange(std::string_view text, std::string& error);

/// The frames of a scene with `frameCount` frames that `text` selects ("A-B"
/// or "N"; empty text selects them all). Empty, with `error` saying what the
/// scene has, for a range outside it.
std::optional<FrameRange> selectFrames(std::string_view text, std::int64_t frameCount, std::string& error);

/// The number of frames for a duration: round(D·fps) when the animation
/// loops without a seam (so the first frame is not drawn twice), otherwise
/// round(D·fps) + 1 so the last pose is drawn. A double, so that a length
/// beyond any integer (a spin of 1e-300 °/s) can be compared with the limit.
double frameCountForDuration(double duration, double fps, bool seamlessLoop);

}  // namespace versor::scene
