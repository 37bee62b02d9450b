#include "versor/pictures/rotation_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "versor/scene/animation.hpp"
#include "versor/scene/names.hpp"

namespace versor::pictures {

namespace {
std::string interpolationName(scene::Interpolation interp) { return std::string(scene::nameOf(interp)); }

// A legend's words for a glTF interpolation ("cubic spline", not "CUBICSPLINE").
std::string curveName(scene::CurveInterpolation interp) { return std::string(scene::descriptionOf(interp)); }

// A key's time, whichever kind of keys the track has (written, a data file's, a glTF channel's).
double keyTimeOf(const scene::RotationTrack& track, std::size_t k) {
    if (track.samples) return track.samples->times[k];
    if (track.curve) return track.curve->times[k];
    return track.keys[k].time;
}

std::string loopName(scene::LoopMode loop) { return std::string(scene::nameOf(loop)); }

// The rotation between a and b the shorter way (q and −q are one rotation), in degrees.
double shorterDegrees(const Quatd& a, const Quatd& b) {
    return dot(a, b) < 0 ? scene::pathDegrees(a, -b) : scene::pathDegrees(a, b);
}

std::string describeMotion(const scene::RotationTrack& track) {
    if (track.spin) {
        const auto& s = *track.spin;
        char buffer[160];
        std::snprintf(buffer, sizeof buffer, "spin %g deg/s about (%g, %g, %g)", s.speed * 180 / std::numbers::pi, s.axis.x,
                      s.axis.y, s.axis.z);
        return buffer;
    }
    const std::size_t n = track.keyCount();
    if (n == 0) return "static";
    std::string text = std::to_string(n) + (n == 1 ? " key" : " keys");
    if (track.samples) text += " from " + track.samples->file + ", " + interpolationName(track.samples->interp);
    if (track.curve) text += " from glTF " + track.curve->channel + ", " + curveName(track.curve->interp);
    if (n > 1) text += ", loop " + loopName(track.loop);
    return text;
}
}  // namespace

std::vector<double> plotTimes(const scene::Scene& scene, std::size_t maxSamples) {
    const std::int64_t frames = scene.output.frameCount;
    std::vector<double> times;
    if (frames <= 1) return {0.0, scene.output.timeOfFrame(1)};
    const std::int64_t n = std::min<std::int64_t>(frames, std::int64_t(std::max<std::size_t>(maxSamples, 2)));
    times.reserve(std::size_t(n));
    for (std::int64_t i = 0; i < n; ++i) times.push_back(scene.output.timeOfFrame(n == frames ? i : i * (frames - 1) / (n - 1)));
    return times;
}

std::vector<double> plotTimes(const scene::Scene& scene, const std::vector<std::int64_t>& frames, std::size_t maxSamples) {
    if (frames.empty()) return {};
    if (frames.size() == 1) {
        const double t = scene.output.timeOfFrame(frames[0]);
        return {t, t + 1.0 / scene.output.fps};
    }
    const std::size_t count = frames.size(), n = std::min(count, std::max<std::size_t>(maxSamples, 2));
    std::vector<double> times;
    times.reserve(n);
    for (std::size_t i = 0; i < n; ++i) times.push_back(scene.output.timeOfFrame(frames[n == count ? i : i * (count - 1) / (n - 1)]));
    return times;
}

RotationSeries keepExtremes(const RotationSeries& dense, std::size_t maxSamples) {
    const std::size_t n = dense.times.size();
    maxSamples = std::max<std::size_t>(maxSamples, 2);
    if (n <= maxSamples) return dense;
    RotationSeries out = dense;
    const std::size_t runs = maxSamples / 2;
    const auto runBegin = [&](std::size_t r) { return r * n / runs; };  // run r is [runBegin(r), runBegin(r + 1))
    out.times.clear(), out.rotations.clear(), out.angleDegrees.clear(), out.speedDegrees.clear();
    std::vector<std::size_t> firstOut(runs), lastOut(runs);
    std::vector<double> w, x, y, z;
    // The least and greatest of value(i) over [b, e), in the order they come.
    const auto extremes = [](std::size_t b, std::size_t e, const auto& value) {
        std::size_t lo = b, hi = b;
        for (std::size_t i = b + 1; i < e; ++i) {
            if (value(i) < value(lo)) lo = i;
            if (value(i) > value(hi)) hi = i;
        }
        return lo <= hi ? std::pair{value(lo), value(hi)} : std::pair{value(hi), value(lo)};
    };
    for (std::size_t r = 0; r < runs; ++r) {
        const std::size_t b = runBegin(r), e = runBegin(r + 1);  // at least 2 samples: n > 2 * runs
        firstOut[r] = out.times.size();
        lastOut[r] = firstOut[r] + 1;
        out.times.push_back(dense.times[b]);
        out.times.push_back(dense.times[e - 1]);
        const auto add = [&](std::vector<double>& to, const auto& value) {
            const auto [first, second] = extremes(b, e, value);
            to.push_back(first);
            to.push_back(second);
        };
        add(w, [&](std::size_t i) { return dense.rotations[i].w(); });
        add(x, [&](std::size_t i) { return dense.rotations[i].x(); });
        add(y, [&](std::size_t i) { return dense.rotations[i].y(); });
        add(z, [&](std::size_t i) { return dense.rotations[i].z(); });
        add(out.angleDegrees, [&](std::size_t i) { return dense.angleDegrees[i]; });
        add(out.speedDegrees, [&](std::size_t i) { return dense.speedDegrees[i]; });
    }
    for (std::size_t i = 0; i < w.size(); ++i) out.rotations.push_back(Quatd::fromWxyz(w[i], x[i], y[i], z[i]));
    // An event between dense samples i-1 and i: between two runs when i begins
    // one, else inside run r, between its two samples.
    for (SeriesEvent& e : out.events) {
        std::size_t run = e.sample * runs / n;
        while (run + 1 < runs && runBegin(run + 1) <= e.sample) ++run;
        while (run > 0 && runBegin(run) > e.sample) --run;
        e.sample = runBegin(run) == e.sample ? firstOut[run] : lastOut[run];
    }
    return out;
}

RotationSeries sampleRotation(const scene::Scene& scene, std::size_t index, const std::vector<double>& times,
                              std::size_t maxKeys) {
    const scene::Object& object = scene.objects.at(index);
    const scene::RotationTrack& track = object.track;
    RotationSeries s;
    s.object = object.name;
    s.motion = describeMotion(track);
    s.times = times;
    const std::size_t n = times.size();
    s.rotations.reserve(n);
    for (double t : times) s.rotations.push_back(scene::evaluateRotation(track, t));

    // The first key's rotation is where "angle from the first key" counts from.
    const std::size_t keys = track.keyCount();
    const double firstTime = keys ? keyTimeOf(track, 0) : 0.0;
    const Quatd reference = scene::evaluateRotation(track, firstTime);
    s.angleDegrees.reserve(n);
    for (const Quatd& q : s.rotations) s.angleDegrees.push_back(shorterDegrees(reference, q));

    // Steps between samples, then jumps and flips.
    std::vector<double> step(n, 0.0);  // step[i]: from sample i−1 to i
    for (std::size_t i = 1; i < n; ++i) step[i] = shorterDegrees(s.rotations[i - 1], s.rotations[i]);
    std::vector<bool> jump(n, false);
    for (std::size_t i = 1; i < n; ++i) {
        const double before = i > 1 ? step[i - 1] : 0.0, after = i + 1 < n ? step[i + 1] : 0.0;
        jump[i] = step[i] > kJumpDegrees && step[i] > kJumpRatio * std::max(before, after);
        if (dot(s.rotations[i - 1], s.rotations[i]) < 0) s.events.push_back({SeriesEvent::Kind::Flip, i, step[i]});
        if (jump[i]) s.events.push_back({SeriesEvent::Kind::Jump, i, step[i]});
    }
    // Speed at a sample: the mean rate of the steps on either side that are not jumps.
    s.speedDegrees.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        double angle = 0, time = 0;
        for (std::size_t j : {i, i + 1}) {
            if (j == 0 || j >= n || jump[j]) continue;
            angle += step[j];
            time += times[j] - times[j - 1];
        }
        s.speedDegrees[i] = time > 0 ? angle / time : 0.0;
    }

