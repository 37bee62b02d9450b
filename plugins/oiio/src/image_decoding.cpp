// Decoding image files from memory with OpenImageIO, its readers' own
// printing kept off the terminal (image::decodeImageFile calls this).
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "image_functions.hpp"
#include "library_text.hpp"
#include "stderr_capture.hpp"
#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"
#include "versor/image/png_codec.hpp"

namespace versor::oiio::detail {

namespace {
namespace fs = std::filesystem;
using image::ImageContent;
using image::ImageFile;

constexpr std::size_t kShownPathBytes = image::kShownImagePathBytes;

// The first line of what a decoder printed, without its library's prefix.
std::string firstLine(std::string printed) {
    const auto end = printed.find('\n');
    if (end != std::string::npos) printed.resize(end);
    for (const char* prefix : {"libpng error: ", "libpng warning: "})
        if (printed.rfind(prefix, 0) == 0) printed.erase(0, std::string_view(prefix).size());
    return printed;
}

// A float file's linear light as the sRGB values an 8-bit file of the same
// frame holds (IEC 61966-2-1), so every reader of frames (sheets, diffs,
// goldens) sees one kind of value whatever the format. Premultiplied colour
// is divided by alpha before the transfer function and multiplied again.
void toDisplayValues(image::ImageFile& image) {
    const auto encode = [](double v) {
        v = std::clamp(v, 0.0, 1.0);
        return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055;
    };
    const std::size_t channels = std::size_t(image.channels);
    const bool premultiplied = image.alphaChannel >= 0 && !image.straightAlpha;
    for (std::size_t i = 0; i + channels <= image.pixels.size(); i += channels) {
        const double alpha = image.alphaChannel >= 0 ? image.pixels[i + std::size_t(image.alphaChannel)] : 1.0;
        for (std::size_t c = 0; c < channels; ++c) {
            if (int(c) == image.alphaChannel) continue;
            float& v = image.pixels[i + c];
            if (!premultiplied) v = float(encode(v));
            else v = alpha > 0 ? float(encode(v / alpha) * alpha) : 0.0f;
        }
    }
}

}  // namespace

base::Result<image::ImageFile> decode(std::string_view bytes, const std::string& path, image::ImageContent content) {
    const std::string shown = base::printable(path, kShownPathBytes);
    const base::Result<std::string> named = image::readerExtension(path);
    if (!named) return named.error();
    const std::string& extension = *named;

    if (extension == "png")
        if (const auto problem = image::pngStructureProblem(bytes))
            return base::Error::badInput("cannot read " + shown + ": " + *problem);
    detail::StderrCapture printed;
    OIIO::Filesystem::IOMemReader memory(bytes.data(), bytes.size());  // outlives `in`, which reads from it
    const auto in = OIIO::ImageInput::create(extension);
    if (!in) {
        OIIO::geterror();
        return base::Error::badInput("cannot read " + shown + ": no image reader for \"." + base::printable(extension) +
                                     "\" files");
    }
    if (!in->supports("ioproxy") || !in->set_ioproxy(&memory))
        return base::Error::system("cannot read " + shown + ": OpenImageIO's reader for \"." +
                                   base::printable(extension) + "\" files cannot decode from memory");
    // A file the reader refuses: the file's fault (damaged, cut short, another format).
    const auto failed = [&](const char* otherwise) {
        std::string reason = detail::libraryText(in->geterror());
        if (reason.empty()) reason = detail::libraryText(firstLine(printed.finish()));
        if (reason.empty()) reason = otherwise;
        return base::Error::badInput("cannot read " + shown + ": " + reason);
    };
    OIIO::ImageSpec config, spec;
    config.attribute("oiio:UnassociatedAlpha", 1);  // colour as stored, never multiplied by alpha on the way in
    if (!in->open(path, spec, config)) return failed("not a readable image");
    // The header's word is not taken for what to allocate: a few bytes can
    // claim any size. Images as large as versor's largest frame are read.
    constexpr int kMaxChannels = 4;
    if (spec.width < 1 || spec.height < 1 || spec.nchannels < 1 || spec.nchannels > kMaxChannels ||
        std::int64_t(spec.width) * spec.height > base::Limits::maxPixels)
        return base::Error::badInput("cannot read " + shown + ": it claims " + std::to_string(spec.width) + "x" +
                                     std::to_string(spec.height) + " pixels of " + std::to_string(spec.nchannels) +
                                     " channels; versor reads at most " + std::to_string(base::Limits::maxPixels) +
                                     " pixels of 1 to 4 channels");

    image::ImageFile image;
    image.width = spec.width;
    image.height = spec.height;
    image.channels = spec.nchannels;
    image.alphaChannel = spec.alpha_channel;
    image.straightAlpha = spec.alpha_channel >= 0 && spec.get_int_attribute("oiio:UnassociatedAlpha") == 1;
    for (const OIIO::ParamValue& p : spec.extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING) image.text.emplace_back(p.name().string(), p.get_string());
    const std::size_t values = std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels);
    if (content == image::ImageContent::Pixels) {
        image.pixels.resize(values);
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data()))
            return failed("its pixels cannot be decoded");
        const std::string format = in->format_name();
        if ((format == "openexr" || format == "hdr") && spec.get_string_attribute("oiio:ColorSpace", "Linear") == "Linear")
            toDisplayValues(image);
    } else if (content == image::ImageContent::Verify) {
        std::vector<unsigned char> scratch(values);
        if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, scratch.data()))
            return failed("its pixels cannot be decoded");
    }
    in->close();
    return image;
}

}  // namespace versor::oiio::detail
