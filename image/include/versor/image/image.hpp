#pragma once
// A frame's pixels in memory: 8-bit RGBA, rows stored bottom-up as OpenGL
// reads them (row 0 is the bottom of the picture). Writers flip while
// encoding and drop alpha for opaque frames, so no separate pass ever turns
// or repacks the rows.
#include <cstdint>
#include <vector>

namespace versor::image {

struct Image {
    int width = 0;
    int height = 0;
    bool alpha = false;                ///< written as RGBA (transparent background) or RGB
    /// RGBA, bottom-up rows, tightly packed. Colour is straight (not
    /// multiplied by alpha): the colour of what covers the pixel, with its
    /// coverage in alpha, as PNG stores it.
    std::vector<std::uint8_t> pixels;

    static constexpr int kStride = 4;  ///< bytes a pixel in memory
    int fileChannels() const { return alpha ? 4 : 3; }
    std::size_t rowBytes() const { return std::size_t(width) * kStride; }
    std::size_t byteCount() const { return rowBytes() * std::size_t(height); }
    /// The pixel at column x of row y counted from the top of the picture.
    const std::uint8_t* pixelFromTop(int x, int y) const {
        return pixels.data() + std::size_t(height - 1 - y) * rowBytes() + std::size_t(x) * kStride;
    }
};

}  // namespace versor::image
