#include "versor/pictures/check_sheet.hpp"

#include <filesystem>

#include "versor/pictures/contact_sheet.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/sheet_frames.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"

namespace versor::pictures {

namespace {
constexpr int kColumns = 6;
// Most checks compare a handful of frames; a sheet of more would be too small to read.
constexpr std::size_t kMostTiles = 24;
}  // namespace

base::Result<std::string> writeCheckSheet(const std::vector<FrameFile>& frames, const std::string& directory) {
    const auto font = findFont();
    if (!font) return font.error();
    std::vector<SheetTile> tiles;
    for (const std::size_t i : pickEvenly(frames.size(), kMostTiles)) {
        auto tile = readFrameFile(frames[i]);
        if (!tile) return tile.error();
        if (!tiles.empty() && (tile->image.width != tiles[0].image.width || tile->image.height != tiles[0].image.height))
            // One scene's frames share its size: frames of two sizes are no longer the ones it drew.
            return base::Error::system("the checked frames differ in size");
        tiles.push_back(std::move(*tile));
    }
    const auto sheet = makeSheet(tiles, kColumns, *font);
    if (!sheet) return sheet.error();
    const std::string path = (std::filesystem::path(directory) / "sheet.png").string();
    if (const base::Status written = image::writeImageFile(path, sheet->image, {{{"versor:sheet", sheet->layout.describe()}}},
                                                           {9, image::PngFilter::Adaptive});
        !written)
        return written.error();
    return path;
}

}  // namespace versor::pictures
