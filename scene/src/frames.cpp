#include "versor/scene/frames.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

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
        error = "expected a frame number N or an inclusive range A-B of frame numbers, found \"" + std::string(text) + "\"";
        return std::nullopt;
    }
    if (range.last < range.first) {
        error = "the range " + std::string(text) + " ends before it starts";
        return std::nullopt;
    }
    return range;
}

double frameCountForDuration(double duration, double fps, bool seamlessLoop) {
    const double frames = std::round(duration * fps);
    return seamlessLoop ? std::max(frames, 1.0) : frames + 1;
}

}  // namespace versor::scene
