// The preview sinks: GIF through the image library (OpenImageIO), WebP through libwebp's
// animation encoder, APNG/MP4/WebM through the ffmpeg program. Each writes a
// temporary file beside the preview and renames it into place only when
// every frame is in (base::publishTemporaryFile).
#include <fcntl.h>
#include <unistd.h>
#include <webp/encode.h>
#include <webp/mux.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <utility>

#include "ffmpeg_program.hpp"
#include "preview_pixels.hpp"
#include "versor/image/image_library.hpp"
#include "versor/pictures/preview.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/safe_files.hpp"

namespace versor::pictures {

namespace {
namespace fs = std::filesystem;

std::string fpsText(double fps) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", fps);
    return text;
}

base::TemporaryFile temporaryBeside(const std::string& path) {
    auto file = base::createTemporaryFile(path);
    if (!file) throw base::SystemFailure("--preview: " + file.error().message);
    return *file;
}

// A GIF through the image library (OpenImageIO's GIF writer): each frame a
// subimage appended to the file, shown for gifDelayHundredths(fps) / 100 s.
class GifPreview final : public render::FrameSink {
public:
    explicit GifPreview(const PreviewRequest& r) : request_(r), temporary_(temporaryBeside(r.path)) {
        ::close(temporary_.fd);  // the GIF writer opens the file by its name
        temporary_.fd = -1;
        auto gif = image::imageLibrary().openGif(temporary_.path.string(), r.width, r.height, gifDelayHundredths(r.fps));
        if (!gif) {
            discard();
            throw base::SystemFailure("--preview: " + gif.error().message);
        }
        gif_ = *gif;
    }
    ~GifPreview() override { discard(); }
    bool needsOrder() const override { return true; }
    bool wantsEarlierFrames() const override { return true; }

    std::optional<std::string> consume(const render::SinkFrame& frame) override {
        detail::previewPixels(frame.image, 3, request_.width, request_.height, pixels_);
        return base::failureMessage(image::imageLibrary().appendGifFrame(gif_, pixels_.data()));
    }

    std::optional<std::string> finish(bool complete) override {
        if (!complete || !gif_) {
            discard();
            return std::nullopt;
        }
        auto problem = base::failureMessage(image::imageLibrary().closeGif(std::exchange(gif_, nullptr)));
        if (problem) {
            discard();
            return problem;
        }
        problem = base::failureMessage(base::publishTemporaryFile(temporary_.path, request_.path));
        temporary_.path.clear();
        return problem;
    }

private:
    void discard() {
        if (gif_) (void)image::imageLibrary().closeGif(std::exchange(gif_, nullptr));
        if (!temporary_.path.empty()) ::unlink(temporary_.path.c_str());
        temporary_.path.clear();
    }
    PreviewRequest request_;
    base::TemporaryFile temporary_;
    image::GifWriter* gif_ = nullptr;
    std::vector<std::uint8_t> pixels_;
};

// libwebp's WebPAnimEncoder: frames are encoded as they come (only the
// compressed frames stay in memory), the file assembled at the end.
class WebpPreview final : public render::FrameSink {
public:
    explicit WebpPreview(const PreviewRequest& r) : request_(r) {
        WebPAnimEncoderOptions options;
        if (!WebPAnimEncoderOptionsInit(&options)) throw base::SystemFailure("--preview: libwebp's animation encoder does not match its header");
        options.anim_params.loop_count = 0;
        encoder_ = WebPAnimEncoderNew(r.width, r.height, &options);
        if (!encoder_) throw base::SystemFailure("--preview: libwebp cannot start an animation of this size");
        if (!WebPConfigInit(&config_)) throw base::SystemFailure("--preview: libwebp's encoder does not match its header");
        config_.quality = 90;
        config_.method = 2;  // a quick search: a preview is for looking at, not archiving
    }
    ~WebpPreview() override {
        if (encoder_) WebPAnimEncoderDelete(encoder_);
    }
    bool needsOrder() const override { return true; }
    bool wantsEarlierFrames() const override { return true; }

