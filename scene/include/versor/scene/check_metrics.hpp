#pragma once
// The measures `versor check` and `versor diff` judge a frame by, spelled
// once: each one's key (a scene's [check] and [[check.region]] tables, a CI
// policy file), its flag (check and diff), its range, its default and what
// it means. The loader, the policy, the command line and its --help, the
// report and docs/regression-testing.md's table (a test compares them) all
// read this table, so a metric is added here and where it is measured.
//
// It sits in scene, the lowest library both io (which reads the keys) and
// regression (which compares with the values) see.
//
// Errors are per channel, in 0..1 (one 8-bit level is 1/255 ≈ 0.0039). The
// defaults rest on measurements (docs/regression-testing.md): on one Mesa
// version llvmpipe is bit-exact across runs, LP_NUM_THREADS and --jobs; a
// different SIMD width (another CPU) moves a few edge pixels by a few levels.
// The defaults absorb that and still fail a rotation off by 1°.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "versor/base/name_table.hpp"
#include "versor/base/number_text.hpp"

namespace versor::scene {

/// The tolerances, in the order of kCheckMetrics, ToleranceSources and a
/// policy's `loosest`.
enum class CheckMetric { Fail, FailPercent, HardFail, MeanFail, SsimFail };

struct CheckMetricInfo {
    std::string_view key;   ///< under [check], [[check.region]] and in a --policy file
    std::string_view flag;  ///< of `versor check` and `versor diff`
    double low, high;       ///< the range, both ends included
    double defaultValue;
    std::string_view defaultText;  ///< the default as docs write it ("4/255" for 4/255)
    std::string_view unit;
    std::string_view description;  ///< one line, lower case, no full stop
    /// A measure that must stay at least this (a similarity), not at most:
    /// a smaller value is the looser one.
    bool atLeast = false;

    /// "0 to 1": for messages and --help.
    std::string rangeText() const;
};

inline constexpr std::array<CheckMetricInfo, 5> kCheckMetrics{{
    {"fail", "--fail", 0, 1, 4.0 / 255, "4/255", "per channel",
     "a pixel is different when any channel differs by more than this"},
    {"fail_percent", "--fail-percent", 0, 100, 0.05, "0.05", "percent of the pixels compared",
     "the percentage of pixels that may be different"},
    {"hard_fail", "--hard-fail", 0, 1, 0.25, "0.25", "per channel",
     "no channel of any pixel may differ by more than this"},
    {"mean_fail", "--mean-fail", 0, 1, 0.001, "0.001", "per channel",
     "the mean error over all channels and pixels may not exceed this"},
    // 0.999: on the example scenes it forgives a 0.1° change of a key (one
    // frame of 24 fails) and keeps 17 of the 18 frames a 1° change fails
    // strictly, as versor's defaults keep a wrong rotation failing; 0.99
    // would forgive 22 of 24 frames of a 1° change (docs/regression-testing.md, measured).
    {"ssim_fail", "--ssim-fail", 0, 1, 0.999, "0.999", "mean SSIM",
     "with metric = \"ssim\", the mean structural similarity may not fall below this", true},
}};

/// Not a tolerance of a comparison but a bound on what a scene leaves out:
/// `versor check --max-ignored` and a policy file's key alone (no scene or
/// region sets it, and `diff` compares every pixel).
inline constexpr CheckMetricInfo kMaxIgnored{"max_ignored", "--max-ignored", 0, 1, 0.5, "0.5",
                                             "a fraction",
                                             "the largest share of a frame's pixels a scene may leave out"};

inline constexpr std::array<CheckMetric, 5> kAllCheckMetrics{CheckMetric::Fail, CheckMetric::FailPercent,
                                                             CheckMetric::HardFail, CheckMetric::MeanFail,
                                                             CheckMetric::SsimFail};

constexpr const CheckMetricInfo& infoOf(CheckMetric metric) { return kCheckMetrics[std::size_t(metric)]; }

/// The field of `metric` in any struct that has the five by their names
/// (CheckSettings, CheckRegion, regression::Tolerances, ToleranceOverrides).
template <class Settings>
constexpr auto& fieldOf(Settings& settings, CheckMetric metric) {
    switch (metric) {
        case CheckMetric::Fail: return settings.fail;
        case CheckMetric::FailPercent: return settings.failPercent;
        case CheckMetric::HardFail: return settings.hardFail;
        case CheckMetric::MeanFail: return settings.meanFail;
        case CheckMetric::SsimFail: break;
    }
    return settings.ssimFail;
}

static_assert([] {
    for (const auto& m : kCheckMetrics)
        if (!(m.low <= m.defaultValue && m.defaultValue <= m.high)) return false;
    return kMaxIgnored.low <= kMaxIgnored.defaultValue && kMaxIgnored.defaultValue <= kMaxIgnored.high;
}(), "every default lies in its range");

/// How a differing pixel that looks like anti-aliasing is judged
/// ([check] antialiasing, --antialiasing): Strict counts it as any other,
/// Tolerate forgives it by pixelmatch's rule (regression/antialiasing.hpp).
enum class AntialiasingMode { Strict, Tolerate };
inline constexpr base::NameTable<AntialiasingMode, 2> kAntialiasingModes{{
    {AntialiasingMode::Strict, "strict", "every differing pixel counts"},
    {AntialiasingMode::Tolerate, "tolerate", "differing pixels that look like anti-aliasing are forgiven, and counted apart"},
}};

/// What judges a frame ([check] metric, --metric): Pixels, the per-pixel
/// tolerances; Ssim, the mean structural similarity against ssim_fail
/// (regression/ssim.hpp).
enum class CompareMetric { Pixels, Ssim };
inline constexpr base::NameTable<CompareMetric, 2> kCompareMetrics{{
    {CompareMetric::Pixels, "pixels", "the per-pixel tolerances"},
    {CompareMetric::Ssim, "ssim", "the mean structural similarity against ssim_fail"},
}};

inline std::string CheckMetricInfo::rangeText() const {
    return base::significant(low, 15) + " to " + base::significant(high, 15);
}

}  // namespace versor::scene
