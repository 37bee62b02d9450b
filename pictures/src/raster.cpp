#include "versor/image/image_library.hpp"
#include "versor/pictures/font.hpp"
#include "versor/pictures/raster.hpp"

namespace versor::pictures {

std::optional<image::Image> rasterize(const image::Drawing& drawing, const std::string& fontPath, std::string& error) {
    // Every label as the font path can draw it (font.hpp, drawableText).
    image::Drawing drawable = drawing;
    for (image::Shape& shape : drawable.shapes)
        if (auto* text = std::get_if<image::Text>(&shape)) text->text = drawableText(text->text);
    base::Result<image::Image> image = image::imageLibrary().rasterize(drawable, fontPath);
    if (!image) {
        error = image.error().message;
        return std::nullopt;
    }
    return std::move(image).value();
}

}  // namespace versor::pictures
