// Encoding frames into memory with OpenImageIO, and which formats can be
// written at all. render::writeImageFile writes the bytes (safe_files.hpp).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image_functions.hpp"
#include "library_text.hpp"
#include "versor/scene/file_access.hpp"

namespace versor::imaging::detail {

namespace {
using render::Image;

// How a format holds alpha. OpenImageIO hands its writers premultiplied colour
// unless the spec's "oiio:UnassociatedAlpha" says otherwise, and then PNG's,
// TGA's and JPEG-2000's writers divide by alpha themselves (PNG stores straight
// colour by definition), TIFF's records which kind it holds, and the others
// store what they are given. versor's frames hold straight colour
// (FrameRenderer::read divides it out), so they are handed over as such, except
// to OpenEXR, whose colour is premultiplied by definition (OpenEXR's
// "Technical Introduction", "Premultiplied vs. un-premultiplied colour").
bool holdsPremultipliedColour(const OIIO::ImageOutput& out) { return std::string(out.format_name()) == "openexr"; }

// TIFF's, JPEG's and TGA's writers store only the attributes their formats
// name (PNG's and OpenEXR's store any), but each keeps an ImageDescription
// (TIFF tag 270, a JPEG COM marker, TGA's comment lines: 4 of 80 bytes, read
// back with a newline between them). So there the frame number and the stamp
// go into it as "versor:frame=N;versor:stamp=...", which
// render::ImageFile::textValue reads back. WebP's writer keeps no text at all;
// verify and --resume judge its frames by the manifest's content hashes.
std::optional<std::string> versorDescription(const OIIO::ImageOutput& out, const render::FrameMetadata& metadata) {
    const std::string format = out.format_name();
    if (format != "tiff" && format != "jpeg" && format != "targa") return std::nullopt;
    std::string text;
    for (const auto& [key, value] : metadata.text)
        if (key == "versor:frame" || key == "versor:stamp") text += (text.empty() ? "" : ";") + key + "=" + value;
    if (text.empty()) return std::nullopt;
    return text;
}

// Straight colour multiplied by alpha again, rounded: the exact inverse of
// FrameRenderer's division, so an EXR gets the colour the GL drew.
std::vector<std::uint8_t> premultiplied(const Image& image) {
    std::vector<std::uint8_t> out(image.pixels);
    for (std::size_t i = 0; i < out.size(); i += Image::kStride) {
        const unsigned a = out[i + 3];
        for (std::size_t c = 0; c < 3; ++c) out[i + c] = std::uint8_t((out[i + c] * a + 127) / 255);
    }
    return out;
}
}  // namespace

std::optional<std::string> writerProblem(const std::string& extension, bool alpha) {
    const std::string files = "\"" + scene::printable(extension) + "\" files";
    const auto out = OIIO::ImageOutput::create("probe" + extension);
    if (!out) {
        OIIO::geterror();  // "could not find a format writer": said better below
        return "no image writer for " + files;
    }
    if (!out->supports("ioproxy"))
        return "OpenImageIO's writer for " + files + " cannot encode into memory, which versor needs to check every write";
    if (alpha && !out->supports("alpha"))
        return files + " cannot hold alpha, which the scene's transparent background needs (PNG can)";
    return std::nullopt;
}

std::optional<std::string> encode(const std::string& path, const Image& image, const render::FrameMetadata& metadata,
                                  const render::EncodeOptions& options, std::vector<unsigned char>& bytes) {
    const std::string shown = scene::printable(path, 4096);
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives `out`, which writes into it
    auto out = OIIO::ImageOutput::create(path, &memory);  // the format follows the final name
    if (!out) return "no image writer for " + shown + " that encodes into memory: " + render::detail::libraryText(OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, image.fileChannels(), OIIO::TypeDesc::UINT8);
    std::vector<std::uint8_t> multiplied;
    const std::uint8_t* pixels = image.pixels.data();
    if (image.alpha) {
        spec.alpha_channel = 3;
        if (holdsPremultipliedColour(*out)) {
            multiplied = premultiplied(image);
            pixels = multiplied.data();
        } else {
            spec.attribute("oiio:UnassociatedAlpha", 1);
        }
    }
    for (const auto& [key, value] : metadata.text) spec.attribute(key, value);
    if (const auto described = versorDescription(*out, metadata)) spec.attribute("ImageDescription", *described);
    spec.attribute("png:compressionLevel", options.pngCompression);
    spec.attribute("png:filter", render::pngFilterFlags(options.pngFilter));
    // Rows are bottom-up in memory: a negative row stride writes them
    // top-down; a pixel stride of 4 bytes skips alpha in opaque frames.
    const auto rowBytes = OIIO::stride_t(image.rowBytes());
    const std::uint8_t* topRow = pixels + std::size_t(image.height - 1) * image.rowBytes();
    const bool encoded = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, topRow, Image::kStride, -rowBytes);
    const bool closed = out->close();
    if (!encoded || !closed) {
        const std::string error = render::detail::libraryText(out->geterror());
        return "cannot encode " + shown + ": " + (error.empty() ? "the encoder failed and gave no reason" : error);
    }
    return std::nullopt;
}

}  // namespace versor::imaging::detail
