#pragma once
// A rendered frame (bottom-up RGBA, straight alpha) as previews take it:
// top row first, opaque (a transparent frame laid over white: GIF keeps one
// bit of alpha and the videos none), optionally grown to a size by
// repeating the last column and row, so padding never shows as a border.
#include <cstdint>
#include <vector>

#include "versor/image/image.hpp"

namespace versor::pictures::detail {

/// `channels` 3 (RGB) or 4 (RGBA with alpha 255); `width` x `height` at
/// least the image's size.
inline void previewPixels(const image::Image& image, int channels, int width, int height, std::vector<std::uint8_t>& out) {
    out.resize(std::size_t(width) * std::size_t(height) * std::size_t(channels));
    std::uint8_t* o = out.data();
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* row = image.pixelFromTop(0, std::min(y, image.height - 1));
        for (int x = 0; x < width; ++x) {
            const std::uint8_t* p = row + std::size_t(std::min(x, image.width - 1)) * image.stride();
            const int a = image.alpha ? p[3] : 255;
            for (int c = 0; c < 3; ++c) *o++ = std::uint8_t((p[c] * a + 255 * (255 - a) + 127) / 255);
            if (channels == 4) *o++ = 255;
        }
    }
}

}  // namespace versor::pictures::detail
