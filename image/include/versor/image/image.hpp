#pragma once
// A frame's pixels in memory: 8-bit RGBA or RGB, rows stored bottom-up as
// OpenGL reads them (row 0 is the bottom of the picture). Writers flip while
// encoding, so no separate pass ever turns or repacks the rows. The renderer
// reads opaque frames back as RGB: the files hold no alpha for them, and a
// quarter of every frame in memory (buffers in flight, read-back) is saved.
#include <cstdint>
#include <vector>

namespace versor::image {

struct Image {
    int width = 0;
    int height = 0;
    bool alpha = false;                ///< written as RGBA (transparent background) or RGB
    /// Bottom-up rows, tightly packed, `channels` bytes a pixel. Colour is
    /// straight (not multiplied by alpha): the colour of what covers the
    /// pixel, with its coverage in alpha, as PNG stores it.
    std::vector<std::uint8_t> pixels;
    /// Bytes a pixel in memory: 4 (RGBA) or 3 (RGB). Contract: 4 when `alpha`;
    /// an opaque image may be either (its alpha in memory is then unused).
    int channels = 4;

    int fileChannels() const { return alpha ? 4 : 3; }
    std::size_t stride() const { return std::size_t(channels); }
    std::size_t rowBytes() const { return std::size_t(width) * stride(); }
    std::size_t byteCount() const { return rowBytes() * std::size_t(height); }
    /// The pixel at column x of row y counted from the top of the picture.
    const std::uint8_t* pixelFromTop(int x, int y) const {
        return pixels.data() + std::size_t(height - 1 - y) * rowBytes() + std::size_t(x) * stride();
    }
};

}  // namespace versor::image
