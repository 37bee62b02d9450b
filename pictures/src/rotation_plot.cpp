#include "versor/pictures/rotation_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace versor::pictures {

// Shapes of the drawing model (image/drawing.hpp), one by one.
using namespace versor::image;

namespace {
constexpr Colour kInk{40, 40, 40};
constexpr Colour kGrid{225, 225, 228};
constexpr Colour kKey{120, 120, 130};
constexpr Colour kFlip{200, 0, 60};
constexpr Colour kJump{240, 120, 0};
// w in ink; x, y, z in the red, green and blue of versor's axes gizmo.
constexpr Colour kComponent[4] = {{30, 30, 30}, {214, 39, 40}, {44, 160, 44}, {31, 119, 180}};
constexpr const char* kComponentName[4] = {"w", "x", "y", "z"};
constexpr Colour kAngle{148, 103, 189};
constexpr Colour kSpeed{140, 86, 75};

// Enough digits to read back as the same value, for data attributes.
std::string exact(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}
std::string tickText(double v) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return buffer;
}
std::string jumpText(double degrees) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "jump %.0f deg", degrees);
    return buffer;
}

// A tick spacing of 1, 2 or 5 times a power of ten giving at most about `count` ticks.
double tickStep(double span, int count) {
    if (!(span > 0)) return 1;
    const double raw = span / count, power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * power >= raw) return m * power;
    return 10 * power;
}

// A width estimate for DejaVu Sans, whose average advance is about 0.55 em.
double textWidth(const std::string& s, double size) {
    std::size_t characters = 0;
    for (const char c : s) characters += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return double(characters) * size * 0.55;
}

struct Panel {
    double x, y, width, height;
    double t0, t1, lo, hi;
    double px(double t) const { return x + (t - t0) / (t1 - t0) * width; }
    double py(double v) const { return y + height - (std::clamp(v, lo, hi) - lo) / (hi - lo) * height; }
};

void drawPanelFrame(image::Drawing& d, const Panel& p, const std::string& name, const std::string& heading,
                    const std::vector<double>& ticks) {
    d.add(GroupBegin{"panel", {{"panel", name}, {"t0", exact(p.t0)}, {"t1", exact(p.t1)}, {"min", exact(p.lo)}, {"max", exact(p.hi)}}});
    d.add(Rect{p.x, p.y, p.width, p.height, kInk, true, true, {252, 252, 253}, "plot-box", {}});
    for (double v : ticks) {
        const double y = p.py(v);
        if (v != p.lo && v != p.hi) d.add(Line{{p.x, y}, {p.x + p.width, y}, kGrid, 1, false, "grid", {}});
        d.add(Text{{p.x - 6, y + 4}, tickText(v), 11, kInk, Anchor::End, "tick"});
    }
    const double step = tickStep(p.t1 - p.t0, 8);
    for (double t = std::ceil(p.t0 / step) * step; t <= p.t1 + step * 1e-9; t += step) {
        const double x = p.px(t);
        d.add(Line{{x, p.y + p.height}, {x, p.y + p.height + 4}, kInk, 1, false, "tick", {}});
        d.add(Text{{x, p.y + p.height + 16}, tickText(t), 11, kInk, Anchor::Middle, "tick"});
    }
    d.add(Text{{p.x, p.y - 7}, heading, 12, kInk, Anchor::Start, "panel-title"});
}

void drawKeys(image::Drawing& d, const Panel& p, const RotationSeries& s) {
    for (double t : s.keyTimes)
        d.add(Line{{p.px(t), p.y}, {p.px(t), p.y + p.height}, kKey, 1, true, "key", {{"time", exact(t)}}});
}

void drawEvents(image::Drawing& d, const Panel& p, const RotationSeries& s, std::size_t most, bool labels) {
    std::size_t drawn = 0;
    for (const SeriesEvent& e : s.events) {
        if (drawn++ >= most) break;
        // Between the two samples the event lies between.
        const double x = (p.px(s.times[e.sample - 1]) + p.px(s.times[e.sample])) / 2;
        const bool flip = e.kind == SeriesEvent::Kind::Flip;
        d.add(Line{{x, p.y}, {x, p.y + p.height}, flip ? kFlip : kJump, 2, false, flip ? "flip" : "jump",
                   {{"time", exact(s.times[e.sample])}, {"degrees", exact(e.degrees)}}});
        if (labels)
            d.add(Text{{x + 3, p.y + p.height - 4 - (flip ? 0 : 12)}, flip ? "flip" : jumpText(e.degrees), 10,
                       flip ? kFlip : kJump, Anchor::Start, "event-label"});
    }
}

Polyline curve(const Panel& p, const RotationSeries& s, const std::vector<double>& values, Colour colour, const std::string& cls) {
    Polyline line{{}, colour, 1.5, cls, {{"samples", std::to_string(values.size())}}};
    line.points.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) line.points.push_back({p.px(s.times[i]), p.py(values[i])});
    return line;
}
}  // namespace

