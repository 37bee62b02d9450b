#include "versor/pictures/sheet_frames.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <string>

#include "versor/render/frame_labels.hpp"
#include "versor/render/frame_renderer.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/image/image_file.hpp"
#include "versor/scene/animation.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"

namespace versor::pictures {

namespace fs = std::filesystem;

namespace {
std::string lowercase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

bool isImageExtension(std::string extension) {
    extension = lowercase(std::move(extension));
    for (const char* e : {".png", ".tif", ".tiff", ".exr", ".jpg", ".jpeg", ".tga", ".webp"})
        if (extension == e) return true;
    return false;
}

std::optional<std::int64_t> lastNumber(const std::string& stem) {
    auto end = stem.find_last_of("0123456789");
    if (end == std::string::npos) return std::nullopt;
    auto begin = end;
    while (begin > 0 && std::isdigit(static_cast<unsigned char>(stem[begin - 1]))) --begin;
    std::int64_t value = 0;
    const auto r = std::from_chars(stem.data() + begin, stem.data() + end + 1, value);
    if (r.ec != std::errc()) return std::nullopt;  // beyond 64 bits: no frame number
    return value;
}
}  // namespace

base::Result<std::vector<FrameFile>> listFrameFiles(const fs::path& folder, const std::optional<std::vector<sequence::FrameRange>>& frames) {
    std::vector<FrameFile> files;
    std::error_code ec;
    fs::directory_iterator it(folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const fs::path& path = it->path();
        std::error_code statusError;
        if (fs::symlink_status(path, statusError).type() != fs::file_type::regular) continue;
        if (!isImageExtension(path.extension().string())) continue;
        FrameFile f{path, lastNumber(path.stem().string())};
        if (frames && (!f.frame || !sequence::rangesContain(*frames, *f.frame))) continue;
        files.push_back(std::move(f));
    }
    if (ec) return base::Error::system("cannot list the folder " + base::printable(folder.string(), 4096) + ": " + ec.message());
    // A sequence's frames share one format: the folder's most common image
    // extension is the frames', and other images beside them (a preview.webp
    // written into the folder, a poster) are not frames.
    std::map<std::string, std::size_t> perExtension;
    for (const FrameFile& f : files) ++perExtension[lowercase(f.path.extension().string())];
    std::size_t most = 0;
    for (const auto& [extension, count] : perExtension) most = std::max(most, count);
    std::erase_if(files, [&](const FrameFile& f) { return perExtension[lowercase(f.path.extension().string())] < most; });
    std::sort(files.begin(), files.end(), [](const FrameFile& a, const FrameFile& b) {
        const std::int64_t fa = a.frame.value_or(INT64_MAX), fb = b.frame.value_or(INT64_MAX);
        return fa != fb ? fa < fb : a.path.filename() < b.path.filename();
    });
    return files;
}

base::Result<SheetTile> readFrameFile(const FrameFile& file) {
    const auto image = image::readImageFile(file.path.string(), image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    if (!image) return image.error();
    if (image->channels < 1) return base::Error::badInput(base::printable(file.path.string(), 4096) + " has no channels");
    SheetTile tile;
    tile.frame = file.frame;
    tile.name = base::printable(file.path.filename().string(), 64);
    const std::string time = image->textValue("versor:time");
    double t = 0;
    if (!time.empty() && std::from_chars(time.data(), time.data() + time.size(), t).ec == std::errc() && std::isfinite(t))
        tile.time = t;
    image::Image& out = tile.image;
    out.width = image->width;
    out.height = image->height;
    out.alpha = image->alphaChannel >= 0;
    out.pixels.resize(out.byteCount());
    const int n = image->channels;
    // Grey files give their one channel to red, green and blue; alpha, premultiplied or not, is made straight.
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) {
            const float* p = image->pixels.data() + (std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * std::size_t(n);
            const float a = out.alpha ? p[image->alphaChannel] : 1.0f;
            std::uint8_t* q = out.pixels.data() + std::size_t(out.height - 1 - y) * out.rowBytes() + std::size_t(x) * out.stride();
            for (int c = 0; c < 3; ++c) {
                float v = p[n >= 3 ? c : 0];
                if (out.alpha && !image->straightAlpha) v = a > 0 ? v / a : 0.0f;
                q[c] = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
            }
            q[3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255));
        }
    return tile;
}

std::vector<SheetTile> renderFrames(const scene::Scene& scene, const std::vector<std::int64_t>& frames, render::Backend backend) {
    const auto context = render::createOffscreenContext(backend);
    render::FrameRenderer renderer(scene, {scene.output.width, scene.output.height, scene.output.samples}, *context);
    // Labelled as a render labels its frames, so the sheet shows what the files would.
    const base::Result<std::string> labelFont = render::prepareFrameLabels(scene);
    if (!labelFont) throw base::SystemFailure(labelFont.error().message);
    std::vector<SheetTile> tiles;
    std::vector<scene::ObjectState> states;
    for (const std::int64_t frame : frames) {
        const double t = scene.output.timeOfFrame(frame);
        scene::evaluateScene(scene, t, states);
        renderer.draw(states);
        SheetTile tile;
        tile.frame = frame;
        tile.time = t;
        renderer.read(tile.image);
        if (const base::Status labelled = render::labelFrame(tile.image, scene, frame, t, states, *labelFont); !labelled)
            throw base::SystemFailure("frame " + std::to_string(frame) + ": " + labelled.error().message);
        tiles.push_back(std::move(tile));
    }
    return tiles;
}

}  // namespace versor::pictures
