#pragma once
// When two images count as the same. Errors are per channel, in 0..1 (one
// 8-bit level is 1/255 ≈ 0.0039). The metrics, their ranges and defaults
// (and why those values) are scene::kCheckMetrics (check_metrics.hpp).
#include <optional>
#include <string>

#include "versor/scene/check_metrics.hpp"

namespace versor::regression {

struct Tolerances {
    // What each means: scene::kCheckMetrics' descriptions.
    double fail = scene::infoOf(scene::CheckMetric::Fail).defaultValue;
    double failPercent = scene::infoOf(scene::CheckMetric::FailPercent).defaultValue;
    double hardFail = scene::infoOf(scene::CheckMetric::HardFail).defaultValue;
    double meanFail = scene::infoOf(scene::CheckMetric::MeanFail).defaultValue;
    double ssimFail = scene::infoOf(scene::CheckMetric::SsimFail).defaultValue;
    scene::AntialiasingMode antialiasing = scene::AntialiasingMode::Strict;
    scene::CompareMetric metric = scene::CompareMetric::Pixels;

    /// Why these cannot judge a comparison (a value that is not a number in
    /// its range: NaN would pass everything), or nothing.
    std::optional<std::string> problem() const;
};

/// Overrides given somewhere (a scene's [check] table, the command line);
/// unset fields keep the value underneath.
struct ToleranceOverrides {
    std::optional<double> fail, failPercent, hardFail, meanFail, ssimFail;
    std::optional<scene::AntialiasingMode> antialiasing;
    std::optional<scene::CompareMetric> metric;
    Tolerances over(Tolerances base) const {
        for (const scene::CheckMetric m : scene::kAllCheckMetrics)
            if (const auto& value = scene::fieldOf(*this, m)) scene::fieldOf(base, m) = *value;
        if (antialiasing) base.antialiasing = *antialiasing;
        if (metric) base.metric = *metric;
        return base;
    }
};

/// The overrides a scene's [check] or a [[check.region]] table sets.
template <class Settings>
ToleranceOverrides overridesOf(const Settings& settings) {
    ToleranceOverrides o;
    for (const scene::CheckMetric m : scene::kAllCheckMetrics) scene::fieldOf(o, m) = scene::fieldOf(settings, m);
    o.antialiasing = settings.antialiasing;
    o.metric = settings.metric;
    return o;
}

}  // namespace versor::regression
