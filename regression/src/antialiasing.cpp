#include "versor/regression/antialiasing.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace versor::regression {

namespace {
// Whether every value of `image` is a whole number of 8-bit levels (within
// what a float holds of k/255): then the rule works on the levels
// themselves, and ties of brightness are ties exactly as pixelmatch sees them.
bool onEightBitGrid(const image::ImageFile& image) {
    return std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) {
        const double levels = double(v) * 255;
        return std::fabs(levels - std::round(levels)) < 1e-3;
    });
}

// A pixel's straight colour and alpha in 0..255.
struct Rgba {
    double r, g, b, a;
};

Rgba rgbaOf(const image::ImageFile& image, bool eightBit, std::size_t pixel) {
    const float* px = image.pixels.data() + pixel * std::size_t(image.channels);
    const auto level = [eightBit](float v) {
        const double l = double(v) * 255;
        return eightBit ? std::round(l) : l;
    };
    Rgba out{};
    if (image.channels >= 3) {
        out.r = level(px[0]), out.g = level(px[1]), out.b = level(px[2]);
    } else {
        out.r = out.g = out.b = level(px[0]);
    }
    out.a = image.alphaChannel >= 0 ? level(px[image.alphaChannel]) : 255;
    if (image.alphaChannel >= 0 && !image.straightAlpha && out.a > 0) {
        // Premultiplied (OpenEXR): the straight colour the blending below expects.
        out.r = out.r * 255 / out.a, out.g = out.g * 255 / out.a, out.b = out.b * 255 / out.a;
    }
    return out;
}
}  // namespace

AntialiasingRule::AntialiasingRule(const image::ImageFile& a, const image::ImageFile& b)
    : a_{&a, onEightBitGrid(a)}, b_{&b, onEightBitGrid(b)}, width_(a.width), height_(a.height) {}

double AntialiasingRule::brightnessDelta(const Source& in, std::size_t centre, std::size_t neighbour) const {
    const Rgba c = rgbaOf(*in.image, in.eightBit, centre), n = rgbaOf(*in.image, in.eightBit, neighbour);
    double dr = c.r - n.r, dg = c.g - n.g, db = c.b - n.b;
    const double da = c.a - n.a;
    if (dr == 0 && dg == 0 && db == 0 && da == 0) return 0;
    // The luma weights pixelmatch uses (YIQ's Y), evaluated in its order.
    const auto luma = [](double r, double g, double b) { return r * 0.29889531 + g * 0.58662247 + b * 0.11448223; };
    if (c.a < 255 || n.a < 255) {
        // Both over white: c·a + 255·(255 − a), over 255, subtracted.
        dr = (c.r * c.a - n.r * n.a - 255 * da) / 255;
        dg = (c.g * c.a - n.g * n.a - 255 * da) / 255;
        db = (c.b * c.a - n.b * n.a - 255 * da) / 255;
        const double d = luma(dr, dg, db);
        return d == 0 && da != 0 ? da / 2 : d;  // equal brightness, different alpha: alpha sets the slope's direction
    }
    return luma(dr, dg, db);
}

bool AntialiasingRule::manySiblings(const image::ImageFile& image, int x1, int y1) const {
    const std::size_t n = std::size_t(image.channels);
    const float* centre = image.pixels.data() + (std::size_t(y1) * std::size_t(width_) + std::size_t(x1)) * n;
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, width_ - 1), y2 = std::min(y1 + 1, height_ - 1);
    // Past the frame's edge counts as one equal neighbour.
    int equal = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            const float* other = image.pixels.data() + (std::size_t(y) * std::size_t(width_) + std::size_t(x)) * n;
            equal += std::equal(centre, centre + n, other) ? 1 : 0;
            if (equal > 2) return true;
        }
    return false;
}

bool AntialiasingRule::onSlope(const Source& in, int x1, int y1) const {
    const int x0 = std::max(x1 - 1, 0), y0 = std::max(y1 - 1, 0);
    const int x2 = std::min(x1 + 1, width_ - 1), y2 = std::min(y1 + 1, height_ - 1);
    const std::size_t w = std::size_t(width_);
    const std::size_t centre = std::size_t(y1) * w + std::size_t(x1);
    int equal = (x1 == x0 || x1 == x2 || y1 == y0 || y1 == y2) ? 1 : 0;
    double lowest = 0, highest = 0;  // the most negative and most positive differences
    int lowX = 0, lowY = 0, highX = 0, highY = 0;
    // Columns outer, rows inner: which of two equally bright neighbours is
    // the extreme one depends on the order, and this is pixelmatch's.
    for (int x = x0; x <= x2; ++x)
        for (int y = y0; y <= y2; ++y) {
            if (x == x1 && y == y1) continue;
            const double delta = brightnessDelta(in, centre, std::size_t(y) * w + std::size_t(x));
            if (delta == 0) {
                if (++equal > 2) return false;  // a flat area, not a slope
            } else if (delta < lowest) {
                lowest = delta, lowX = x, lowY = y;
            } else if (delta > highest) {
                highest = delta, highX = x, highY = y;
            }
        }
    if (lowest == 0 || highest == 0) return false;  // not both darker and brighter neighbours
    const image::ImageFile &a = *a_.image, &b = *b_.image;
    return (manySiblings(a, lowX, lowY) && manySiblings(b, lowX, lowY)) ||
           (manySiblings(a, highX, highY) && manySiblings(b, highX, highY));
}

bool AntialiasingRule::forgives(std::size_t pixel) const {
    const int x = int(pixel % std::size_t(width_)), y = int(pixel / std::size_t(width_));
    return onSlope(a_, x, y) || onSlope(b_, x, y);
}

}  // namespace versor::regression
