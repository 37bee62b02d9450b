#pragma once
// The tolerance options `versor diff` and `versor check` share.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/number_text.hpp"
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

/// An option's help from its metric: "<Description> (<unit>, default <d>)".
inline std::string metricHelp(const scene::CheckMetricInfo& info) {
    std::string help(info.description);
    help[0] = char(std::toupper(static_cast<unsigned char>(help[0])));
    return help + " (" + std::string(info.unit) + ", default " + base::significant(info.defaultValue, 4) + ")";
}

/// The flag of `info`, its help and its range, from the one table of metrics.
template <class Value>
CLI::Option* addMetricOption(CLI::App& cmd, const scene::CheckMetricInfo& info, Value& value) {
    return cmd.add_option(std::string(info.flag), value, metricHelp(info))
        ->check(finiteNumberFrom(info.low, info.high, info.rangeText()));
}

/// An option whose value is one of the names of `table`, stored as its enumerator.
template <class Enum, std::size_t N>
CLI::Option* addChoiceOption(CLI::App& cmd, const std::string& flag, std::optional<Enum>& value,
                             const base::NameTable<Enum, N>& table, const std::string& help) {
    return cmd
        .add_option_function<std::string>(
            flag, [&value, &table](const std::string& text) { value = base::parseIn(table, text); }, help)
        ->check(CLI::IsMember(base::namesIn(table)));
}

inline void addToleranceOptions(CLI::App& cmd, regression::ToleranceOverrides& o) {
    for (const scene::CheckMetric m : scene::kAllCheckMetrics) addMetricOption(cmd, scene::infoOf(m), scene::fieldOf(o, m));
    addChoiceOption(cmd, "--antialiasing", o.antialiasing, scene::kAntialiasingModes,
                    "strict (default) or tolerate: forgive differing pixels that look like anti-aliasing in either image "
                    "(pixelmatch's rule), counted apart");
    addChoiceOption(cmd, "--metric", o.metric, scene::kCompareMetrics,
                    "pixels (default: the per-pixel tolerances) or ssim: judge by the mean structural similarity "
                    "against --ssim-fail");
}

}  // namespace versor::cli
