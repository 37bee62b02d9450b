#pragma once
// The functions behind ImageLibrary's table, one source file each job; only
// imaging/ sees them.
#include "versor/imaging/image_library.hpp"

namespace versor::imaging::detail {

std::optional<std::string> writerProblem(const std::string& extension, bool alpha);
std::optional<std::string> encode(const std::string& path, const render::Image& image,
                                  const render::FrameMetadata& metadata, const render::EncodeOptions& options,
                                  std::vector<unsigned char>& bytes);
std::optional<render::ImageFile> decode(std::string_view bytes, const std::string& path, render::ImageContent content,
                                        std::string& error);
std::optional<render::Image> rasterize(const pictures::Drawing& drawing, const std::string& font, std::string& error);
int textWidth(const std::string& text, int size, const std::string& font);
std::optional<std::string> drawLabels(render::Image& image, const std::vector<Label>& labels, int size,
                                      const std::array<float, 3>& colour, const std::string& font);
GifWriter* openGif(const std::string& path, int width, int height, int delayHundredths, std::string& error);
std::optional<std::string> appendGifFrame(GifWriter* gif, const std::uint8_t* rgb);
std::optional<std::string> closeGif(GifWriter* gif);

}  // namespace versor::imaging::detail
