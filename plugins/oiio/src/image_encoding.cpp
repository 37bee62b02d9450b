// Encoding frames into memory with OpenImageIO, and which formats can be
// written at all. image::writeImageFile writes the bytes (safe_files.hpp).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <array>
#include <cmath>

#include "image_functions.hpp"
#include "library_text.hpp"
#include "versor/base/file_access.hpp"

namespace versor::oiio::detail {

namespace {
using image::Image;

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
// image::ImageFile::textValue reads back. WebP's writer keeps no text at all;
// verify and --resume judge its frames by the manifest's content hashes.
std::optional<std::string> versorDescription(const OIIO::ImageOutput& out, const image::FrameMetadata& metadata) {
    const std::string format = out.format_name();
    if (format != "tiff" && format != "jpeg" && format != "targa") return std::nullopt;
    std::string text;
    for (const auto& [key, value] : metadata.text)
        if (key == "versor:frame" || key == "versor:stamp") text += (text.empty() ? "" : ";") + key + "=" + value;
    if (text.empty()) return std::nullopt;
    return text;
}

// Float formats (OpenEXR, Radiance HDR) hold linear light by definition;
// integer formats hold sRGB-encoded values, as the frame has them.
bool holdsLinearLight(const OIIO::ImageOutput& out) {
    const std::string format = out.format_name();
    return format == "openexr" || format == "hdr";
}

// The frame in linear light, top row first, as 32-bit floats: each 8-bit
// sRGB code decoded by the sRGB transfer function (IEC 61966-2-1), so a
// float file holds exactly the light its PNG shows (the frame's 256 levels
// a channel, each decoded in double precision and rounded once to float).
// Premultiplied by alpha when the format is (OpenEXR).
std::vector<float> linearLight(const Image& image, bool premultiply) {
    std::array<float, 256> decode{};
    for (int code = 0; code < 256; ++code) {
        const double c = code / 255.0;
        decode[std::size_t(code)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    const std::size_t channels = std::size_t(image.fileChannels());
    std::vector<float> out(std::size_t(image.width) * std::size_t(image.height) * channels);
    float* o = out.data();
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixelFromTop(x, y);
            const double alpha = image.alpha ? p[3] / 255.0 : 1.0;
            for (std::size_t c = 0; c < 3; ++c) *o++ = premultiply ? float(double(decode[p[c]]) * alpha) : decode[p[c]];
            if (image.alpha) *o++ = float(alpha);
        }
    return out;
}
}  // namespace

base::Status canWrite(const std::string& extension, bool alpha) {
    const std::string files = "\"" + base::printable(extension) + "\" files";
    const auto out = OIIO::ImageOutput::create("probe" + extension);
    if (!out) {
        OIIO::geterror();  // "could not find a format writer": said better below
        return base::Error::badInput("no image writer for " + files);
    }
    if (!out->supports("ioproxy"))
        return base::Error::badInput("OpenImageIO's writer for " + files + " cannot encode into memory, which versor needs to check every write");
    if (alpha && !out->supports("alpha"))
        return base::Error::badInput(files + " cannot hold alpha, which the scene's transparent background needs (PNG can)");
    // GIF's writer says it supports alpha, but a GIF pixel is opaque or
    // clear (one transparent palette entry) and OpenImageIO writes the frame
    // opaque, so a transparent background would come out black.
    if (alpha && std::string(out->format_name()) == "gif")
        return base::Error::badInput(files + " cannot hold alpha (a GIF pixel is opaque or clear, and the writer makes every one opaque), which "
                       "the scene's transparent background needs (PNG can)");
    return {};
}

base::Result<std::vector<unsigned char>> encode(const std::string& path, const Image& image,
                                                const image::FrameMetadata& metadata, const image::EncodeOptions& options) {
    const std::string shown = base::printable(path, 4096);
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives `out`, which writes into it
    auto out = OIIO::ImageOutput::create(path, &memory);  // the format follows the final name
    if (!out)
        return base::Error::system("no image writer for " + shown + " that encodes into memory: " +
                                   detail::libraryText(OIIO::geterror()));
    const bool linear = holdsLinearLight(*out);
    OIIO::ImageSpec spec(image.width, image.height, image.fileChannels(), linear ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    const bool premultiply = image.alpha && holdsPremultipliedColour(*out);
    if (image.alpha) {
        spec.alpha_channel = 3;
        if (!premultiply) spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    for (const auto& [key, value] : metadata.text) spec.attribute(key, value);
    if (const auto described = versorDescription(*out, metadata)) spec.attribute("ImageDescription", *described);
    // What the values are, in the file's own terms where its writer keeps
    // it: linear light in float files; sRGB in PNG (its sRGB chunk) and JPEG.
    // (OpenImageIO 2.4's TIFF writer breaks the file when given it; TIFF,
    // TGA and WebP readers take their 8 bits as sRGB anyway.)
    const std::string format = out->format_name();
    if (linear) spec.attribute("oiio:ColorSpace", "Linear");
    else if (format == "png" || format == "jpeg") spec.attribute("oiio:ColorSpace", "sRGB");
    // The same frame gives the same bytes on every run: no writer's clock
    // (TIFF's and OpenEXR's writers stamp the time unless DateTime is set).
    spec.attribute("DateTime", "");
    spec.attribute("png:compressionLevel", options.pngCompression);
    spec.attribute("png:filter", image::pngFilterFlags(options.pngFilter));
    bool encoded = out->open(path, spec);
    if (encoded && linear) {
        const std::vector<float> light = linearLight(image, premultiply);
        encoded = out->write_image(OIIO::TypeDesc::FLOAT, light.data());
    } else if (encoded) {
        // Rows are bottom-up in memory: a negative row stride writes them
        // top-down; a pixel stride of 4 bytes skips alpha in opaque RGBA frames.
        const auto rowBytes = OIIO::stride_t(image.rowBytes());
        const std::uint8_t* topRow = image.pixels.data() + std::size_t(image.height - 1) * image.rowBytes();
        encoded = out->write_image(OIIO::TypeDesc::UINT8, topRow, OIIO::stride_t(image.stride()), -rowBytes);
    }
    const bool closed = out->close();
    if (!encoded || !closed) {
        const std::string error = detail::libraryText(out->geterror());
        return base::Error::system("cannot encode " + shown + ": " +
                                   (error.empty() ? "the encoder failed and gave no reason" : error));
    }
    out.reset();  // the writer is done with `memory` before its bytes are handed on
    return bytes;
}

}  // namespace versor::oiio::detail
