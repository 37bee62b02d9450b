#include "report_sheet.hpp"

#include <filesystem>

#include "versor/pictures/contact_sheet.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/sheet_frames.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"

namespace versor::cli {

namespace {
constexpr int kColumns = 6;
// Most checks compare a handful of frames; a sheet of more would be too small to read.
constexpr std::size_t kMostTiles = 24;
}  // namespace

base::Result<std::string> writeReportSheet(const regression::CheckOutcome& outcome, const std::string& directory) {
    const auto font = pictures::findFont();
    if (!font) return font.error();
    std::vector<pictures::SheetTile> tiles;
    for (const std::size_t i : pictures::pickEvenly(outcome.frames.size(), kMostTiles)) {
        const regression::FrameCheck& f = outcome.frames[i];
        auto tile = pictures::readFrameFile({f.actualPath, f.frame});
        if (!tile) return tile.error();
        if (!tiles.empty() && (tile->image.width != tiles[0].image.width || tile->image.height != tiles[0].image.height))
            // One scene's frames share its size: frames of two sizes are no longer the ones it drew.
            return base::Error::system("the checked frames differ in size");
        tiles.push_back(std::move(*tile));
    }
    const auto sheet = pictures::makeSheet(tiles, kColumns, *font);
    if (!sheet) return sheet.error();
    const std::string path = (std::filesystem::path(directory) / "sheet.png").string();
    if (const base::Status written = image::writeImageFile(path, sheet->image, {{{"versor:sheet", sheet->layout.describe()}}},
                                                           {9, image::PngFilter::Adaptive});
        !written)
        return written.error();
    return path;
}

}  // namespace versor::cli
