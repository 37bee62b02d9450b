#include "versor/scene/frames.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "versor/scene/file_access.hpp"

namespace versor::scene {

namespace {
bool parseWhole(std::string_view text, std::int64_t& value) {
    if (text.empty()) return false;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc() && end == text.data() + text.size() && value >= 0;
}
}  // namespace

std::optional<FrameRange> parseFrameRange(std::string_view text, std::string& error) {
    const auto dash = text.find('-');
    FrameRange range;
    const bool ok = dash == std::string_view::npos
                        ? parseWhole(text, range.first) && (range.last = range.first, true)
                        : parseWhole(text.substr(0, dash), range.first) && parseWhole(text.substr(dash + 1), range.last);
    if (!ok) {
        error = "expected a frame number N or an inclusive range A-B of frame numbers, found \"" + printable(text, 40) + "\"";
        return std::nullopt;
    }
    if (range.last < range.first) {
        error = "the range " + printable(text, 40) + " ends before it starts";
        return std::nullopt;
    }
    return range;
}

std::optional<FrameRange> selectFrames(std::string_view text, std::int64_t frameCount, std::string& error) {
    const FrameRange all{0, frameCount - 1};
    if (text.empty()) return all;
    const auto range = parseFrameRange(text, error);
    if (!range) return std::nullopt;
    if (range->last > all.last) {
        error = "the scene has frames 0 to " + std::to_string(all.last) + "; asked for " + std::to_string(range->first) +
                (range->count() > 1 ? " to " + std::to_string(range->last) : "");
        return std::nullopt;
    }
    return range;
}

namespace {
// One item of a frame list: "N", "A-B" or "A-B:STEP", appended to `frames`.
bool appendItem(std::string_view item, std::int64_t frameCount, std::vector<std::int64_t>& frames, std::string& error) {
    std::int64_t step = 1;
    if (const auto colon = item.find(':'); colon != std::string_view::npos) {
        const std::string_view stepText = item.substr(colon + 1);
        if (!parseWhole(stepText, step) || step < 1) {
            error = "expected a step of 1 or more after ':' in \"" + printable(item, 40) + "\", found \"" + printable(stepText, 40) + "\"";
            return false;
        }
        item = item.substr(0, colon);
        if (item.find('-') == std::string_view::npos) {
            error = "a step needs a range A-B before it, as in 0-99:5; found \"" + printable(item, 40) + "\"";
            return false;
        }
    }
    const auto range = parseFrameRange(item, error);
    if (!range) return false;
    if (range->last >= frameCount) {
        error = "the scene has frames 0 to " + std::to_string(frameCount - 1) + "; asked for " + std::to_string(range->first) +
                (range->count() > 1 ? " to " + std::to_string(range->last) : "");
        return false;
    }
    for (std::int64_t f = range->first; f <= range->last; f += step) frames.push_back(f);
    return true;
}
}  // namespace

std::optional<std::vector<std::int64_t>> selectFrameList(std::string_view text, std::int64_t frameCount, std::string& error) {
    std::vector<std::int64_t> frames;
    if (text.empty()) {
        frames.resize(std::size_t(std::max<std::int64_t>(frameCount, 0)));
        for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = std::int64_t(i);
        return frames;
    }
    for (std::size_t start = 0;;) {
        const std::size_t comma = text.find(',', start);
        const std::string_view item = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (!appendItem(item, frameCount, frames, error)) return std::nullopt;
        // Every item lies within the scene, so sorting and merging keeps at
        // most frameCount frames however long the list is; merge as it grows.
        if (frames.size() > std::size_t(frameCount) * 2) {
            std::sort(frames.begin(), frames.end());
            frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
        }
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
    return frames;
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

std::optional<Shard> parseShard(std::string_view text, std::string& error) {
    constexpr std::int64_t kMaxShards = 1'000'000;
    const auto slash = text.find('/');
    std::int64_t k = 0, n = 0;
    const bool numbers = slash != std::string_view::npos && parseWhole(text.substr(0, slash), k) && parseWhole(text.substr(slash + 1), n);
    if (!numbers) {
        error = "expected K/N, shard K (from 0) of N, e.g. 0/4; found \"" + printable(text, 40) + "\"";
        return std::nullopt;
    }
    if (n < 1 || n > kMaxShards) {
        error = "the number of shards N in K/N must be 1 to " + std::to_string(kMaxShards) + "; found \"" + printable(text, 40) + "\"";
        return std::nullopt;
    }
    if (k >= n) {
        error = "shards are numbered from 0, so K in K/N must be below N (0 to " + std::to_string(n - 1) + "); found \"" +
                printable(text, 40) + "\"";
        return std::nullopt;
    }
    return Shard{std::size_t(k), std::size_t(n)};
}

std::pair<std::size_t, std::size_t> shardBounds(std::size_t items, Shard shard) {
    const std::size_t base = items / shard.count, extra = items % shard.count;
    const std::size_t begin = shard.index * base + std::min(shard.index, extra);
    return {begin, begin + base + (shard.index < extra ? 1 : 0)};
}

double frameCountForDuration(double duration, double fps, bool seamlessLoop) {
    if (seamlessLoop) return std::max(std::round(duration * fps), 1.0);
    constexpr double kFrameEpsilon = 1e-6;
    return std::max(std::ceil(duration * fps - kFrameEpsilon), 0.0) + 1;
}

}  // namespace versor::scene
