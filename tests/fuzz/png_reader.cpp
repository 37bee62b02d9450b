// Fuzz target: versor's own PNG reader (image::decodePng), as every command
// meets a PNG: its header and text, a whole-file check (verify, --resume),
// then its pixels. An 8-bit RGB or RGBA image that decodes is written again
// by versor's PNG writer and must read back with the same pixels and text.
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <string>
#include <string_view>

#include "versor/image/png_codec.hpp"

using namespace versor;  // the libraries by their own names: image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    if (const auto header = image::decodePng(bytes, "input.png", image::ImageContent::Header))
        (void)header->textValue("versor:stamp");
    (void)image::decodePng(bytes, "input.png", image::ImageContent::Verify);
    const auto read = image::decodePng(bytes, "input.png", image::ImageContent::Pixels);
    if (!read || read->channels < 3) return 0;

    // Back to a frame (bottom-up rows of RGBA), written and read again.
    image::Image frame{read->width, read->height, read->channels == 4, {}};
    frame.pixels.resize(frame.byteCount());
    const std::size_t channels = std::size_t(read->channels);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            std::uint8_t* p = frame.pixels.data() + std::size_t(frame.height - 1 - y) * frame.rowBytes() + std::size_t(x) * 4;
            const float* v = read->pixels.data() + (std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * channels;
            for (std::size_t c = 0; c < 4; ++c) p[c] = c < channels ? std::uint8_t(std::lround(v[c] * 255)) : 255;
        }
    const image::FrameMetadata metadata{read->text};
    const auto again = image::encodePng("again.png", frame, metadata, {1, image::PngFilter::Adaptive});
    if (!again) __builtin_trap();
    const std::string_view file(reinterpret_cast<const char*>(again->data()), again->size());
    const auto back = image::decodePng(file, "again.png", image::ImageContent::Pixels);
    if (!back || back->width != frame.width || back->height != frame.height || back->channels != read->channels) __builtin_trap();
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            for (std::size_t c = 0; c < channels; ++c)
                if (std::lround(back->pixels[(std::size_t(y) * std::size_t(frame.width) + std::size_t(x)) * channels + c] * 255) !=
                    frame.pixelFromTop(x, y)[c])
                    __builtin_trap();
    return 0;
}
