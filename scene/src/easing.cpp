// CSS easing curves (CSS Easing Functions Level 1, §2-3).
#include "versor/scene/easing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace versor::scene {

Easing Easing::cubicBezier(double x1, double y1, double x2, double y2) {
    Easing e;
    e.kind_ = Kind::CubicBezier;
    e.x1_ = x1, e.y1_ = y1, e.x2_ = x2, e.y2_ = y2;
    return e;
}

Easing Easing::steps(int count) {
    Easing e;
    e.kind_ = Kind::Steps;
    e.steps_ = count;
    return e;
}

namespace {
// One coordinate of the Bézier with P0 = 0, P3 = 1 and inner controls a, b.
double bezier(double a, double b, double u) {
    const double v = 1 - u;
    return 3 * v * v * u * a + 3 * v * u * u * b + u * u * u;
}
double bezierDerivative(double a, double b, double u) {
    const double v = 1 - u;
    return 3 * v * v * a + 6 * v * u * (b - a) + 3 * u * u * (1 - b);
}

// "name(a, b, ...)" -> the numbers inside; false when the text has another shape.
bool parseCall(std::string_view text, std::string_view name, std::vector<double>& numbers) {
    if (text.substr(0, name.size()) != name) return false;
    std::string_view rest = text.substr(name.size());
    if (rest.size() < 2 || rest.front() != '(' || rest.back() != ')') return false;
    std::string inside(rest.substr(1, rest.size() - 2));
    std::replace(inside.begin(), inside.end(), ',', ' ');
    std::istringstream in(inside);
    double x;
    while (in >> x) numbers.push_back(x);
    return in.eof();
}
}  // namespace

// The named curves of CSS Easing Functions Level 1 (2.2, "cubic-bezier
// easing functions"), spelled once for parsing and for the message.
namespace {
struct NamedCurve {
    std::string_view name;
    double x1, y1, x2, y2;
};
constexpr NamedCurve kNamedCurves[] = {
    {"ease", 0.25, 0.1, 0.25, 1.0},
    {"ease-in", 0.42, 0.0, 1.0, 1.0},
    {"ease-out", 0.0, 0.0, 0.58, 1.0},
    {"ease-in-out", 0.42, 0.0, 0.58, 1.0},
};
}  // namespace

base::Result<Easing> Easing::parse(std::string_view text) {
    if (text == "linear") return Easing();
    for (const NamedCurve& c : kNamedCurves)
        if (text == c.name) return cubicBezier(c.x1, c.y1, c.x2, c.y2);
    std::vector<double> n;
    if (parseCall(text, "cubic-bezier", n)) {
        if (n.size() != 4 || !std::all_of(n.begin(), n.end(), [](double v) { return std::isfinite(v); }))
            return base::Error::badInput("expected cubic-bezier(x1, y1, x2, y2) with four numbers");
        if (n[0] < 0 || n[0] > 1 || n[2] < 0 || n[2] > 1)
            return base::Error::badInput("cubic-bezier x1 and x2 must lie in [0, 1] so the curve is a function of time");
        return cubicBezier(n[0], n[1], n[2], n[3]);
    }
    n.clear();
    if (parseCall(text, "steps", n)) {
        if (n.size() != 1 || n[0] < 1 || n[0] > 10000 || n[0] != std::floor(n[0]))
            return base::Error::badInput("expected steps(n) with a whole number n from 1 to 10000");
        return steps(int(n[0]));
    }
    std::string expected = "expected linear";
    for (const NamedCurve& c : kNamedCurves) expected.append(", ").append(c.name);
    expected += ", cubic-bezier(x1, y1, x2, y2) or steps(n)";
    return base::Error::badInput(std::move(expected));
}

double Easing::operator()(double s) const {
    if (s <= 0) return 0;
    if (s >= 1) return 1;
    switch (kind_) {
        case Kind::Linear: return s;
        case Kind::Steps: return std::floor(s * steps_) / steps_;  // jump-end
        case Kind::CubicBezier: break;
    }
    // Solve x(u) = s: Newton from u = s, falling back to bisection, which
    // always converges because x(u) is monotonic for x1, x2 in [0, 1].
    double u = s;
    for (int i = 0; i < 8; ++i) {
        const double dx = bezierDerivative(x1_, x2_, u);
        const double fx = bezier(x1_, x2_, u) - s;
        if (std::abs(fx) < 1e-14) return bezier(y1_, y2_, u);
        if (std::abs(dx) < 1e-9) break;
        u -= fx / dx;
        if (u < 0 || u > 1) break;
    }
    double lo = 0, hi = 1;
    u = s;
    for (int i = 0; i < 80; ++i) {
        u = 0.5 * (lo + hi);
        (bezier(x1_, x2_, u) < s ? lo : hi) = u;
    }
    return bezier(y1_, y2_, u);
}

std::string Easing::describe() const {
    char buffer[96];
    switch (kind_) {
        case Kind::Linear: return "linear";
        case Kind::Steps: std::snprintf(buffer, sizeof buffer, "steps(%d)", steps_); return buffer;
        case Kind::CubicBezier: break;
    }
    std::snprintf(buffer, sizeof buffer, "cubic-bezier(%g, %g, %g, %g)", x1_, y1_, x2_, y2_);
    return buffer;
}

}  // namespace versor::scene