image::Drawing plotRotations(const std::vector<RotationSeries>& series, const std::string& title, const PlotLayout& layout) {
    image::Drawing d;
    d.width = layout.width;
    d.title = title;
    const double block = layout.titleHeight + 3 * layout.panelHeight + 2 * layout.panelGap + layout.bottom + 20;
    d.height = int(std::ceil(std::max<double>(1.0, double(series.size())) * block + 10));
    const double panelWidth = layout.width - layout.left - layout.right;
    double top = 10;
    for (const RotationSeries& s : series) {
        const double t0 = s.times.empty() ? 0 : s.times.front();
        const double t1 = s.times.size() > 1 && s.times.back() > t0 ? s.times.back() : t0 + 1;
        d.add(GroupBegin{"object", {{"name", s.object}, {"samples", std::to_string(s.times.size())},
                                    {"keys", std::to_string(s.keyCount)}}});
        d.add(Text{{layout.left, top + 18}, s.object, 15, kInk, Anchor::Start, "object-name"});
        d.add(Text{{layout.left + textWidth(s.object, 15) + 12, top + 18}, s.motion, 12, kKey, Anchor::Start, "motion"});
        double y = top + layout.titleHeight + 14;

        // The quaternion's components, with the segments named along its top.
        Panel q{layout.left, y, panelWidth, layout.panelHeight, t0, t1, -1, 1};
        drawPanelFrame(d, q, "quaternion", "quaternion", {-1, -0.5, 0, 0.5, 1});
        double legend = layout.left + textWidth("quaternion", 12) + 14;
        for (int c = 0; c < 4; ++c) {
            d.add(Line{{legend, q.y - 11}, {legend + 14, q.y - 11}, kComponent[c], 2, false, "legend", {}});
            d.add(Text{{legend + 17, q.y - 7}, kComponentName[c], 12, kComponent[c], Anchor::Start, "legend"});
            legend += 34;
        }
        const auto has = [&](SeriesEvent::Kind kind) {
            return std::any_of(s.events.begin(), s.events.end(), [&](const SeriesEvent& e) { return e.kind == kind; });
        };
        if (has(SeriesEvent::Kind::Flip)) {
            d.add(Line{{legend + 6, q.y - 11}, {legend + 20, q.y - 11}, kFlip, 2, false, "legend", {}});
            d.add(Text{{legend + 23, q.y - 7}, "flip: q to −q", 12, kFlip, Anchor::Start, "legend"});
            legend += 110;
        }
        if (has(SeriesEvent::Kind::Jump)) {
            d.add(Line{{legend + 6, q.y - 11}, {legend + 20, q.y - 11}, kJump, 2, false, "legend", {}});
            d.add(Text{{legend + 23, q.y - 7}, "jump in the rotation", 12, kJump, Anchor::Start, "legend"});
        }
        drawKeys(d, q, s);
        for (const SeriesSegment& seg : s.segments) {
            const double x0 = q.px(seg.from), x1 = q.px(seg.to);
            std::string name = seg.interpolation;
            if (textWidth(name, 10) > x1 - x0 - 4) name = name.substr(0, name.find(','));
            if (textWidth(name, 10) > x1 - x0 - 4) name = name.substr(0, 1);
            if (textWidth(name, 10) <= x1 - x0) d.add(Text{{(x0 + x1) / 2, q.y + 12}, name, 10, kKey, Anchor::Middle, "segment"});
        }
        for (int c = 0; c < 4; ++c) {
            std::vector<double> values;
            values.reserve(s.rotations.size());
            for (const Quatd& r : s.rotations) values.push_back(c == 0 ? r.w() : c == 1 ? r.x() : c == 2 ? r.y() : r.z());
            d.add(curve(q, s, values, kComponent[c], std::string("series ") + kComponentName[c]));
        }
        drawEvents(d, q, s, layout.maxEventMarks, true);
        d.add(GroupEnd{});
        y += layout.panelHeight + layout.panelGap;

        Panel a{layout.left, y, panelWidth, layout.panelHeight, t0, t1, 0, 180};
        drawPanelFrame(d, a, "angle", "angle from the first key (degrees)", {0, 45, 90, 135, 180});
        drawKeys(d, a, s);
        d.add(curve(a, s, s.angleDegrees, kAngle, "series angle"));
        drawEvents(d, a, s, layout.maxEventMarks, false);
        d.add(GroupEnd{});
        y += layout.panelHeight + layout.panelGap;

        const double fastest = s.speedDegrees.empty() ? 0 : *std::max_element(s.speedDegrees.begin(), s.speedDegrees.end());
        const double step = tickStep(std::max(fastest, 1.0), 4);
        const double top_speed = std::max(step, std::ceil(fastest * 1.05 / step) * step);
        std::vector<double> ticks;
        for (double v = 0; v <= top_speed + step * 1e-9; v += step) ticks.push_back(v);
        Panel w{layout.left, y, panelWidth, layout.panelHeight, t0, t1, 0, top_speed};
        drawPanelFrame(d, w, "speed", "angular speed (degrees/s)", ticks);
        drawKeys(d, w, s);
        d.add(curve(w, s, s.speedDegrees, kSpeed, "series speed"));
        drawEvents(d, w, s, layout.maxEventMarks, false);
        d.add(GroupEnd{});
        y += layout.panelHeight;

        std::string footer = "time (s)";
        if (s.events.size() > layout.maxEventMarks)
            footer += "; " + std::to_string(s.events.size() - layout.maxEventMarks) + " more flips and jumps not marked";
        if (s.keyCount > s.keyTimes.size() && s.keyTimes.empty() && s.keyCount > 1)
            footer += "; " + std::to_string(s.keyCount) + " keys, too many to mark";
        d.add(Text{{layout.left + panelWidth / 2, y + 32}, footer, 12, kInk, Anchor::Middle, "axis-title"});
        d.add(GroupEnd{});
        top += block;
    }
    return d;
}

}  // namespace versor::pictures
