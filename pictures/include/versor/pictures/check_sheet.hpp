#pragma once
// The contact sheet `versor check` (and Python's versor.check) puts first in
// its report for a failing scene: this run's checked frames, each labelled
// with its number and time.
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/pictures/sheet_frames.hpp"

namespace versor::pictures {

/// Writes DIRECTORY/sheet.png from a check's frames (the frames drawn, in
/// frame order), at most 24 of them picked evenly. Returns its path, or
/// fails saying why (no font, a frame that does not decode, the disk), with
/// the kind of the failing step; the check goes on without a sheet then,
/// whatever the kind.
base::Result<std::string> writeCheckSheet(const std::vector<FrameFile>& frames, const std::string& directory);

}  // namespace versor::pictures
