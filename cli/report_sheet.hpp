#pragma once
// The contact sheet `versor check` puts first in its report for a failing
// scene: this run's checked frames, each labelled with its number and time.
#include <string>

#include "versor/base/result.hpp"
#include "versor/regression/golden_check.hpp"

namespace versor::cli {

/// Writes DIRECTORY/sheet.png from the outcome's checked frames. Returns its
/// path, or fails saying why (no font, a frame that does not decode, the
/// disk), with the kind of the failing step; the check goes on without a
/// sheet then, whatever the kind.
base::Result<std::string> writeReportSheet(const regression::CheckOutcome& outcome, const std::string& directory);

}  // namespace versor::cli
