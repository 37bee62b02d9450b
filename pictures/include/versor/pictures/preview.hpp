#pragma once
// Previews: one animated file of a render's frames (GIF, WebP, APNG, MP4,
// WebM), made alongside the frame files in the same run, as a frame sink
// (versor/render/frame_sink.hpp) that takes the frames in order.
//
// - .gif:  OpenImageIO's GIF writer (a palette per frame, dithered).
// - .webp: libwebp's WebPAnimEncoder (lossy, quality 90).
// - .apng, .mp4 (H.264, yuv420p), .webm (VP9, yuv420p): the `ffmpeg`
//   program (Debian package ffmpeg), fed raw frames through a socket.
//
// The preview is written to a temporary file beside it and renamed over
// its name only when every frame is in: it is whole or absent. Transparent
// frames are laid over white (a video has no alpha). Sizes are padded to
// even numbers for the yuv420p videos by repeating the last column and row:
// nothing of the frame is cropped.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "versor/render/frame_sink.hpp"

namespace versor::pictures {

enum class PreviewFormat { Gif, WebP, Apng, Mp4, WebM };

/// The extensions --preview takes, for messages: ".gif, .webp, .apng, .mp4 or .webm".
std::string previewExtensions();

/// The format `path`'s extension (any case) names; empty when none does.
std::optional<PreviewFormat> previewFormatOf(const std::string& path);

/// Why this machine cannot write `format`, naming what to install (the
/// Debian package), or nothing when it can. For ffmpeg's formats it looks
/// for the program (VERSOR_FFMPEG, else `ffmpeg` on PATH) and asks it for
/// the encoder; cheap enough to run before any frame is drawn.
std::optional<std::string> previewEncoderProblem(PreviewFormat format);

/// How the frame rate is kept: GIF delays are whole hundredths of a second,
/// so 30 fps is written as 3/100 s a frame and plays at 33.3 fps. A
/// sentence for the user, e.g. "30 fps, written as 3/100 s a frame (plays at 33.3 fps)".
std::string previewTiming(PreviewFormat format, double fps);

/// The GIF delay, in hundredths of a second, versor writes for `fps`: the
/// nearest whole number, at least 2 (browsers play 0 and 1 as 10).
int gifDelayHundredths(double fps);

/// The rate a preview of `frames` (in the order drawn) plays at, so that it
/// lasts as long as the motion it shows: frames every `step` apart (a
/// constant difference, `--frames 0-48:2`) play at sceneFps / step; frames
/// not evenly spaced (`0-10,40-50`), and a single frame, play at the scene's
/// rate, one preview frame for each frame drawn.
struct PreviewRate {
    double fps = 30;           ///< the preview's rate
    std::int64_t step = 1;     ///< the frames' spacing; 0 when not evenly spaced
    std::string description;   ///< why, e.g. "the scene's 24 fps over frames 2 apart"
};
PreviewRate previewRate(double sceneFps, const std::vector<std::int64_t>& frames);

struct PreviewRequest {
    std::string path;   ///< the preview file; its folder must exist
    PreviewFormat format = PreviewFormat::Gif;
    double fps = 30;
    int width = 0, height = 0;  ///< of every frame
    /// Set by SIGINT or SIGTERM: an encoder program is stopped at once, not waited for.
    const std::atomic<bool>* stop = nullptr;
};

/// A sink that writes the preview. Throws base::SystemFailure when the
/// encoder cannot be started (the temporary file cannot be made, ffmpeg
/// cannot run).
std::unique_ptr<render::FrameSink> makePreviewSink(const PreviewRequest& request);

}  // namespace versor::pictures
