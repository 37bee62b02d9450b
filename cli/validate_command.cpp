// versor validate SCENE: load, report, summarize.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "scene_input.hpp"
#include "versor/image/font.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/names.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/number_text.hpp"

namespace versor::cli {

namespace {
constexpr double kDeg = 180 / std::numbers::pi;
// Segments listed in full up to this many; longer tracks show their first
// and last few and the statistics (--verbose lists all).
constexpr std::size_t kCompactSegments = 8, kEndSegments = 3;

// The largest step between consecutive keys and the fastest angular speed.
struct MotionStatistics {
    double largestDegrees = 0, fastestDegreesPerSecond = 0;
    std::size_t largestAt = 0, fastestAt = 0;
    void add(std::size_t segment, double degrees, double seconds) {
        if (degrees > largestDegrees) largestDegrees = degrees, largestAt = segment;
        const double speed = degrees / seconds;
        if (speed > fastestDegreesPerSecond) fastestDegreesPerSecond = speed, fastestAt = segment;
    }
};

void printSegment(const scene::RotationTrack& t, std::size_t k) {
    const scene::Key& a = t.keys[k];
    const scene::Segment& seg = t.segments[k];
    const double angle = std::abs(seg.angle) * kDeg;
    // The axis the motion turns about counter-clockwise, rounding noise removed.
    scene::Vec3 axis = seg.angle < 0 ? -seg.axis : seg.axis;
    for (int c = 0; c < 3; ++c) axis[c] = std::abs(axis[c]) < 1e-12 ? 0.0 : axis[c];
    std::printf("    segment %zu: %.3f s to %.3f s, %s, ease %s, %g° about (%.4g, %.4g, %.4g)", k, a.time,
                t.keys[k + 1].time, std::string(scene::nameOf(a.interp)).c_str(), a.ease.describe().c_str(), angle, axis.x, axis.y, axis.z);
    const double turns = std::floor(angle / 360 + 1e-9);
    if (turns >= 1) std::printf(", %g whole turn%s", turns, turns == 1 ? "" : "s");
    std::printf("\n");
}

void printKeys(const scene::RotationTrack& t, bool verbose) {
    const std::size_t n = t.segments.size();
    MotionStatistics stats;
    for (std::size_t k = 0; k < n; ++k) {
        stats.add(k, std::abs(t.segments[k].angle) * kDeg, t.keys[k + 1].time - t.keys[k].time);
        if (verbose || n <= kCompactSegments || k < kEndSegments || k >= n - kEndSegments) printSegment(t, k);
        else if (k == kEndSegments) std::printf("    ... %zu more segments (--verbose lists them) ...\n", n - 2 * kEndSegments);
    }
    if (n > kCompactSegments)
        std::printf("    largest step %g° (segment %zu), fastest %g°/s (segment %zu)\n", stats.largestDegrees, stats.largestAt,
                    stats.fastestDegreesPerSecond, stats.fastestAt);
}

void printSamples(const scene::SampledRotations& samples, bool verbose) {
    const auto& times = samples.times;
    const auto& q = samples.rotations;
    MotionStatistics stats;
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        const double degrees = scene::pathDegrees(q[k], q[k + 1]);
        stats.add(k, degrees, times[k + 1] - times[k]);
        if (verbose)
            std::printf("    segment %zu: %.6f s to %.6f s, %g°\n", k, times[k], times[k + 1], degrees);
    }
    std::printf("    largest step %g° (segment %zu), fastest %g°/s (segment %zu), %zu hemisphere flip%s corrected\n",
                stats.largestDegrees, stats.largestAt, stats.fastestDegreesPerSecond, stats.fastestAt, samples.signFlips,
                samples.signFlips == 1 ? "" : "s");
}

// A path's extent (the sides of its samples' box), its largest step between
// samples and its fastest speed over one, in scene units.
void printPath(const scene::Vec3Curve& c) {
    scene::Vec3 low = c.value(0), high = c.value(0);
    double largest = 0, fastest = 0;
    std::size_t largestAt = 0, fastestAt = 0;
    for (std::size_t k = 0; k < c.keyCount(); ++k) {
        low = glm::min(low, c.value(k));
        high = glm::max(high, c.value(k));
        if (k + 1 == c.keyCount()) break;
        const double step = glm::length(c.value(k + 1) - c.value(k)), speed = step / (c.times[k + 1] - c.times[k]);
        if (step > largest) largest = step, largestAt = k;
        if (speed > fastest) fastest = speed, fastestAt = k;
    }
    const scene::Vec3 sides = high - low;
    const char* how = c.interp == scene::CurveInterpolation::CubicSpline ? "cubic" : c.interp == scene::CurveInterpolation::Step ? "step" : "linear";
    std::printf("    path: %s, extent %g x %g x %g, largest step %g (segment %zu), fastest %g a second (segment %zu)\n",
                how, sides.x, sides.y, sides.z, largest, largestAt, fastest, fastestAt);
}

// A glTF channel: which one, what it moves, how, and over which times.
template <class Value>
void printCurve(const scene::Curve<Value>& c, const char* property) {
    std::printf("    %s: %s, %s, %zu key%s, %.6g s to %.6g s\n", base::printable(c.channel).c_str(), property,
                std::string(scene::nameOf(c.interp)).c_str(), c.keyCount(), c.keyCount() == 1 ? "" : "s", c.times.front(), c.times.back());
}

void printCurveRotation(const scene::QuatCurve& c, bool verbose) {
    printCurve(c, "rotation");
    MotionStatistics stats;
    for (std::size_t k = 0; k + 1 < c.keyCount(); ++k) {
        // The angle glTF's LINEAR slerp turns: along the shorter arc.
        const versor::Quatd a = scene::keyRotation(c, k), b = scene::keyRotation(c, k + 1);
        const double degrees = std::min(scene::pathDegrees(a, b), scene::pathDegrees(a, -b));
        stats.add(k, degrees, c.times[k + 1] - c.times[k]);
        if (verbose) std::printf("      segment %zu: %.6f s to %.6f s, %g°\n", k, c.times[k], c.times[k + 1], degrees);
    }
    if (c.keyCount() > 1)
        std::printf("      largest step %g° (segment %zu), fastest %g°/s (segment %zu)\n", stats.largestDegrees, stats.largestAt,
                    stats.fastestDegreesPerSecond, stats.fastestAt);
}

// The tolerances the scene's [check] table sets, by their keys, and its
// regions; nothing when it sets neither.
void printCheck(const scene::CheckSettings& c) {
    std::string set;
    for (const scene::CheckMetric m : scene::kAllCheckMetrics)
        if (const auto& value = scene::fieldOf(c, m))
            set += (set.empty() ? "" : ", ") + std::string(scene::infoOf(m).key) + " = " + base::significant(*value, 6);
    if (c.antialiasing) set += (set.empty() ? "" : ", ") + std::string("antialiasing = ") + std::string(base::nameIn(scene::kAntialiasingModes, *c.antialiasing));
    if (c.metric) set += (set.empty() ? "" : ", ") + std::string("metric = ") + std::string(base::nameIn(scene::kCompareMetrics, *c.metric));
    if (set.empty() && c.regions.empty()) return;
    std::printf("  check: %s", set.empty() ? "versor's tolerances" : (set + " (others: versor's defaults)").c_str());
    if (!c.regions.empty()) std::printf(", %zu region%s", c.regions.size(), c.regions.size() == 1 ? "" : "s");
    std::printf("\n");
}

void printSummary(const scene::Scene& s, bool verbose) {
    const scene::Output& out = s.output;
    std::printf("%s: ok\n", base::printable(s.file).c_str());
    const std::int64_t last = out.frameCount - 1;
    std::string frames;
    if (out.frameCount == 1) {
        frames = "1 frame (0, t = 0 s)";
    } else {
        char text[200];
        std::snprintf(text, sizeof text, "%lld frames (0 to %lld, t = 0 to %.6g s", static_cast<long long>(out.frameCount),
                      static_cast<long long>(last), out.timeOfFrame(last));
        frames = text;
        // ceil(D·fps) + 1 frames: the last one falls past the end and shows the end's pose.
        if (double(last) / out.fps > out.endTime) {
            std::snprintf(text, sizeof text, "; frame %lld, due at %.6g s, is clamped to the end of the animation",
                          static_cast<long long>(last), double(last) / out.fps);
            frames += text;
        }
        frames += ")";
    }
    std::printf("  output: %dx%d, %g fps, %s, %d samples%s\n", out.width, out.height, out.fps, frames.c_str(), out.samples,
                out.transparent() ? ", transparent background" : "");
    if (out.label) {
        // The first frame's text as it is drawn, so a label can be checked without rendering.
        std::vector<scene::ObjectState> states;
        scene::evaluateScene(s, out.timeOfFrame(0), states);
        const std::string text = image::drawableText(scene::labelText(*out.label, s, 0, out.timeOfFrame(0), states));
        std::printf("  label: %s, frame 0 reads \"%s\"\n", std::string(scene::nameOf(out.label->corner)).c_str(),
                    base::printable(text).c_str());
    }
    if (s.camera && s.camera->follows()) {
        // Which object it rides with or looks at, as the scene names them.
        const scene::Camera& c = *s.camera;
        std::string how;
        if (c.parent)
            how = std::string(c.follow == scene::CameraFollow::Position ? "moves with " : "rides with ") + s.objects[*c.parent].name;
        if (c.targetObject) how += (how.empty() ? "" : ", ") + std::string("looks at ") + s.objects[*c.targetObject].name;
        std::printf("  camera: follows: %s\n", base::printable(how).c_str());
    } else {
        std::printf("  camera: %s\n", s.camera && !s.camera->automatic ? "given" : "framed automatically");
    }
    std::printf("  lights: %zu%s\n", s.lights.size(), s.lights.empty() ? " (the default rig)" : "");
    printCheck(s.check);
    const auto own = std::count_if(s.objects.begin(), s.objects.end(), [](const scene::Object& o) { return !o.overlayOf; });
    std::printf("  objects: %zu\n", std::size_t(own));
    for (const scene::Object& o : s.objects) {
        if (o.overlayOf) continue;  // drawn with its object, listed as its `show`
        if (o.mesh)
            std::printf("  object \"%s\": mesh %s, %zu triangle%s%s", base::printable(o.name).c_str(),
                        base::printable(o.meshName).c_str(), o.mesh->triangleCount(), o.mesh->triangleCount() == 1 ? "" : "s",
                        o.mesh->flatNormalsDerived ? ", flat normals (the file has none)" : "");
        else
            std::printf("  object \"%s\": group (no mesh)", base::printable(o.name).c_str());
        if (o.parent) std::printf(", parent \"%s\"", base::printable(s.objects[*o.parent].name).c_str());
        if (o.showAxes) std::printf(", shows its axes");
        if (o.showAxis) std::printf(", shows its rotation axis");
        if (o.showTrail) std::printf(", shows its trail");
        if (o.showGhosts) std::printf(", shows its key poses");
        const scene::RotationTrack& t = o.track;
        // A path from a data file or from keys is a translation curve beside
        // the samples or keys, not a glTF channel.
        const bool path = o.translationCurve && (t.samples || !t.keys.empty());
        if (t.curve || (o.translationCurve && !path) || o.scaleCurve || o.weightsCurve) {
            std::printf(", glTF channels\n");
            if (o.translationCurve) printCurve(*o.translationCurve, "translation");
            if (t.curve) printCurveRotation(*t.curve, verbose);
            if (o.scaleCurve) printCurve(*o.scaleCurve, "scale");
            if (o.weightsCurve) printCurve(*o.weightsCurve, "weights");
            continue;
        }
        if (t.spin)
            std::printf(", spin %g°/s about (%g, %g, %g)\n", t.spin->speed * kDeg, t.spin->axis.x, t.spin->axis.y,
                        t.spin->axis.z);
        else if (t.samples && t.samples->times.size() > 1)
            std::printf(", %zu samples from %s, %.6g s to %.6g s, %s, loop %s\n", t.samples->times.size(),
                        base::printable(t.samples->file).c_str(), t.samples->times.front(), t.samples->times.back(),
                        std::string(scene::nameOf(t.samples->interp)).c_str(), std::string(scene::nameOf(t.loop)).c_str());
        else if (t.keys.size() > 1)
            std::printf(", %zu keys, loop %s\n", t.keys.size(), std::string(scene::nameOf(t.loop)).c_str());
        else
            std::printf(", static\n");
        if (t.samples && t.samples->times.size() > 1) printSamples(*t.samples, verbose);
        else printKeys(t, verbose);
        if (path) printPath(*o.translationCurve);
    }
}
}  // namespace

Command addValidateCommand(CLI::App& app) {
    struct Options {
        std::string path;
        bool verbose = false;
        SceneInputOptions input;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("validate", "Check a scene file and summarize it");
    cmd->add_option("scene", o->path, "Scene file (TOML)")->required();
    cmd->add_flag("-v,--verbose", o->verbose, "List every segment, however many");
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() {
        const auto scene = loadSceneReporting(o->path, o->input);
        if (!scene) return int(kBadInput);
        printSummary(*scene, o->verbose);
        return int(kSuccess);
    }};
}

}  // namespace versor::cli
