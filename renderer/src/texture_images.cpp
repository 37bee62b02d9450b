// Decoding glTF base colour images, from memory, through image::decodeImageFile:
// PNG by versor's own reader, JPEG and the rest by the image library (in the
// versor command, the OpenImageIO plugin, loaded then).
//
// The bytes are hostile: the format is chosen by their signature (never by
// a mime type or a file name the asset writes), the decoder checks a PNG's
// structure before decoding it, and the header's size is bounded here
// before anything is allocated for the pixels.
#include "texture_images.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>

#include "versor/image/image_file.hpp"
#include "versor/base/limits.hpp"

namespace versor::render {

namespace {

// The name the decoder sees: its extension picks the reader.
const char* decoderNameOf(const std::vector<unsigned char>& b) {
    if (b.size() >= 8 && std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "texture.png";
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "texture.jpg";
    return nullptr;
}

// What the decoder said, without its "cannot read texture.png: " prefix,
// which names the decoder's made-up file rather than the asset's image.
std::string reasonOf(const base::Error& failure, const std::string& name) {
    const std::string prefix = "cannot read " + name + ": ";
    const std::string& said = failure.message;
    return said.rfind(prefix, 0) == 0 ? said.substr(prefix.size()) : said;
}

}  // namespace

base::Result<TexturePixels> decodeTextureImage(const scene::TextureImage& image) {
    // Every failure is the asset's, whatever kind the decoder gave it: bytes
    // the decoder cannot read are bad input.
    const auto fail = [&](const std::string& why) { return base::Error::badInput(image.file + ": " + image.path + ": " + why); };
    const char* name = decoderNameOf(image.bytes);
    if (!name) return fail("not a PNG or JPEG image, the formats versor decodes for textures");
    const std::string_view bytes(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size());

    // The header first: a texture is bounded by its own limit, smaller per
    // side than the frames the generic decoder allows.
    const auto header = image::decodeImageFile(bytes, name, image::ImageContent::Header);
    if (!header) return fail(reasonOf(header.error(), name));
    constexpr int kMaxSide = base::Limits::maxTextureSide;
    if (header->width > kMaxSide || header->height > kMaxSide)
        return fail("it claims " + std::to_string(header->width) + "x" + std::to_string(header->height) +
                    " pixels; versor decodes textures of at most " + std::to_string(kMaxSide) + " pixels a side");
    const auto decoded = image::decodeImageFile(bytes, name, image::ImageContent::Pixels);
    if (!decoded) return fail(reasonOf(decoded.error(), name));

    TexturePixels out;
    out.width = decoded->width;
    out.height = decoded->height;
    const std::size_t pixels = std::size_t(out.width) * std::size_t(out.height);
    const std::size_t channels = std::size_t(decoded->channels);
    out.rgba.resize(pixels * 4);
    // Back to 8 bits: an 8-bit value v decodes to v/255 and returns exactly.
    const auto byte = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (std::size_t i = 0; i < pixels; ++i) {
        const float* s = decoded->pixels.data() + i * channels;
        std::uint8_t* d = out.rgba.data() + i * 4;
        switch (channels) {
            case 1: d[0] = d[1] = d[2] = byte(s[0]), d[3] = 255; break;              // grey
            case 2: d[0] = d[1] = d[2] = byte(s[0]), d[3] = byte(s[1]); break;       // grey, alpha
            case 3: d[0] = byte(s[0]), d[1] = byte(s[1]), d[2] = byte(s[2]), d[3] = 255; break;
            default: for (int c = 0; c < 4; ++c) d[c] = byte(s[c]); break;
        }
    }
    return out;
}

}  // namespace versor::render