    s.keyCount = keys;
    if (keys == 0 || n == 0) return s;
    const double t0 = times.front(), t1 = times.back();
    const auto keyTime = [&](std::size_t k) { return keyTimeOf(track, k); };
    const auto segmentName = [&](std::size_t k) {
        if (track.samples) return interpolationName(track.samples->interp);
        if (track.curve) return curveName(track.curve->interp);
        const scene::Key& key = track.keys[k];
        std::string name = interpolationName(key.interp);
        if (key.interp != scene::Interpolation::Step && key.ease.kind() != scene::Easing::Kind::Linear)
            name += ", " + key.ease.describe();
        if (key.turns != 0) name += ", " + std::to_string(key.turns) + (std::abs(key.turns) == 1 ? " turn" : " turns");
        return name;
    };
    // A looping track plays its keys again after the last: each cycle's keys
    // are marked where they play (backwards in every other pingpong cycle).
    const double first = keyTime(0), length = keyTime(keys - 1) - first;
    const bool loops = keys > 1 && track.loop != scene::LoopMode::Hold && length > 0;
    const double cycles = loops ? std::max(0.0, std::ceil((t1 - first) / length)) : 1.0;
    if (double(keys) * cycles > double(maxKeys)) return s;
    for (double c = 0; c < cycles; ++c) {
        const bool backwards = track.loop == scene::LoopMode::PingPong && std::fmod(c, 2.0) == 1.0;
        const double base = first + c * length;
        const auto playedAt = [&](std::size_t k) { return base + (backwards ? keyTime(keys - 1) - keyTime(k) : keyTime(k) - first); };
        for (std::size_t j = c == 0 ? 0 : 1; j < keys; ++j) {  // a cycle's first key is the last one's end
            const std::size_t k = backwards ? keys - 1 - j : j;
            const double t = playedAt(k);
            if (t >= t0 && t <= t1) s.keyTimes.push_back(t);
        }
        for (std::size_t j = 0; j + 1 < keys; ++j) {
            const std::size_t k = backwards ? keys - 2 - j : j;  // the segment from key k to k + 1
            const double from = backwards ? playedAt(k + 1) : playedAt(k), to = backwards ? playedAt(k) : playedAt(k + 1);
            if (to > t0 && from < t1) s.segments.push_back({std::max(from, t0), std::min(to, t1), segmentName(k)});
        }
    }
    return s;
}

}  // namespace versor::pictures
