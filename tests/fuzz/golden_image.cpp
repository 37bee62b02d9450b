// Fuzz target: a golden image, as `versor check` reads one from a pull
// request's golden folder: its header for the environment it records, then
// its pixels, compared with a frame of the same size whose pixels differ a
// little (so every input that decodes reaches the comparison). The input is
// the golden file's bytes under a .png name; the extension picks the reader.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "versor/regression/image_compare.hpp"
#include "versor/image/image_file.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    std::string error;
    if (const auto header = image::decodeImageFile(bytes, "golden.png", image::ImageContent::Header))
        (void)header->textValue("versor:gl_renderer");
    const auto golden = image::decodeImageFile(bytes, "golden.png", image::ImageContent::Pixels);
    if (!golden) return 0;

    image::ImageFile frame = *golden;
    for (std::size_t i = 0; i < frame.pixels.size(); i += 7) frame.pixels[i] += 1.0f / 255;
    const regression::Tolerances tolerances;
    const regression::Comparison c = regression::compareImages(*golden, frame, tolerances);
    (void)regression::describe(c, tolerances);
    return 0;
}
