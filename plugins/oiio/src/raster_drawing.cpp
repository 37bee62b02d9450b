// Drawing a image::Drawing into pixels with ImageBufAlgo (pictures/raster.hpp says why).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "image_functions.hpp"
#include "versor/base/file_access.hpp"

namespace versor::oiio::detail {

using namespace versor::image;  // the drawing model, shape by shape

namespace {
namespace IBA = OIIO::ImageBufAlgo;

constexpr int kScale = 2;  // supersampling: drawn at twice the size, then box-filtered down

std::array<float, 3> rgb(Colour c) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f}; }

// A visitor of the drawing's shapes. Only text can fail; the first text the
// font cannot draw is kept (the rest are skipped), and rasterize returns it.
// The plugin table itself (image_library.hpp) already carries base::Result
// across the dlopen boundary, so this is the plugin's own business.
struct Painter {
    OIIO::ImageBuf& buffer;
    const std::string& font;
    std::optional<base::Error> failure;

    int px(double v) const { return int(std::lround(v * kScale)); }

    void segment(Point a, Point b, Colour c, double width) {
        const auto colour = rgb(c);
        const int strokes = std::max(1, int(std::lround(width * kScale)));
        const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
        // Parallel one-pixel lines across the stroke's width, offset along its normal.
        const double nx = length > 0 ? -dy / length : 0, ny = length > 0 ? dx / length : 1;
        for (int s = 0; s < strokes; ++s) {
            const double offset = (s - (strokes - 1) / 2.0) / kScale;
            IBA::render_line(buffer, px(a.x + nx * offset), px(a.y + ny * offset), px(b.x + nx * offset),
                             px(b.y + ny * offset), colour);
        }
    }

    void operator()(const GroupBegin&) {}
    void operator()(const GroupEnd&) {}
    void operator()(const Rect& r) {
        const int x0 = px(r.x), y0 = px(r.y), x1 = px(r.x + r.width) - 1, y1 = px(r.y + r.height) - 1;
        if (x1 < x0 || y1 < y0) return;
        if (r.filled) IBA::render_box(buffer, x0, y0, x1, y1, rgb(r.fill), true);
        if (r.outlined)
            for (int inset = 0; inset < kScale; ++inset)
                IBA::render_box(buffer, x0 + inset, y0 + inset, x1 - inset, y1 - inset, rgb(r.stroke), false);
    }
    void operator()(const Line& l) {
        if (!l.dashed) return segment(l.from, l.to, l.stroke, l.width);
        const double length = std::hypot(l.to.x - l.from.x, l.to.y - l.from.y);
        for (double at = 0; at < length; at += 7) {  // 4 on, 3 off, as the SVG's dash array
            const double end = std::min(at + 4, length);
            const auto lerp = [&](double d) {
                return Point{l.from.x + (l.to.x - l.from.x) * d / length, l.from.y + (l.to.y - l.from.y) * d / length};
            };
            segment(lerp(at), lerp(end), l.stroke, l.width);
        }
    }
    void operator()(const Polyline& p) {
        for (std::size_t i = 1; i < p.points.size(); ++i) segment(p.points[i - 1], p.points[i], p.stroke, p.width);
    }
    void operator()(const Dot& d) {
        const double cx = d.centre.x * kScale, cy = d.centre.y * kScale, r = d.radius * kScale;
        for (int y = int(std::floor(cy - r)); y <= int(std::ceil(cy + r)); ++y) {
            const double h = r * r - (y - cy) * (y - cy);
            if (h < 0) continue;
            const double half = std::sqrt(h);
            IBA::render_box(buffer, int(std::lround(cx - half)), y, int(std::lround(cx + half)), y, rgb(d.fill), true);
        }
    }
    void operator()(const Text& t) {
        if (failure || t.text.empty()) return;
        static const OIIO::ImageBufAlgo::TextAlignX align[] = {IBA::TextAlignX::Left, IBA::TextAlignX::Center,
                                                               IBA::TextAlignX::Right};
        const auto colour = rgb(t.colour);
        if (!IBA::render_text(buffer, px(t.at.x), px(t.at.y), t.text, px(t.size), font, colour, align[int(t.anchor)]))
            failure = base::Error::system("cannot draw text with the font " + base::printable(font, 4096) + ": " +
                                          base::printable(buffer.geterror(), 1000));
    }
};
}  // namespace

base::Result<image::Image> rasterize(const Drawing& drawing, const std::string& fontPath) {
    // Eight bits a channel: a tall page of plots at twice its size stays within a few hundred megabytes.
    OIIO::ImageBuf big(OIIO::ImageSpec(drawing.width * kScale, drawing.height * kScale, 3, OIIO::TypeDesc::UINT8));
    IBA::fill(big, rgb(drawing.background));
    Painter painter{big, fontPath, std::nullopt};
    for (const Shape& s : drawing.shapes) std::visit(painter, s);
    if (painter.failure) return *std::move(painter.failure);
    OIIO::ImageBuf small;
    const OIIO::ROI roi(0, drawing.width, 0, drawing.height, 0, 1, 0, 3);
    if (!IBA::resize(small, big, "box", 1.0f, roi))
        return base::Error::system("cannot filter the picture down: " + base::printable(small.geterror(), 1000));
    image::Image image;
    image.width = drawing.width;
    image.height = drawing.height;
    image.alpha = false;
    std::vector<std::uint8_t> rows(std::size_t(drawing.width) * std::size_t(drawing.height) * 4, 255);
    // Top row first from the library; image::Image keeps rows bottom-up.
    const auto rowBytes = OIIO::stride_t(image.rowBytes());
    small.get_pixels(roi, OIIO::TypeDesc::UINT8, rows.data() + (drawing.height - 1) * rowBytes, 4, -rowBytes);
    image.pixels = std::move(rows);
    return image;
}

}  // namespace versor::oiio::detail
