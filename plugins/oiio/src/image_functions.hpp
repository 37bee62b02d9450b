#pragma once
// The functions behind ImageLibrary's table, one source file each job; only
// plugins/oiio/ sees them.
#include "versor/image/image_library.hpp"

namespace versor::oiio {

/// The table of these functions: versor::oiio links it, the plugin exports it.
const image::ImageLibrary& linkedImageLibrary();

namespace detail {

base::Status canWrite(const std::string& extension, bool alpha);
base::Result<std::vector<unsigned char>> encode(const std::string& path, const image::Image& image,
                                                const image::FrameMetadata& metadata, const image::EncodeOptions& options);
base::Result<image::ImageFile> decode(std::string_view bytes, const std::string& path, image::ImageContent content);
base::Result<image::Image> rasterize(const image::Drawing& drawing, const std::string& font);
int textWidth(const std::string& text, int size, const std::string& font);
base::Status drawLabels(image::Image& image, const std::vector<image::Label>& labels, int size,
                        const std::array<float, 3>& colour, const std::string& font);
base::Result<image::GifWriter*> openGif(const std::string& path, int width, int height, int delayHundredths);
base::Status appendGifFrame(image::GifWriter* gif, const std::uint8_t* rgb);
base::Status closeGif(image::GifWriter* gif);

}  // namespace detail
}  // namespace versor::oiio
