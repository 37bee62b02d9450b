#include "versor/render/frame_files.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string_view>

#include "versor/render/content_hash.hpp"
#include "versor/render/image_file.hpp"
#include "library_text.hpp"
#include "versor/render/safe_files.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/scene/loader.hpp"

namespace versor::render {

namespace {
constexpr std::size_t kMaxFileNameBytes = 255;
}  // namespace

std::optional<FramePattern> FramePattern::parse(const std::string& pattern, std::string& error) {
    if (pattern.find('#') == std::string::npos) {
        error = "the pattern \"" + scene::printable(pattern) + "\" has no # for the frame number (e.g. frame_####.png)";
        return std::nullopt;
    }
    if (pattern.find('/') != std::string::npos) {
        error = "the pattern \"" + scene::printable(pattern) + "\" names a folder; give the folder with -o and a file name here";
        return std::nullopt;
    }
    if (scene::printable(pattern, pattern.size()) != pattern) {
        error = "the pattern \"" + scene::printable(pattern) + "\" holds a control character or bytes that are not UTF-8; "
                "frame names are written into the manifest, which is UTF-8 text";
        return std::nullopt;
    }
    const auto dot = pattern.rfind('.');
    if (dot == std::string::npos || dot + 1 == pattern.size() || pattern.find('#', dot) != std::string::npos) {
        error = "the pattern \"" + scene::printable(pattern) + "\" has no file extension to choose the image format (e.g. .png)";
        return std::nullopt;
    }
    FramePattern p;
    p.pattern_ = pattern;
    // Every name must fit in a directory entry (NAME_MAX, 255 bytes on
    // Linux file systems); the last frame a scene may have makes the longest.
    const std::size_t longest = p.fileName(scene::Limits::maxFrames - 1).size();
    if (longest > kMaxFileNameBytes) {
        error = "the pattern \"" + scene::printable(pattern) + "\" makes file names of up to " + std::to_string(longest) +
                " bytes; a file name may have at most " + std::to_string(kMaxFileNameBytes);
        return std::nullopt;
    }
    p.extension_ = pattern.substr(dot);
    std::transform(p.extension_.begin(), p.extension_.end(), p.extension_.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return p;
}

std::string FramePattern::fileName(std::int64_t frame) const {
    std::string out;
    for (std::size_t i = 0; i < pattern_.size();) {
        if (pattern_[i] != '#') {
            out += pattern_[i++];
            continue;
        }
        std::size_t run = 0;
        while (i + run < pattern_.size() && pattern_[i + run] == '#') ++run;
        std::string number = std::to_string(frame);
        if (number.size() < run) number.insert(0, run - number.size(), '0');
        out += number;
        i += run;
    }
    return out;
}

int pngFilterFlags(PngFilter filter) {
    switch (filter) {  // PNG_FILTER_NONE ... PNG_ALL_FILTERS in png.h
        case PngFilter::None: return 0x08;
        case PngFilter::Sub: return 0x10;
        case PngFilter::Up: return 0x20;
        case PngFilter::Average: return 0x40;
        case PngFilter::Paeth: return 0x80;
        case PngFilter::Adaptive: return 0xF8;
    }
    return 0x08;
}

namespace {
// How a format holds alpha. OpenImageIO hands its writers premultiplied colour
// unless the spec's "oiio:UnassociatedAlpha" says otherwise, and then PNG's,
// TGA's and JPEG-2000's writers divide by alpha themselves (PNG stores straight
// colour by definition), TIFF's records which kind it holds, and the others
// store what they are given. versor's frames hold straight colour
// (FrameRenderer::read divides it out), so they are handed over as such, except
// to OpenEXR, whose colour is premultiplied by definition (OpenEXR's
// "Technical Introduction", "Premultiplied vs. un-premultiplied colour").
bool holdsPremultipliedColour(const OIIO::ImageOutput& out) { return std::string(out.format_name()) == "openexr"; }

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

std::optional<std::string> writeImageFile(const std::string& path, const Image& image, const FrameMetadata& metadata,
                                          const EncodeOptions& options, WrittenFile* written) {
    const std::string shown = scene::printable(path, 4096);
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);  // outlives `out`, which writes into it
    auto out = OIIO::ImageOutput::create(path, &memory);  // the format follows the final name
    if (!out) return "no image writer for " + shown + " that encodes into memory: " + detail::libraryText(OIIO::geterror());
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
    spec.attribute("png:compressionLevel", options.pngCompression);
    spec.attribute("png:filter", pngFilterFlags(options.pngFilter));
    // Rows are bottom-up in memory: a negative row stride writes them
    // top-down; a pixel stride of 4 bytes skips alpha in opaque frames.
    const auto rowBytes = OIIO::stride_t(image.rowBytes());
    const std::uint8_t* topRow = pixels + std::size_t(image.height - 1) * image.rowBytes();
    const bool encoded = out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, topRow, Image::kStride, -rowBytes);
    const bool closed = out->close();
    if (!encoded || !closed) {
        const std::string error = detail::libraryText(out->geterror());
        return "cannot encode " + shown + ": " + (error.empty() ? "the encoder failed and gave no reason" : error);
    }
    out.reset();
    const std::string_view file(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (written) *written = {file.size(), hashBytes(file)};
    return replaceFile(path, file);
}

bool isCompleteFrame(const std::string& path, int width, int height, int channels) {
    // A symlink or anything not a regular file under a frame's name is not
    // a frame: it is drawn again, and the rename replaces it.
    std::string error;
    const auto image = readImageFile(path, FinalSymlink::Refuse, ImageContent::Verify, error);
    return image && image->width == width && image->height == height && image->channels == channels;
}

}  // namespace versor::render
