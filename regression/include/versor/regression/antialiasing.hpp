#pragma once
// Which differing pixels look like anti-aliasing: the rule of pixelmatch
// (github.com/mapbox/pixelmatch, its `antialiased`), after V. Vyšniauskas,
// "Anti-aliased pixel and intensity slope detector" (2009).
//
// A pixel is anti-aliased in an image when, among its 8 neighbours (fewer
// at the frame's edge, where the missing ones count as one equal
// neighbour), at most two have its brightness, some are darker and some
// brighter (it lies on an intensity slope), and the darkest or the
// brightest of them has at least three neighbours of its own stored colour
// in both images (that neighbour lies in a flat area, unchanged between the
// two). A differing pixel is forgiven when it is anti-aliased in either
// image. Brightness is the luma pixelmatch uses (0.29889531 R + 0.58662247 G
// + 0.11448223 B on 0..255 values) of the colour over white (pixelmatch's
// blending for the detector, so the two agree on transparent pixels too);
// pixels of equal brightness but different alpha differ by half their alpha
// difference. A neighbour has the pixel's brightness when their difference
// is exactly zero; it has its stored colour when every channel is equal.
#include <cstddef>

#include "versor/image/image_file.hpp"

namespace versor::regression {

class AntialiasingRule {
public:
    /// Two images of one size and channel count, which must outlive the rule.
    AntialiasingRule(const image::ImageFile& a, const image::ImageFile& b);

    /// Whether pixel `pixel` (an index, rows from the top) looks like
    /// anti-aliasing in either image.
    bool forgives(std::size_t pixel) const;

private:
    struct Source {
        const image::ImageFile* image;
        bool eightBit;  ///< every value on the 8-bit grid: worked on as whole levels, as pixelmatch's bytes
    };
    bool onSlope(const Source& in, int x, int y) const;
    bool manySiblings(const image::ImageFile& image, int x, int y) const;
    double brightnessDelta(const Source& in, std::size_t centre, std::size_t neighbour) const;

    Source a_, b_;
    int width_, height_;
};

}  // namespace versor::regression
