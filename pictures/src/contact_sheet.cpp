#include "versor/pictures/contact_sheet.hpp"
#include "versor/pictures/font.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>

#include "versor/image/image_library.hpp"
#include "versor/base/file_access.hpp"

namespace versor::pictures {

namespace {
constexpr std::uint8_t kSheet[3] = {43, 45, 49};  // a neutral dark grey between tiles
constexpr std::array<float, 3> kLabel = {0.9f, 0.9f, 0.9f};
constexpr int kFontSize = 12;

// A tile: k×k blocks of the frame averaged (rounded), after its alpha is laid over the sheet.
std::vector<std::uint8_t> downscaled(const image::Image& frame, const SheetLayout& layout) {
    const int k = layout.scale, w = layout.tileWidth, h = layout.tileHeight;
    std::vector<std::uint8_t> out(std::size_t(w) * std::size_t(h) * 3);
    const unsigned n = unsigned(k * k);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            unsigned sum[3] = {0, 0, 0};
            for (int dy = 0; dy < k; ++dy)
                for (int dx = 0; dx < k; ++dx) {
                    const std::uint8_t* p = frame.pixelFromTop(x * k + dx, y * k + dy);
                    const unsigned a = frame.alpha ? p[3] : 255;
                    for (int c = 0; c < 3; ++c) sum[c] += (p[c] * a + kSheet[c] * (255 - a) + 127) / 255;
                }
            for (int c = 0; c < 3; ++c) out[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3 + std::size_t(c)] = std::uint8_t((sum[c] + n / 2) / n);
        }
    return out;
}

std::string seconds(double t) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.3f s", t);
    return buffer;
}

int textWidth(const std::string& text, const std::string& font) {
    const int width = image::imageLibrary().textWidth(text, kFontSize, font);
    return width >= 0 ? width : int(text.size()) * kFontSize;
}
}  // namespace

std::string SheetLayout::describe() const {
    return "tiles=" + std::to_string(tiles) + " columns=" + std::to_string(columns) + " rows=" + std::to_string(rows) +
           " scale=" + std::to_string(scale) + " tile=" + std::to_string(tileWidth) + "x" + std::to_string(tileHeight) +
           " padding=" + std::to_string(padding) + " label=" + std::to_string(labelHeight);
}

SheetLayout layoutSheet(int tiles, int columns, int frameWidth, int frameHeight) {
    SheetLayout l;
    l.tiles = tiles;
    l.columns = std::max(1, std::min(columns, tiles));
    l.rows = (tiles + l.columns - 1) / l.columns;
    for (l.scale = 1;; ++l.scale) {
        l.tileWidth = std::max(1, frameWidth / l.scale);
        l.tileHeight = std::max(1, frameHeight / l.scale);
        l.width = l.padding + l.columns * (l.tileWidth + l.padding);
        l.height = l.padding + l.rows * (l.tileHeight + l.labelHeight + l.padding);
        const bool smallest = l.tileWidth == 1 && l.tileHeight == 1;
        if ((l.width <= kMaxSheetWidth && l.height <= kMaxSheetHeight) || smallest) break;
    }
    return l;
}

std::vector<std::size_t> pickEvenly(std::size_t available, std::size_t tiles) {
    std::vector<std::size_t> out;
    if (available <= tiles) {
        for (std::size_t i = 0; i < available; ++i) out.push_back(i);
    } else if (tiles == 1) {
        out.push_back(0);
    } else {
        for (std::size_t i = 0; i < tiles; ++i) out.push_back(i * (available - 1) / (tiles - 1));
    }
    return out;
}

base::Result<std::pair<int, int>> parseGrid(const std::string& text) {
    const auto x = text.find('x');
    int columns = 0, rows = 0;
    const auto whole = [](std::string_view s, int& v) {
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
    };
    if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), columns) ||
        !whole(std::string_view(text).substr(x + 1), rows) || columns < 1 || rows < 1 || columns > kMaxGrid ||
        rows > kMaxGrid)
        return base::Error::badInput("expected COLUMNSxROWS with each 1 to " + std::to_string(kMaxGrid) + " (e.g. 6x4), found \"" +
                                     base::printable(text) + "\"");
    return std::pair{columns, rows};
}

std::string tileLabel(const SheetTile& tile, int tileWidth, const std::string& font) {
    // Measured as drawn: a file name's non-ASCII characters are drawn as drawableText has them.
    const std::string number = tile.frame ? std::to_string(*tile.frame) : drawableText(tile.name);
    const std::string time = tile.time ? "  " + seconds(*tile.time) : "";
    for (const std::string& candidate : {(tile.frame ? "frame " : "") + number + time, number + time})
        if (textWidth(candidate, font) <= tileWidth) return candidate;
    return number;
}

base::Result<Sheet> makeSheet(const std::vector<SheetTile>& tiles, int columns, const std::string& font) {
    if (tiles.empty()) return base::Error::badInput("no frames to put on the sheet");
    Sheet sheet;
    SheetLayout& l = sheet.layout;
    l = layoutSheet(int(tiles.size()), columns, tiles.front().image.width, tiles.front().image.height);
    image::Image& image = sheet.image;
    image.width = l.width;
    image.height = l.height;
    image.alpha = false;
    image.channels = 3;
    image.pixels.assign(image.byteCount(), 255);
    for (std::size_t p = 0; p < image.pixels.size(); p += image.stride())
        std::copy(kSheet, kSheet + 3, image.pixels.begin() + std::ptrdiff_t(p));
    std::vector<image::Label> labels;
    for (std::size_t i = 0; i < tiles.size(); ++i) {
        const int x = l.tileX(int(i)), y = l.tileY(int(i));
        const std::vector<std::uint8_t> tile = downscaled(tiles[i].image, l);
        for (int row = 0; row < l.tileHeight; ++row) {
            std::uint8_t* to = image.pixels.data() + std::size_t(l.height - 1 - (y + row)) * image.rowBytes() +
                               std::size_t(x) * image.stride();
            const std::uint8_t* from = tile.data() + std::size_t(row) * std::size_t(l.tileWidth) * 3;
            for (int column = 0; column < l.tileWidth; ++column, to += image.stride(), from += 3)
                std::copy(from, from + 3, to);
        }
        labels.push_back({x + l.tileWidth / 2, y + l.tileHeight + 15, tileLabel(tiles[i], l.tileWidth, font)});
    }
    if (base::Status drawn = image::imageLibrary().drawLabels(image, labels, kFontSize, kLabel, font); !drawn) return std::move(drawn).error();
    return sheet;
}

}  // namespace versor::pictures
