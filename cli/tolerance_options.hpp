#pragma once
// The tolerance options `versor diff` and `versor check` share.
#include <CLI/CLI.hpp>

#include "versor/regression/tolerances.hpp"

namespace versor::cli {

inline void addToleranceOptions(CLI::App& cmd, regression::ToleranceOverrides& o) {
    const regression::Tolerances d;
    cmd.add_option("--fail", o.fail, "A pixel differs when a channel differs by more than this, 0..1 (default " +
                                         std::to_string(d.fail) + ")")->check(CLI::Range(0.0, 1.0));
    cmd.add_option("--fail-percent", o.failPercent,
                   "Percent of pixels that may differ (default " + std::to_string(d.failPercent) + ")")
        ->check(CLI::Range(0.0, 100.0));
    cmd.add_option("--hard-fail", o.hardFail, "No channel may differ by more than this (default " +
                                                  std::to_string(d.hardFail) + ")")->check(CLI::Range(0.0, 1.0));
    cmd.add_option("--mean-fail", o.meanFail, "Largest mean error over all channels (default " +
                                                  std::to_string(d.meanFail) + ")")->check(CLI::Range(0.0, 1.0));
}

}  // namespace versor::cli
