// Which preview formats exist, whether this machine can write them, and how
// each keeps the frame rate.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ffmpeg_program.hpp"
#include "versor/pictures/preview.hpp"

namespace versor::pictures {

std::string previewExtensions() { return ".gif, .webp, .apng, .mp4 or .webm"; }

std::optional<PreviewFormat> previewFormatOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gif") return PreviewFormat::Gif;
    if (ext == ".webp") return PreviewFormat::WebP;
    if (ext == ".apng") return PreviewFormat::Apng;
    if (ext == ".mp4") return PreviewFormat::Mp4;
    if (ext == ".webm") return PreviewFormat::WebM;
    return std::nullopt;
}

std::optional<std::string> previewEncoderProblem(PreviewFormat format) {
    // GIF and WebP are written by libraries versor links (OpenImageIO, libwebp).
    if (format == PreviewFormat::Gif || format == PreviewFormat::WebP) return std::nullopt;
    return detail::ffmpegEncoderProblem(detail::ffmpegEncoderFor(format));
}

int gifDelayHundredths(double fps) {
    const double delay = std::round(100.0 / fps);
    return int(std::clamp(delay, 2.0, 65535.0));
}

std::string previewTiming(PreviewFormat format, double fps) {
    char text[160];
    if (format == PreviewFormat::Gif) {
        const int delay = gifDelayHundredths(fps);
        std::snprintf(text, sizeof text, "%g fps, written as %d/100 s a frame (plays at %.4g fps)", fps, delay, 100.0 / delay);
    } else if (format == PreviewFormat::WebP) {
        // WebP timestamps are whole milliseconds; versor places frame k at round(1000 k / fps).
        std::snprintf(text, sizeof text, "%g fps, frame times in whole milliseconds", fps);
    } else {
        std::snprintf(text, sizeof text, "%g fps", fps);
    }
    return text;
}

}  // namespace versor::pictures