    std::optional<std::string> consume(const render::SinkFrame& frame) override {
        detail::previewPixels(frame.image, 4, request_.width, request_.height, pixels_);
        WebPPicture picture;
        if (!WebPPictureInit(&picture)) return std::string("libwebp's picture does not match its header");
        picture.use_argb = 1;
        picture.width = request_.width;
        picture.height = request_.height;
        const bool imported = WebPPictureImportRGBA(&picture, pixels_.data(), request_.width * 4);
        const bool added = imported && WebPAnimEncoderAdd(encoder_, &picture, timestampOf(frames_), &config_);
        WebPPictureFree(&picture);
        if (!added) return "libwebp cannot encode the frame: " + std::string(WebPAnimEncoderGetError(encoder_));
        ++frames_;
        return std::nullopt;
    }

    std::optional<std::string> finish(bool complete) override {
        if (!complete) return std::nullopt;
        WebPData data;
        WebPDataInit(&data);
        // A last null frame gives the last real frame its duration.
        if (!WebPAnimEncoderAdd(encoder_, nullptr, timestampOf(frames_), nullptr) ||
            !WebPAnimEncoderAssemble(encoder_, &data)) {
            WebPDataClear(&data);
            return "libwebp cannot assemble the animation: " + std::string(WebPAnimEncoderGetError(encoder_));
        }
        auto problem = base::failureMessage(base::replaceFile(request_.path, {reinterpret_cast<const char*>(data.bytes), data.size}));
        WebPDataClear(&data);
        return problem;
    }

private:
    // Frame k starts at round(1000 k / fps) ms, so rounding never accumulates.
    int timestampOf(std::int64_t k) const { return int(std::llround(1000.0 * double(k) / request_.fps)); }
    PreviewRequest request_;
    WebPAnimEncoder* encoder_ = nullptr;
    WebPConfig config_{};
    std::vector<std::uint8_t> pixels_;
    std::int64_t frames_ = 0;
};

// The ffmpeg program, fed raw RGB frames, top row first, through a socket;
// it writes the file through fd 3, the temporary file versor made.
class FfmpegPreview final : public render::FrameSink {
public:
    explicit FfmpegPreview(const PreviewRequest& r) : request_(r), temporary_(temporaryBeside(r.path)) {
        const bool yuv420 = r.format == PreviewFormat::Mp4 || r.format == PreviewFormat::WebM;
        // yuv420p keeps one colour sample per 2x2 pixels: even sides, padded, never cropped.
        width_ = yuv420 ? r.width + (r.width & 1) : r.width;
        height_ = yuv420 ? r.height + (r.height & 1) : r.height;
        std::vector<std::string> args{"-hide_banner", "-loglevel", "error", "-nostats", "-y",
                                      "-f", "rawvideo", "-pix_fmt", "rgb24",
                                      "-video_size", std::to_string(width_) + "x" + std::to_string(height_),
                                      "-framerate", fpsText(r.fps), "-i", "pipe:0", "-an"};
        // The videos are YUV: converted with BT.709's matrix to limited
        // ("tv") range, and tagged so (matrix, primaries, transfer, range),
        // so players decode them as encoded instead of guessing. Untagged,
        // ffmpeg would convert with BT.601's matrix, which most players then
        // read as BT.709 for anything HD: reds and greens drift.
        const std::vector<std::string> bt709{"-vf", "scale=out_color_matrix=bt709:out_range=tv",
                                             "-colorspace", "bt709", "-color_primaries", "bt709",
                                             "-color_trc", "bt709", "-color_range", "tv"};
        switch (r.format) {
            case PreviewFormat::Mp4:
                args.insert(args.end(), bt709.begin(), bt709.end());
                args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast", "-crf", "18",
                                         "-movflags", "+faststart", "-f", "mp4"});
                break;
            case PreviewFormat::WebM:
                args.insert(args.end(), bt709.begin(), bt709.end());
                args.insert(args.end(), {"-c:v", "libvpx-vp9", "-pix_fmt", "yuv420p", "-b:v", "0", "-crf", "30",
                                         "-deadline", "realtime", "-cpu-used", "8", "-row-mt", "1", "-f", "webm"});
                break;
            default:
                args.insert(args.end(), {"-c:v", "apng", "-pix_fmt", "rgb24", "-plays", "0", "-f", "apng"});
                break;
        }
        args.push_back("/dev/fd/3");
        const auto program = detail::findFfmpeg();
        const base::Result<detail::FfmpegProcess> process =
            program ? detail::startFfmpeg(*program, args, temporary_.fd)
                    : base::Error::system("the ffmpeg program is not on PATH: install the Debian package ffmpeg");
        ::close(temporary_.fd);
        temporary_.fd = -1;
        if (!process) {
            ::unlink(temporary_.path.c_str());
            throw base::SystemFailure("--preview: " + process.error().message);
        }
        process_ = *process;
    }
    ~FfmpegPreview() override { discard(); }
    bool needsOrder() const override { return true; }
    bool wantsEarlierFrames() const override { return true; }

    std::optional<std::string> consume(const render::SinkFrame& frame) override {
        detail::previewPixels(frame.image, 3, width_, height_, pixels_);
        switch (detail::sendAll(process_.input, pixels_.data(), pixels_.size(), watch_)) {
            case detail::SendResult::Sent: return std::nullopt;
            case detail::SendResult::Stopped: discard(); return std::string("interrupted");
            case detail::SendResult::Stalled:
                discard();
                return "ffmpeg took no frame data for " + std::to_string(int(std::ceil(watch_.stallSeconds))) +
                       " s and was stopped (VERSOR_ENCODER_TIMEOUT sets the bound)";
            case detail::SendResult::Closed: break;
        }
        const auto problem = detail::finishFfmpeg(process_, watch_);
        discard();
        return "ffmpeg stopped taking frames" + (problem ? ": " + *problem : std::string());
    }

    std::optional<std::string> finish(bool complete) override {
        if (!complete || process_.pid < 0) {
            discard();
            return std::nullopt;
        }
        if (auto problem = detail::finishFfmpeg(process_, watch_)) {
            discard();
            return "cannot write " + request_.path + ": " + *problem;
        }
        // An encoder that exits 0 having written nothing (or not its format)
        // leaves its file where it is: only a file that starts as the format
        // does is renamed into place.
        if (auto problem = checkEncoded()) {
            discard();
            return "cannot write " + request_.path + ": ffmpeg exited 0 but " + *problem;
        }
        auto problem = base::failureMessage(base::publishTemporaryFile(temporary_.path, request_.path));
        temporary_.path.clear();
        return problem;
    }

