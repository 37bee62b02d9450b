#pragma once
// Frame numbers: how many a scene has, and ranges given on the command line.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "versor/base/frame_range.hpp"
#include "versor/base/result.hpp"

namespace versor::sequence {

using base::FrameRange;
using base::rangesContain;

/// The largest frame number any list may name: a scene has at most
/// Limits::maxFrames frames. Numbers are refused above it while they are
/// read, so no arithmetic on a frame number can overflow.
inline constexpr std::int64_t kLargestFrameNumber = 999'999;

/// The most items ("N", "A-B", "A-B:STEP") one frame list may hold, and the
/// most frames its stepped items may name together (repeats counted): the
/// cost of reading a list is bounded before it is expanded.
inline constexpr std::size_t kMaxFrameListItems = 1'000'000;
inline constexpr std::int64_t kMaxSteppedFrames = 4'000'000;

/// The frames of a scene with `frameCount` frames that `text` selects, as
/// every `--frames` option and a scene's [check] frames take them: comma-separated items,
/// each "N", "A-B" (inclusive) or "A-B:STEP" (A, A+STEP, ... up to B), the
/// forms render farms hand out. The result is sorted, each frame once; empty
/// text selects every frame. A BadInput error saying what was expected or
/// what the scene has for bad text or a frame outside the scene.
base::Result<std::vector<std::int64_t>> selectFrameList(std::string_view text, std::int64_t frameCount);

/// The same selection as sorted, disjoint, non-adjacent ranges: its cost
/// grows with the text, not with the frames it names ("0-999999" is one
/// range however often it is repeated).
base::Result<std::vector<FrameRange>> selectFrameRanges(std::string_view text, std::int64_t frameCount);

/// The frames a list names where no scene bounds them (a folder of frame
/// files, a [[check.region]] read before the scene's length is known): the
/// grammar of selectFrameList, every number up to kLargestFrameNumber, as
/// sorted, disjoint, non-adjacent ranges. Empty text names no frame and is
/// refused, like any other bad text, with a BadInput error saying what was expected.
base::Result<std::vector<FrameRange>> parseFrameList(std::string_view text);

/// Sorted frames (each once) as ranges of consecutive frames, and back.
std::vector<FrameRange> rangesOfFrames(const std::vector<std::int64_t>& frames);
std::vector<std::int64_t> framesOfRanges(const std::vector<FrameRange>& ranges);
/// The union of two range lists of the form selectFrameRanges returns.
std::vector<FrameRange> uniteRanges(const std::vector<FrameRange>& a, const std::vector<FrameRange>& b);
/// How many frames `ranges` (disjoint) hold.
std::int64_t framesInRanges(const std::vector<FrameRange>& ranges);

/// `frames` (sorted, each once) written as selectFrameList reads them, runs
/// of consecutive frames as ranges: "3,7-9". Empty for no frames.
std::string frameListText(const std::vector<std::int64_t>& frames);
std::string rangeListText(const std::vector<FrameRange>& ranges);

/// Part K of N of a job split between machines (`--shard K/N`, K from 0).
struct Shard {
    std::size_t index = 0, count = 1;
};

/// "K/N" with 0 <= K < N (N at most a million); a BadInput error saying
/// what was expected otherwise.
base::Result<Shard> parseShard(std::string_view text);

/// The half-open range [begin, end) of `items` things that shard `shard`
/// takes: contiguous chunks in order, whose sizes differ by at most one, and
/// together every item exactly once.
std::pair<std::size_t, std::size_t> shardBounds(std::size_t items, Shard shard);

}  // namespace versor::sequence
