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

PreviewRate previewRate(double sceneFps, const std::vector<std::int64_t>& frames) {
    PreviewRate rate{sceneFps, 1, "the scene's rate"};
    if (frames.size() < 2) return rate;
    const std::int64_t first = frames[1] - frames[0];
    bool even = first != 0;
    for (std::size_t i = 2; even && i < frames.size(); ++i) even = frames[i] - frames[i - 1] == first;
    if (!even) {
        rate.step = 0;
        rate.description = "the scene's rate, one preview frame for each frame drawn: the frames are not evenly spaced";
        return rate;
    }
    // A difference of either sign: a list drawn backwards plays backwards at the same rate.
    rate.step = first < 0 ? -first : first;
    if (rate.step == 1) return rate;
    rate.fps = sceneFps / double(rate.step);
    char text[160];
    std::snprintf(text, sizeof text, "the scene's %g fps over frames %lld apart", sceneFps, static_cast<long long>(rate.step));
    rate.description = text;
    return rate;
}

}  // namespace versor::pictures
