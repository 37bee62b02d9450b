#pragma once
// Frame numbers: how many a scene has, and ranges given on the command line.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace versor::sequence {

struct FrameRange {
    std::int64_t first = 0;
    std::int64_t last = 0;  ///< inclusive
    std::int64_t count() const { return last - first + 1; }
    friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

/// The largest frame number any list may name: a scene has at most
/// Limits::maxFrames frames. Numbers are refused above it while they are
/// read, so no arithmetic on a frame number can overflow.
inline constexpr std::int64_t kLargestFrameNumber = 999'999;

/// The most items ("N", "A-B", "A-B:STEP") one frame list may hold, and the
/// most frames its stepped items may name together (repeats counted): the
/// cost of reading a list is bounded before it is expanded.
inline constexpr std::size_t kMaxFrameListItems = 1'000'000;
inline constexpr std::int64_t kMaxSteppedFrames = 4'000'000;

/// Parses "A-B" (inclusive) or "N"; on failure `error` says what was expected.
std::optional<FrameRange> parseFrameRange(std::string_view text, std::string& error);

/// The frames of a scene with `frameCount` frames that `text` selects ("A-B"
/// or "N"; empty text selects them all). Empty, with `error` saying what the
/// scene has, for a range outside it.
std::optional<FrameRange> selectFrames(std::string_view text, std::int64_t frameCount, std::string& error);

/// The frames of a scene with `frameCount` frames that `text` selects, as
/// `render --frames` and `check --frames` take them: comma-separated items,
/// each "N", "A-B" (inclusive) or "A-B:STEP" (A, A+STEP, ... up to B), the
/// forms render farms hand out. The result is sorted, each frame once; empty
/// text selects every frame. Empty, with `error` saying what was expected or
/// what the scene has, for bad text or a frame outside the scene.
std::optional<std::vector<std::int64_t>> selectFrameList(std::string_view text, std::int64_t frameCount, std::string& error);

/// The same selection as sorted, disjoint, non-adjacent ranges: its cost
/// grows with the text, not with the frames it names ("0-999999" is one
/// range however often it is repeated).
std::optional<std::vector<FrameRange>> selectFrameRanges(std::string_view text, std::int64_t frameCount, std::string& error);

/// Sorted frames (each once) as ranges of consecutive frames, and back.
std::vector<FrameRange> rangesOfFrames(const std::vector<std::int64_t>& frames);
std::vector<std::int64_t> framesOfRanges(const std::vector<FrameRange>& ranges);
/// The union of two range lists of the form selectFrameRanges returns.
std::vector<FrameRange> uniteRanges(const std::vector<FrameRange>& a, const std::vector<FrameRange>& b);
/// Whether `frame` lies in one of `ranges` (sorted, disjoint).
bool rangesContain(const std::vector<FrameRange>& ranges, std::int64_t frame);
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

/// "K/N" with 0 <= K < N (N at most a million); empty, with `error` saying
/// what was expected, otherwise.
std::optional<Shard> parseShard(std::string_view text, std::string& error);

/// The half-open range [begin, end) of `items` things that shard `shard`
/// takes: contiguous chunks in order, whose sizes differ by at most one, and
/// together every item exactly once.
std::pair<std::size_t, std::size_t> shardBounds(std::size_t items, Shard shard);

}  // namespace versor::sequence
