#pragma once
// Contact sheets: frames tiled in a grid, each scaled down by a whole
// factor (every tile pixel the mean of a k×k block of the frame's), with its
// frame number and time written under it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/image/image.hpp"

namespace versor::pictures {

struct SheetTile {
    image::Image image;           ///< a whole frame, straight alpha when it has any
    std::optional<std::int64_t> frame;  ///< its number, when known
    std::optional<double> time;         ///< seconds, when known
    std::string name;              ///< shown when the frame number is not known (a file name)
};

/// Where the tiles go. Tile i sits at column i % columns, row i / columns:
/// its top-left pixel at (padding + column·(tileWidth + padding),
/// padding + row·(tileHeight + labelHeight + padding)), its label in the
/// labelHeight pixels below it.
struct SheetLayout {
    int columns = 6, rows = 4;
    int tiles = 0;
    int scale = 1;  ///< the frames' size divided by this, rounded down, is the tile's
    int tileWidth = 0, tileHeight = 0;
    int padding = 8, labelHeight = 20;
    int width = 0, height = 0;
    int tileX(int i) const { return padding + (i % columns) * (tileWidth + padding); }
    int tileY(int i) const { return padding + (i / columns) * (tileHeight + labelHeight + padding); }
    /// "tiles=10 columns=4 rows=3 scale=1 tile=64x48 padding=8 label=20", stored in the sheet's file.
    std::string describe() const;
};

inline constexpr int kMaxSheetWidth = 1920;
inline constexpr int kMaxSheetHeight = 8192;
inline constexpr int kMaxGrid = 64;  ///< columns and rows each

/// The layout of `tiles` frames of `frameWidth`×`frameHeight` in `columns`
/// columns (as many rows as they need): the smallest scale at which the
/// sheet is at most kMaxSheetWidth wide and kMaxSheetHeight tall.
SheetLayout layoutSheet(int tiles, int columns, int frameWidth, int frameHeight);

/// Which of `available` frames `tiles` cells show: all of them when they
/// fit, else `tiles` spread evenly from the first to the last, both included.
std::vector<std::size_t> pickEvenly(std::size_t available, std::size_t tiles);

/// Parses "6x4": columns and rows, each 1..kMaxGrid. A BadInput error saying
/// what was expected otherwise.
base::Result<std::pair<int, int>> parseGrid(const std::string& text);

/// The label under a tile: "frame 12  0.400 s", shortened to "12  0.400 s"
/// and then "12" when the tile is too narrow for it.
std::string tileLabel(const SheetTile& tile, int tileWidth, const std::string& font);

struct Sheet {
    image::Image image;
    SheetLayout layout;
};

/// Every tile must have the first one's size. The image library's error
/// when it fails (a font it cannot read).
base::Result<Sheet> makeSheet(const std::vector<SheetTile>& tiles, int columns, const std::string& font);

}  // namespace versor::pictures
