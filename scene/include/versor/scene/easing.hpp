#pragma once
// Easing curves: map the fraction of a segment's time s in [0, 1] to the
// fraction of its motion. The CSS Easing Functions Level 1 curves:
// linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(x1, y1, x2, y2),
// and steps(n) (jump-end).
#include <string>
#include <string_view>

#include "versor/base/result.hpp"

namespace versor::scene {

class Easing {
public:
    enum class Kind { Linear, CubicBezier, Steps };

    /// linear
    Easing() = default;
    static Easing cubicBezier(double x1, double y1, double x2, double y2);
    static Easing steps(int count);
    /// Parses "linear", "ease", "ease-in", "ease-out", "ease-in-out",
    /// "cubic-bezier(x1, y1, x2, y2)" with x1, x2 in [0, 1], or "steps(n)"
    /// with n >= 1. Fails (bad input) saying what was expected.
    static base::Result<Easing> parse(std::string_view text);

    /// The eased fraction for s in [0, 1]; 0 at 0 and 1 at 1 exactly.
    double operator()(double s) const;

    Kind kind() const { return kind_; }
    std::string describe() const;

private:
    Kind kind_ = Kind::Linear;
    double x1_ = 0, y1_ = 0, x2_ = 1, y2_ = 1;
    int steps_ = 1;
};

}  // namespace versor::scene
