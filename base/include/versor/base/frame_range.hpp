#pragma once
// An inclusive run of frame numbers: what a frame list ("0,3,7-9") is made
// of. Here, below both, so that a scene's [[check.region]] and the sequence
// library's frame lists hold the same type.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

namespace versor::base {

struct FrameRange {
    std::int64_t first = 0;
    std::int64_t last = 0;  ///< inclusive
    std::int64_t count() const { return last - first + 1; }
    friend bool operator==(const FrameRange&, const FrameRange&) = default;
};

/// Whether `frame` lies in one of `ranges` (sorted, disjoint).
inline bool rangesContain(const std::vector<FrameRange>& ranges, std::int64_t frame) {
    const auto it = std::upper_bound(ranges.begin(), ranges.end(), frame, [](std::int64_t f, const FrameRange& r) { return f < r.first; });
    return it != ranges.begin() && frame <= std::prev(it)->last;
}

}  // namespace versor::base
