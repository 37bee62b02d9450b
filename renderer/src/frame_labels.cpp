#include "versor/render/frame_labels.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "versor/base/errors.hpp"
#include "versor/image/font.hpp"
#include "versor/image/image_library.hpp"
#include "versor/scene/scene.hpp"

namespace versor::render {

namespace {
// sRGB to linear (IEC 61966-2-1), for the background's luminance.
double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
}  // namespace

int labelFontSize(int frameHeight) { return std::clamp(int(std::lround(frameHeight / 30.0)), 10, 64); }

std::array<float, 3> labelColour(const std::array<double, 4>& background) {
    const double luminance = 0.2126 * linear(background[0]) + 0.7152 * linear(background[1]) + 0.0722 * linear(background[2]);
    return luminance < 0.5 ? std::array<float, 3>{1, 1, 1} : std::array<float, 3>{0, 0, 0};
}

base::Result<std::string> prepareFrameLabels(const scene::Scene& scene) {
    if (!scene.output.label) return std::string();
    auto font = image::findFont();
    if (!font) return base::Error::system("[output] label: " + font.error().message);
    try {
        (void)image::imageLibrary();  // throws when the plugin is missing
    } catch (const base::SystemFailure& e) {
        return base::Error::system(std::string("[output] label is drawn with the image plugin: ") + e.what());
    }
    return font;
}

base::Status drawFrameLabel(image::Image& image, const std::string& text, scene::LabelCorner corner,
                            const std::array<double, 4>& background, const std::string& font) {
    const std::string drawn = image::drawableText(text);
    if (drawn.empty()) return {};
    const image::ImageLibrary& library = image::imageLibrary();
    const int size = labelFontSize(image.height);
    const int margin = size / 2;
    int width = library.textWidth(drawn, size, font);
    if (width < 0) width = 0;
    const bool left = corner == scene::LabelCorner::TopLeft || corner == scene::LabelCorner::BottomLeft;
    const bool top = corner == scene::LabelCorner::TopLeft || corner == scene::LabelCorner::TopRight;
    // drawLabels centres the text on x; its baseline is y from the top. The
    // ascent of DejaVu Sans' capitals and digits is 0.73 of the size, its
    // descent 0.24.
    const int x = left ? margin + width / 2 : image.width - margin - (width - width / 2);
    const int y = top ? margin + int(std::lround(0.76 * size)) : image.height - margin - int(std::lround(0.24 * size));
    std::vector<std::uint8_t> before;
    if (image.alpha) before = image.pixels;
    if (base::Status status = library.drawLabels(image, {{x, y, drawn}}, size, labelColour(background), font); !status)
        return status;
    if (image.alpha)
        for (std::size_t p = 0; p < image.pixels.size(); p += std::size_t(image.stride()))
            if (!std::equal(before.begin() + std::ptrdiff_t(p), before.begin() + std::ptrdiff_t(p + 3), image.pixels.begin() + std::ptrdiff_t(p)))
                image.pixels[p + 3] = 255;
    return {};
}

base::Status labelFrame(image::Image& image, const scene::Scene& scene, std::int64_t frame, double time,
                        const std::vector<scene::ObjectState>& states, const std::string& font) {
    if (!scene.output.label) return {};
    return drawFrameLabel(image, scene::labelText(*scene.output.label, scene, frame, time, states), scene.output.label->corner,
                          scene.output.background, font);
}

}  // namespace versor::render
