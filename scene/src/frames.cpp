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

double frameCountForDuration(double duration, double fps, bool seamlessLoop) {
    const double frames = std::round(duration * fps);
    return seamlessLoop ? std::max(frames, 1.0) : frames + 1;
}

}  // namespace versor::scene
