#include "versor/sequence/frames.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"

namespace versor::sequence {

static_assert(kLargestFrameNumber == base::Limits::maxFrames - 1, "a frame list names the frames a scene may have");

namespace {
bool parseWhole(std::string_view text, std::int64_t& value) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && value >= 0;
}

// "A-B" (inclusive) or "N": one item of a frame list without its step.
base::Result<FrameRange> parseFrameRange(std::string_view text) {
    const auto dash = text.find('-');
    FrameRange range;
    const bool ok = dash == std::string_view::npos
                        ? parseWhole(text, range.first) && (range.last = range.first, true)
                        : parseWhole(text.substr(0, dash), range.first) && parseWhole(text.substr(dash + 1), range.last);
    if (!ok)
        return base::Error::badInput("expected a frame number N or an inclusive range A-B of frame numbers, found \"" +
                                     base::printable(text, 40) + "\"");
    // Bounded here, where every frame list is read, so that no sum, count or
    // step on a frame number can overflow later.
    if (range.first > kLargestFrameNumber || range.last > kLargestFrameNumber)
        return base::Error::badInput("frame numbers go up to " + std::to_string(kLargestFrameNumber) + " (a scene has at most " +
                                     std::to_string(base::Limits::maxFrames) + " frames); found \"" + base::printable(text, 40) + "\"");
    if (range.last < range.first) return base::Error::badInput("the range " + base::printable(text, 40) + " ends before it starts");
    return range;
}

// One item of a frame list: "N", "A-B" or "A-B:STEP". A step-1 item joins
// `ranges`; a stepped one adds its frames to `stepped`, whose total is bounded.
base::Status readItem(std::string_view item, std::int64_t frameCount, std::vector<FrameRange>& ranges,
                      std::vector<std::int64_t>& stepped, std::int64_t& steppedTotal) {
    std::int64_t step = 1;
    if (const auto colon = item.find(':'); colon != std::string_view::npos) {
        const std::string_view stepText = item.substr(colon + 1);
        if (!parseWhole(stepText, step) || step < 1)
            return base::Error::badInput("expected a step of 1 or more after ':' in \"" + base::printable(item, 40) + "\", found \"" +
                                         base::printable(stepText, 40) + "\"");
        if (step > kLargestFrameNumber)
            return base::Error::badInput("a step goes up to " + std::to_string(kLargestFrameNumber) + ", the largest frame number; found \"" +
                                         base::printable(stepText, 40) + "\" in \"" + base::printable(item, 40) + "\"");
        item = item.substr(0, colon);
        if (item.find('-') == std::string_view::npos)
            return base::Error::badInput("a step needs a range A-B before it, as in 0-99:5; found \"" + base::printable(item, 40) + "\"");
    }
    const auto range = parseFrameRange(item);
    if (!range) return range.error();
    if (range->last >= frameCount)
        return base::Error::badInput("the scene has frames 0 to " + std::to_string(frameCount - 1) + "; asked for " +
                                     std::to_string(range->first) + (range->count() > 1 ? " to " + std::to_string(range->last) : ""));
    if (step == 1 || range->count() == 1) {
        ranges.push_back(*range);
        return {};
    }
    // Both ends are at most kLargestFrameNumber, so the span cannot overflow;
    // the step is compared with what is left rather than added past the end.
    const std::int64_t count = (range->last - range->first) / step + 1;
    if (steppedTotal > kMaxSteppedFrames - count)
        return base::Error::badInput("the list's stepped items name more than " + std::to_string(kMaxSteppedFrames) +
                                     " frames in all, repeats counted");
    steppedTotal += count;
    for (std::int64_t f = range->first;; f += step) {
        stepped.push_back(f);
        if (range->last - f < step) break;
    }
    return {};
}

// Sorts `ranges` and joins those that overlap or touch.
void mergeRanges(std::vector<FrameRange>& ranges) {
    std::sort(ranges.begin(), ranges.end(), [](const FrameRange& a, const FrameRange& b) { return a.first < b.first; });
    std::size_t out = 0;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (out > 0 && ranges[i].first <= ranges[out - 1].last + 1) ranges[out - 1].last = std::max(ranges[out - 1].last, ranges[i].last);
        else ranges[out++] = ranges[i];
    }
    ranges.resize(out);
}
}  // namespace

