// Decoding glTF base colour images with OpenImageIO, from memory. Every
// OpenImageIO call for textures is in this file.
//
// The bytes are hostile: the format is chosen by their signature (never by
// a mime type or a file name the asset writes), PNGs pass versor's own
// structure check first (png_structure.hpp), the header's size is bounded
// before anything is allocated for the pixels, and whatever the decoders
// print goes to a capture, not the terminal.
#include "texture_images.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <string>
#include <string_view>

#include "library_text.hpp"
#include "png_structure.hpp"
#include "stderr_capture.hpp"
#include "versor/render/render_error.hpp"
#include "versor/scene/loader.hpp"

namespace versor::render {

namespace {

const char* formatOf(const std::vector<unsigned char>& b) {
    if (b.size() >= 8 && std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "png";
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "jpg";
    return nullptr;
}

}  // namespace

TexturePixels decodeTextureImage(const scene::TextureImage& image) {
    const auto fail = [&](const std::string& why) -> TexturePixels {
        throw UnsupportedRequest(image.file + ": " + image.path + ": " + why);
    };
    const char* format = formatOf(image.bytes);
    if (!format) return fail("not a PNG or JPEG image, the formats versor decodes for textures");
    const std::string_view bytes(reinterpret_cast<const char*>(image.bytes.data()), image.bytes.size());
    if (std::string_view(format) == "png")
        if (const auto problem = detail::pngStructureProblem(bytes)) return fail("the PNG cannot be decoded: " + *problem);

    detail::StderrCapture printed;
    OIIO::Filesystem::IOMemReader memory(const_cast<char*>(bytes.data()), bytes.size());  // outlives `in`
    const auto in = OIIO::ImageInput::create(format);
    if (!in || !in->supports("ioproxy") || !in->set_ioproxy(&memory)) {
        OIIO::geterror();
        return fail(std::string("OpenImageIO has no reader that decodes ") + format + " from memory");
    }
    const auto failed = [&](const char* otherwise) {
        std::string reason = detail::libraryText(in->geterror());
        if (reason.empty()) reason = detail::libraryText(printed.finish());
        return fail(reason.empty() ? otherwise : reason);
    };
    OIIO::ImageSpec config, spec;
    config.attribute("oiio:UnassociatedAlpha", 1);  // colour as stored, never multiplied by alpha
    if (!in->open(std::string("texture.") + format, spec, config)) return failed("not a readable image");
    constexpr int kMaxSide = scene::Limits::maxTextureSide;
    if (spec.width < 1 || spec.height < 1 || spec.width > kMaxSide || spec.height > kMaxSide || spec.nchannels < 1 ||
        spec.nchannels > 4)
        return fail("it claims " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + " pixels of " +
                    std::to_string(spec.nchannels) + " channels; versor decodes textures of at most " + std::to_string(kMaxSide) +
                    " pixels a side and 1 to 4 channels");
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    const std::size_t channels = std::size_t(spec.nchannels);
    std::vector<std::uint8_t> stored(pixels * channels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, stored.data())) return failed("its pixels cannot be decoded");
    in->close();

    TexturePixels out;
    out.width = spec.width;
    out.height = spec.height;
    out.rgba.resize(pixels * 4);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* s = stored.data() + i * channels;
        std::uint8_t* d = out.rgba.data() + i * 4;
        switch (channels) {
            case 1: d[0] = d[1] = d[2] = s[0], d[3] = 255; break;          // grey
            case 2: d[0] = d[1] = d[2] = s[0], d[3] = s[1]; break;         // grey, alpha
            case 3: d[0] = s[0], d[1] = s[1], d[2] = s[2], d[3] = 255; break;
            default: std::memcpy(d, s, 4); break;
        }
    }
    return out;
}

}  // namespace versor::render
