#pragma once
// The tolerance options `versor diff` and `versor check` share.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include "versor/regression/tolerances.hpp"

namespace versor::cli {

/// A finite number from `low` to `high`. CLI::Range lets "nan" through (every
/// comparison with NaN is false), and a NaN tolerance passed any pair of images.
inline CLI::Validator finiteNumberFrom(double low, double high, const std::string& range) {
    return CLI::Validator(
        [low, high, range](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !std::isfinite(value) || value < low || value > high)
                return "expected a number from " + range + ", found \"" + text + "\"";
            return "";
        },
        "NUMBER in " + range);
}

inline void addToleranceOptions(CLI::App& cmd, regression::ToleranceOverrides& o) {
    const regression::Tolerances d;
    cmd.add_option("--fail", o.fail, "A pixel differs when a channel differs by more than this, 0..1 (default " +
                                         std::to_string(d.fail) + ")")->check(finiteNumberFrom(0, 1, "0 to 1"));
    cmd.add_option("--fail-percent", o.failPercent,
                   "Percent of pixels that may differ (default " + std::to_string(d.failPercent) + ")")
        ->check(finiteNumberFrom(0, 100, "0 to 100"));
    cmd.add_option("--hard-fail", o.hardFail, "No channel may differ by more than this (default " +
                                                  std::to_string(d.hardFail) + ")")->check(finiteNumberFrom(0, 1, "0 to 1"));
    cmd.add_option("--mean-fail", o.meanFail, "Largest mean error over all channels (default " +
                                                  std::to_string(d.meanFail) + ")")->check(finiteNumberFrom(0, 1, "0 to 1"));
}

}  // namespace versor::cli