namespace {
// The items of a non-empty list, each within a scene of `frameCount` frames.
base::Result<std::vector<FrameRange>> readList(std::string_view text, std::int64_t frameCount) {
    std::vector<FrameRange> ranges;
    std::vector<std::int64_t> stepped;
    std::int64_t steppedTotal = 0;
    std::size_t items = 0;
    for (std::size_t start = 0;;) {
        if (++items > kMaxFrameListItems) return base::Error::badInput("a frame list holds at most " + std::to_string(kMaxFrameListItems) + " items");
        const std::size_t comma = text.find(',', start);
        const std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (base::Status read = readItem(item, frameCount, ranges, stepped, steppedTotal); !read) return std::move(read).error();
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    std::sort(stepped.begin(), stepped.end());
    stepped.erase(std::unique(stepped.begin(), stepped.end()), stepped.end());
    for (const std::int64_t f : stepped) ranges.push_back({f, f});
    mergeRanges(ranges);
    return ranges;
}
}  // namespace

base::Result<std::vector<FrameRange>> selectFrameRanges(std::string_view text, std::int64_t frameCount) {
    if (text.empty()) {
        std::vector<FrameRange> all;
        if (frameCount > 0) all.push_back({0, frameCount - 1});
        return all;
    }
    return readList(text, frameCount);
}

base::Result<std::vector<FrameRange>> parseFrameList(std::string_view text) {
    // Numbers above kLargestFrameNumber are refused as they are read, so a
    // scene of kLargestFrameNumber + 1 frames refuses nothing more, and no
    // message names a scene that is not there.
    return readList(text, kLargestFrameNumber + 1);
}

base::Result<std::vector<std::int64_t>> selectFrameList(std::string_view text, std::int64_t frameCount) {
    auto ranges = selectFrameRanges(text, frameCount);
    if (!ranges) return std::move(ranges).error();
    return framesOfRanges(*ranges);
}

std::vector<FrameRange> rangesOfFrames(const std::vector<std::int64_t>& frames) {
    std::vector<FrameRange> ranges;
    for (const std::int64_t f : frames) {
        if (!ranges.empty() && f == ranges.back().last + 1) ranges.back().last = f;
        else ranges.push_back({f, f});
    }
    return ranges;
}

std::vector<std::int64_t> framesOfRanges(const std::vector<FrameRange>& ranges) {
    std::vector<std::int64_t> frames;
    frames.reserve(std::size_t(framesInRanges(ranges)));
    for (const FrameRange& r : ranges)
        for (std::int64_t f = r.first; f <= r.last; ++f) frames.push_back(f);
    return frames;
}

std::vector<FrameRange> uniteRanges(const std::vector<FrameRange>& a, const std::vector<FrameRange>& b) {
    std::vector<FrameRange> all = a;
    all.insert(all.end(), b.begin(), b.end());
    mergeRanges(all);
    return all;
}

std::int64_t framesInRanges(const std::vector<FrameRange>& ranges) {
    std::int64_t n = 0;
    for (const FrameRange& r : ranges) n += r.count();
    return n;
}

std::string rangeListText(const std::vector<FrameRange>& ranges) {
    std::string text;
    for (const FrameRange& r : ranges) {
        if (!text.empty()) text += ',';
        text += std::to_string(r.first);
        if (r.last > r.first) text += "-" + std::to_string(r.last);
    }
    return text;
}

std::string frameListText(const std::vector<std::int64_t>& frames) {
    std::string text;
    for (std::size_t i = 0; i < frames.size();) {
        std::size_t j = i;
        while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
        if (!text.empty()) text += ',';
        text += std::to_string(frames[i]);
        if (j > i) text += "-" + std::to_string(frames[j]);
        i = j + 1;
    }
    return text;
}

base::Result<Shard> parseShard(std::string_view text) {
    constexpr std::int64_t kMaxShards = 1'000'000;
    const auto slash = text.find('/');
    std::int64_t k = 0, n = 0;
    const bool numbers = slash != std::string_view::npos && parseWhole(text.substr(0, slash), k) && parseWhole(text.substr(slash + 1), n);
    if (!numbers) return base::Error::badInput("expected K/N, shard K (from 0) of N, e.g. 0/4; found \"" + base::printable(text, 40) + "\"");
    if (n < 1 || n > kMaxShards)
        return base::Error::badInput("the number of shards N in K/N must be 1 to " + std::to_string(kMaxShards) + "; found \"" +
                                     base::printable(text, 40) + "\"");
    if (k >= n)
        return base::Error::badInput("shards are numbered from 0, so K in K/N must be below N (0 to " + std::to_string(n - 1) +
                                     "); found \"" + base::printable(text, 40) + "\"");
    return Shard{std::size_t(k), std::size_t(n)};
}

std::pair<std::size_t, std::size_t> shardBounds(std::size_t items, Shard shard) {
    const std::size_t base = items / shard.count, extra = items % shard.count;
    const std::size_t begin = shard.index * base + std::min(shard.index, extra);
    return {begin, begin + base + (shard.index < extra ? 1 : 0)};
}

}  // namespace versor::sequence
