#include "versor/render/render_job.hpp"

#include <algorithm>
#include <deque>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <thread>

#include "bounded_queue.hpp"
#include "versor/render/frame_inspection.hpp"
#include "versor/render/render_error.hpp"
#include "versor/scene/animation.hpp"

namespace versor::render {

namespace {
using Clock = std::chrono::steady_clock;

struct PendingFrame {
    std::int64_t frame = 0;
    double time = 0;
    Image image;
};

// Frames in flight: enough to keep every encoder busy while the drawing
// thread works ahead, capped so large frames never hold more than ~512 MiB.
// Frames in flight: one per encoder, the ones the GL is finishing, and one
// more so the drawing thread can work ahead; capped so large frames never
// hold more than ~512 MiB.
std::size_t buffersInFlight(const FrameSize& size, int jobs) {
    const double frameBytes = double(size.width) * size.height * Image::kStride;
    const auto byMemory = std::size_t(std::max(double(FrameRenderer::kFramesInFlight + 1), (512.0 * 1024 * 1024) / frameBytes));
    return std::min<std::size_t>(std::size_t(jobs) + FrameRenderer::kFramesInFlight + 1, byMemory);
}

std::string timeText(double t) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", t);
    return buffer;
}
}  // namespace

std::vector<std::int64_t> framesOf(const scene::FrameRange& range) {
    std::vector<std::int64_t> frames;
    frames.reserve(std::size_t(range.count()));
    for (std::int64_t f = range.first; f <= range.last; ++f) frames.push_back(f);
    return frames;
}

