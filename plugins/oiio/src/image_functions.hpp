#pragma once
// The functions behind ImageLibrary's table, one source file each job; only
// plugins/oiio/ sees them.
#include "versor/image/image_library.hpp"

namespace versor::oiio {

/// The table of these functions: versor::oiio links it, the plugin exports it.
const image::ImageLibrary& linkedImageLibrary();

namespace detail {

std::optional<std::string> writerProblem(const std::string& extension, bool alpha);
std::optional<std::string> encode(const std::string& path, const image::Image& image,
                                  const image::FrameMetadata& metadata, const image::EncodeOptions& options,
                                  std::vector<unsigned char>& bytes);
std::optional<image::ImageFile> decode(std::string_view bytes, const std::string& path, image::ImageContent content,
                                        std::string& error);
std::optional<image::Image> rasterize(const image::Drawing& drawing, const std::string& font, std::string& error);
int textWidth(const std::string& text, int size, const std::string& font);
std::optional<std::string> drawLabels(image::Image& image, const std::vector<image::Label>& labels, int size,
                                      const std::array<float, 3>& colour, const std::string& font);
image::GifWriter* openGif(const std::string& path, int width, int height, int delayHundredths, std::string& error);
std::optional<std::string> appendGifFrame(image::GifWriter* gif, const std::uint8_t* rgb);
std::optional<std::string> closeGif(image::GifWriter* gif);

}  // namespace detail
}  // namespace versor::oiio
