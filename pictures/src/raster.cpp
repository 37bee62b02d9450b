#include "versor/image/image_library.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/raster.hpp"

namespace versor::pictures {

base::Result<image::Image> rasterize(const image::Drawing& drawing, const std::string& fontPath) {
    // Every label as the font path can draw it (font.hpp, drawableText).
    image::Drawing drawable = drawing;
    for (image::Shape& shape : drawable.shapes)
        if (auto* text = std::get_if<image::Text>(&shape)) text->text = drawableText(text->text);
    return image::imageLibrary().rasterize(drawable, fontPath);
}

}  // namespace versor::pictures