RenderReport renderSequence(const scene::Scene& scene, const RenderRequest& request,
                            const std::function<void(const RenderProgress&)>& onProgress,
                            const std::atomic<bool>& stop) {
    const auto start = Clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    std::unique_ptr<GlContext> ownContext;
    GlContext* context = request.context;
    if (context) context->makeCurrent();
    else context = (ownContext = createOffscreenContext(request.backend)).get();
    FrameRenderer renderer(scene, request.size, *context);
    // Asked once the GL has started: the answer may wait for the image
    // library to load (imaging/image_library.hpp), which the GL's start-up overlaps.
    if (const auto problem = writerProblem(request.pattern.extension(), scene.output.transparent()))
        throw UnsupportedFormat(*problem);
    const int channels = renderer.alpha() ? 4 : 3;

    RenderReport report;
    report.glBackend = context->info().backend;
    report.glRenderer = context->info().renderer;
    report.glVersion = context->info().version;
    report.progress.total = std::int64_t(request.frames.size());
    report.channels = channels;
    const std::filesystem::path directory(request.outputDirectory);
    const auto pathOf = [&](std::int64_t f) { return (directory / request.pattern.fileName(f)).string(); };

    std::string stampError;
    const PixelOptions pixelOptions{request.size.width, request.size.height, request.size.samples, request.pattern.extension()};
    const auto stamp = makeStamp(scene, pixelOptions, request.software, context->info(), stampError);
    if (!stamp) throw RenderError(stampError);
    report.stamp = *stamp;

    // Metadata common to every frame; the frame's own entries are appended per frame.
    FrameMetadata common;
    common.text = {{"Software", request.software},
                   {"versor:scene", scene.file},
                   {"versor:gl_backend", context->info().backend},
                   {"versor:gl_renderer", context->info().renderer},
                   {"versor:gl_version", context->info().version},
                   {kStampAttribute, stamp->text()}};
    std::mutex filesMutex;

    const int jobs = std::max(1, request.jobs);
    const std::size_t buffers = buffersInFlight(request.size, jobs);
    detail::BoundedQueue<PendingFrame> toEncode(buffers);
    detail::BoundedQueue<Image> freeBuffers(buffers);
    for (std::size_t i = 0; i < buffers; ++i) freeBuffers.push(Image{});

    std::atomic<std::int64_t> written{0};
    std::atomic<double> encodeSeconds{0};
    std::atomic<bool> failed{false};
    std::atomic<double> firstFrame{-1};
    std::mutex errorMutex;
    std::string error;

    std::vector<std::thread> encoders;
    const auto encode = [&] {
        FrameMetadata metadata;
        while (auto pending = toEncode.pop()) {
            if (!failed) {
                const auto encodeStart = Clock::now();
                std::optional<std::string> message;
                try {
                    metadata.text = common.text;
                    metadata.text.emplace_back("versor:frame", std::to_string(pending->frame));
                    metadata.text.emplace_back("versor:time", timeText(pending->time));
                    WrittenFile file;
                    message = writeImageFile(pathOf(pending->frame), pending->image, metadata, request.encode, &file);
                    if (!message) {
                        std::lock_guard lock(filesMutex);
                        report.files.push_back({pending->frame, request.pattern.fileName(pending->frame), file.bytes, file.hash});
                    }
                } catch (const std::exception& e) {  // out of memory: an exception must not end the thread
                    message = std::string("cannot write ") + pathOf(pending->frame) + ": " + e.what();
                }
                encodeSeconds += std::chrono::duration<double>(Clock::now() - encodeStart).count();
                if (message) {
                    std::lock_guard lock(errorMutex);
                    if (!failed.exchange(true)) error = "frame " + std::to_string(pending->frame) + ": " + *message;
                } else {
                    double expected = -1;
                    firstFrame.compare_exchange_strong(expected, elapsed());
                    ++written;
                }
            }
            freeBuffers.push(std::move(pending->image));
        }
    };

    const auto finish = [&] {
        toEncode.close();
        for (std::thread& t : encoders) t.join();
    };
    try {
        for (int j = 0; j < jobs; ++j) encoders.emplace_back(encode);
    } catch (const std::system_error& e) {  // the system has no thread to give: join those started
        finish();
        throw RenderError(std::string("cannot start an encoder thread: ") + e.what());
    }
    try {
        std::vector<scene::ObjectState> states;
        // Frames drawn whose pixels the GL is still copying out, oldest first.
        std::deque<PendingFrame> drawn;
        auto t0 = Clock::now();
        const auto lap = [&t0](double& stage) {
            const auto now = Clock::now();
            stage += std::chrono::duration<double>(now - t0).count();
            t0 = now;
        };
        const auto handOver = [&] {
            t0 = Clock::now();
            try {
                renderer.read(drawn.front().image);
            } catch (const RenderError& e) {  // the GL failed (a lost GPU): say which frame it was finishing
                throw RenderError("frame " + std::to_string(drawn.front().frame) + ": " + e.what());
            }
            lap(report.stages.read);
            toEncode.push(std::move(drawn.front()));
            drawn.pop_front();
            report.progress.written = written;
            report.progress.seconds = elapsed();
            if (onProgress) onProgress(report.progress);
        };
        for (const std::int64_t f : request.frames) {
            if (stop || failed) break;
            if (request.resume) {
                const FrameOnDisk disk = inspectFrame(pathOf(f));
                const auto mismatch = frameMismatch(disk, f, *stamp, request.size.width, request.size.height, channels);
                if (!mismatch) {
                    ++report.progress.skipped;
                    std::lock_guard lock(filesMutex);
                    report.files.push_back({f, request.pattern.fileName(f), disk.bytes, disk.hash});
                    continue;
                }
                if (disk.exists) ++report.redrawn[*mismatch];
            }
            t0 = Clock::now();
            std::optional<Image> buffer = freeBuffers.pop();
            lap(report.stages.waitForBuffer);
            const double time = scene.output.timeOfFrame(f);
            scene::evaluateScene(scene, time, states);
            lap(report.stages.evaluate);
            // Draw this frame before reading the previous one, so the GL
            // finishes that one while this one is being set up.
            try {
                renderer.draw(states);
            } catch (const RenderError& e) {
                throw RenderError("frame " + std::to_string(f) + ": " + e.what());
            }
            lap(report.stages.draw);
            drawn.push_back({f, time, std::move(*buffer)});
            if (int(drawn.size()) == FrameRenderer::kFramesInFlight) handOver();
        }
        while (!drawn.empty()) handOver();
    } catch (...) {
        finish();  // the encoders finish the frames they hold before the error travels on
        throw;
    }
    finish();
    if (failed) throw RenderError(error);
    report.interrupted = stop && written + report.progress.skipped < report.progress.total;
    report.progress.written = written;
    report.progress.seconds = elapsed();
    report.firstFrameSeconds = firstFrame;
    report.stages.encode = encodeSeconds;
    std::sort(report.files.begin(), report.files.end(),
              [](const FrameRecord& a, const FrameRecord& b) { return a.frame < b.frame; });
    return report;
}

}  // namespace versor::render