private:
    // The encoder's file, judged by its first bytes: the PNG signature (APNG),
    // an ISO base media "ftyp" box (MP4), the EBML magic (WebM).
    std::optional<std::string> checkEncoded() const {
        std::error_code ec;
        const auto size = fs::file_size(temporary_.path, ec);
        if (ec || size == 0) return std::string("wrote no bytes");
        unsigned char head[12] = {};
        const int fd = ::open(temporary_.path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
        const ssize_t n = fd < 0 ? -1 : ::read(fd, head, sizeof head);
        if (fd >= 0) ::close(fd);
        const std::string_view bytes(reinterpret_cast<const char*>(head), n > 0 ? std::size_t(n) : 0);
        const bool ok = request_.format == PreviewFormat::Mp4    ? bytes.size() >= 8 && bytes.substr(4, 4) == "ftyp"
                        : request_.format == PreviewFormat::WebM ? bytes.substr(0, 4) == "\x1A\x45\xDF\xA3"
                                                                 : bytes.substr(0, 8) == "\x89PNG\r\n\x1A\n";
        if (!ok) return "what it wrote (" + std::to_string(size) + " bytes) does not start as " + extensionOf(request_.format) + " does";
        return std::nullopt;
    }
    static std::string extensionOf(PreviewFormat f) {
        return f == PreviewFormat::Mp4 ? "an MP4 file" : f == PreviewFormat::WebM ? "a WebM file" : "an APNG file";
    }
    void discard() {
        detail::killFfmpeg(process_);
        if (!temporary_.path.empty()) ::unlink(temporary_.path.c_str());
        temporary_.path.clear();
    }
    PreviewRequest request_;
    base::TemporaryFile temporary_;
    detail::FfmpegProcess process_;
    detail::EncoderWatch watch_{request_.stop, detail::encoderStallSeconds()};
    int width_ = 0, height_ = 0;
    std::vector<std::uint8_t> pixels_;
};
}  // namespace

std::unique_ptr<render::FrameSink> makePreviewSink(const PreviewRequest& request) {
    switch (request.format) {
        case PreviewFormat::Gif: return std::make_unique<GifPreview>(request);
        case PreviewFormat::WebP: return std::make_unique<WebpPreview>(request);
        default: return std::make_unique<FfmpegPreview>(request);
    }
}

}  // namespace versor::pictures
