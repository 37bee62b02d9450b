#pragma once
// A frame's pixels in memory: 8 bits a channel, RGB or RGBA, rows stored
// bottom-up as OpenGL reads them (row 0 is the bottom of the picture).
// Writers flip while encoding, so no separate pass ever turns the rows.
#include <cstdint>
#include <vector>

namespace versor::render {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 3;
    std::vector<std::uint8_t> pixels;  ///< bottom-up rows, tightly packed

    std::size_t rowBytes() const { return std::size_t(width) * std::size_t(channels); }
    std::size_t byteCount() const { return rowBytes() * std::size_t(height); }
    /// The pixel at column x of row y counted from the top of the picture.
    const std::uint8_t* pixelFromTop(int x, int y) const {
        return pixels.data() + std::size_t(height - 1 - y) * rowBytes() + std::size_t(x) * std::size_t(channels);
    }
};

}  // namespace versor::render
