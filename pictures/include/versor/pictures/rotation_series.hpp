#pragma once
// What a plot of one object's rotation shows, computed from the scene
// without drawing: its quaternion q(t) sampled over the render's time span,
// the angle from its first key, the angular speed, where its keys and
// segments are, and where the samples jump or flip hemisphere.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "versor/scene/scene.hpp"

namespace versor::pictures {

/// The times a plot samples: every frame's time, or, for more than
/// `maxSamples` frames, that many frames evenly spread from the first to
/// the last. A one-frame scene is sampled at its frame and one frame later,
/// so the time axis has a length.
std::vector<double> plotTimes(const scene::Scene& scene, std::size_t maxSamples = 2000);

/// The same for the frames `frames` (increasing), a window of the render:
/// their times, or `maxSamples` of them evenly spread. One frame is sampled
/// at its time and one frame later.
std::vector<double> plotTimes(const scene::Scene& scene, const std::vector<std::int64_t>& frames, std::size_t maxSamples);

/// Between samples i−1 and i.
struct SeriesEvent {
    enum class Kind {
        Flip,  ///< q went to the other hemisphere (about −q): the components jump, the rotation need not
        Jump,  ///< the rotation itself jumped: far more than the steps on either side
    };
    Kind kind;
    std::size_t sample = 0;  ///< i, the sample after the event
    double degrees = 0;      ///< the rotation between the two samples, the shorter way
};

/// One segment between keys, with its interpolation named.
struct SeriesSegment {
    double from = 0, to = 0;  ///< seconds
    std::string interpolation;  ///< "linear", "cubic, ease-in-out", "step", ...
};

struct RotationSeries {
    std::string object;
    std::string motion;                  ///< "3 keys, loop repeat", "spin 90 deg/s about (0, 1, 0)", "static"
    std::vector<double> times;           ///< seconds
    std::vector<Quatd> rotations;        ///< q(t) as evaluated (its own rotation, not its parents')
    std::vector<double> angleDegrees;    ///< from the first key's rotation, the shorter way: 0..180
    std::vector<double> speedDegrees;    ///< degrees per second, from the neighbouring samples; a jump's step left out
    std::vector<double> keyTimes;        ///< where keys play within the time span, every cycle of a loop (none past `maxKeys`)
    std::size_t keyCount = 0;            ///< every key, shown or not
    std::vector<SeriesSegment> segments; ///< between the shown keys
    std::vector<SeriesEvent> events;     ///< in sample order
};

/// Samples object `index` of `scene` at `times` (increasing). Keys played beyond
/// `maxKeys` (a data file's millions) are counted but not listed.
RotationSeries sampleRotation(const scene::Scene& scene, std::size_t index, const std::vector<double>& times,
                              std::size_t maxKeys = 200);

/// `series` with at most `maxSamples` samples (at least 2), its extremes
/// kept: the samples are cut into maxSamples / 2 runs of consecutive
/// samples, and each run becomes two samples, at its first and last time,
/// that hold, for each curve on its own (every quaternion component, the
/// angle, the speed), the run's least and greatest value in the order they
/// come. So every peak and trough of the dense series is drawn (a plot's
/// pixel column shows a run's whole range), where picking every k-th sample
/// would alias a short burst away. The decimated rotations are per-component
/// envelopes, not unit quaternions: they are for drawing. Flips and jumps
/// keep their places (between the run's two samples, or between two runs).
RotationSeries keepExtremes(const RotationSeries& series, std::size_t maxSamples = 2000);

/// A jump: a step between samples above this many degrees that is also more
/// than kJumpRatio times the larger of its neighbouring steps. A smooth
/// motion's steps change slowly from sample to sample; a step key, a
/// steps() easing or an attitude log's glitch stands out from both sides.
inline constexpr double kJumpDegrees = 1.0;
inline constexpr double kJumpRatio = 4.0;

}  // namespace versor::pictures
