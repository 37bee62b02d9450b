// Labels on contact sheets, drawn by ImageBufAlgo through FreeType.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "image_functions.hpp"
#include "versor/base/file_access.hpp"

namespace versor::oiio::detail {

namespace IBA = OIIO::ImageBufAlgo;

int textWidth(const std::string& text, int size, const std::string& font) {
    const OIIO::ROI r = IBA::text_size(text, size, font);
    return r.defined() ? r.width() : -1;
}

base::Status drawLabels(image::Image& image, const std::vector<image::Label>& labels, int size,
                        const std::array<float, 3>& colour, const std::string& font) {
    // image::Image keeps rows bottom-up, RGB or RGBA; the buffer is
    // top row first with the 3 colour channels, as the text is drawn.
    const OIIO::ROI all(0, image.width, 0, image.height, 0, 1, 0, 3);
    const auto rowBytes = OIIO::stride_t(image.rowBytes());
    std::uint8_t* topRow = image.pixels.data() + std::size_t(image.height - 1) * image.rowBytes();
    OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, 3, OIIO::TypeDesc::UINT8));
    buffer.set_pixels(all, OIIO::TypeDesc::UINT8, topRow, OIIO::stride_t(image.stride()), -rowBytes);
    for (const image::Label& label : labels)
        if (!IBA::render_text(buffer, label.x, label.y, label.text, size, font, colour, IBA::TextAlignX::Center))
            return base::Error::system("cannot draw text with the font " + base::printable(font, 4096) + ": " +
                                       base::printable(buffer.geterror(), 1000));
    buffer.get_pixels(all, OIIO::TypeDesc::UINT8, topRow, OIIO::stride_t(image.stride()), -rowBytes);
    return {};
}

}  // namespace versor::oiio::detail
