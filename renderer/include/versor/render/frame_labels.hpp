#pragma once
// The label of a scene's frames ([output] label, scene/frame_label.hpp),
// drawn onto each frame after it is read back, before any sink sees it: the
// frame files, previews and sheets all show the label as drawn here.
//
// The text is drawn by the image table's drawLabels (OpenImageIO through
// FreeType, with the font raster pictures use, image/font.hpp), so a scene
// with a label needs the image plugin even for PNG frames; without it, or
// without the font, the render fails before any frame is drawn (exit 3).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/image/image.hpp"
#include "versor/scene/frame_label.hpp"

namespace versor::render {

/// The text's size in pixels for frames `frameHeight` tall: a thirtieth of
/// the height, from 10 to 64 px (16 px on a 480-line frame).
int labelFontSize(int frameHeight);

/// The label's colour for a background (RGB in 0..1): white on a dark one
/// (relative luminance below 0.5), black on a light one.
std::array<float, 3> labelColour(const std::array<double, 4>& background);

/// For a scene with a label: the font to draw it with, after loading the
/// image table (a System error naming what to install when the plugin or
/// the font is missing). An empty string for a scene without a label.
base::Result<std::string> prepareFrameLabels(const scene::Scene& scene);

/// `text` drawn at `corner` of `image`, a margin of half the text's size
/// from its edges. On an image with alpha the pixels the text changes
/// become opaque, so the label shows wherever the frame is laid. A System
/// error naming the font when it cannot be drawn.
base::Status drawFrameLabel(image::Image& image, const std::string& text, scene::LabelCorner corner,
                            const std::array<double, 4>& background, const std::string& font);

/// The scene's label for `frame` (`states` evaluated at `time`), drawn
/// onto `image` with `font` (prepareFrameLabels); nothing when the scene
/// has no label.
base::Status labelFrame(image::Image& image, const scene::Scene& scene, std::int64_t frame, double time,
                        const std::vector<scene::ObjectState>& states, const std::string& font);

}  // namespace versor::render
