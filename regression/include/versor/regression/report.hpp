#pragma once
// Reports of a check: a self-contained HTML page for people (no network,
// no external scripts: images are embedded) and JUnit XML for CI systems.
#include <optional>
#include <string>

#include "versor/regression/golden_check.hpp"

namespace versor::regression {

/// Writes DIR/index.html and DIR/junit.xml. Returns an error message, or nothing.
std::optional<std::string> writeReports(const std::string& directory, const std::string& sceneName,
                                        const CheckOutcome& outcome, const Tolerances& tolerances);

/// The JUnit XML text alone (one testcase per frame).
std::string junitXml(const std::string& sceneName, const CheckOutcome& outcome, const Tolerances& tolerances);

}  // namespace versor::regression
