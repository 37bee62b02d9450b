#pragma once
// When two images count as the same. Errors are per channel, in 0..1 (one
// 8-bit level is 1/255 ≈ 0.0039).
//
// The defaults rest on measurements (docs/regression-testing.md): on one
// Mesa version llvmpipe is bit-exact across runs, LP_NUM_THREADS and --jobs;
// a different SIMD width (another CPU) moves a few edge pixels by a few
// levels. The defaults absorb that and still fail a rotation off by 1°.
#include <optional>
#include <string>

namespace versor::regression {

struct Tolerances {
    /// A pixel is "different" when any channel differs by more than this.
    double fail = 4.0 / 255;
    /// The share of pixels (percent) allowed to be different.
    double failPercent = 0.05;
    /// No channel of any pixel may differ by more than this.
    double hardFail = 0.25;
    /// The mean error over every channel of every pixel may not exceed this.
    double meanFail = 0.001;

    /// Why these cannot judge a comparison (a value that is not a number in
    /// its range: NaN would pass everything), or nothing.
    std::optional<std::string> problem() const;
};

/// Overrides given somewhere (a scene's [check] table, the command line);
/// unset fields keep the value underneath.
struct ToleranceOverrides {
    std::optional<double> fail, failPercent, hardFail, meanFail;
    Tolerances over(Tolerances base) const {
        if (fail) base.fail = *fail;
        if (failPercent) base.failPercent = *failPercent;
        if (hardFail) base.hardFail = *hardFail;
        if (meanFail) base.meanFail = *meanFail;
        return base;
    }
};

}  // namespace versor::regression
