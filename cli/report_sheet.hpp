#pragma once
// The contact sheet `versor check` puts first in its report for a failing
// scene: this run's checked frames, each labelled with its number and time.
#include <optional>
#include <string>

#include "versor/regression/golden_check.hpp"

namespace versor::cli {

/// Writes DIRECTORY/sheet.png from the outcome's checked frames. Returns its
/// path, or nothing with `error` saying why (no font, a frame that does not
/// decode, the disk); the check goes on without a sheet then.
std::optional<std::string> writeReportSheet(const regression::CheckOutcome& outcome, const std::string& directory,
                                            std::string& error);

}  // namespace versor::cli
