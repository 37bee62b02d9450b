#include "versor/imaging/image_library.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/raster.hpp"

namespace versor::pictures {

std::optional<render::Image> rasterize(const Drawing& drawing, const std::string& fontPath, std::string& error) {
    // Every label as the font path can draw it (font.hpp, drawableText).
    Drawing drawable = drawing;
    for (Shape& shape : drawable.shapes)
        if (auto* text = std::get_if<Text>(&shape)) text->text = drawableText(text->text);
    return imaging::imageLibrary().rasterize(drawable, fontPath, error);
}

}  // namespace versor::pictures
