#include "versor/render/render_job.hpp"

#include <algorithm>
#include <deque>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "frame_file_sink.hpp"
#include "frame_pipeline.hpp"
#include "versor/render/frame_labels.hpp"
#include "versor/sequence/frame_inspection.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/result.hpp"
#include "versor/scene/animation.hpp"

namespace versor::render {

namespace {
using Clock = std::chrono::steady_clock;

constexpr int kMaxContexts = 8;
constexpr std::size_t kFramesPerContext = 8;

// Frames in flight: one per encoder, the ones the GL is finishing, one more
// so the drawing thread can work ahead, and one held back for each sink that
// needs order; capped so large frames never hold more than ~512 MiB.
std::size_t buffersInFlight(const FrameSize& size, int channels, int jobs) {
    const double frameBytes = double(size.width) * size.height * channels;
    const auto byMemory = std::size_t(std::max(double(FrameRenderer::kFramesInFlight + 1), (512.0 * 1024 * 1024) / frameBytes));
    return std::min<std::size_t>(std::size_t(jobs) + FrameRenderer::kFramesInFlight + 1, byMemory);
}

// A frame file an earlier run left, back into a buffer, for sinks that show
// every frame (a preview of a resumed render). The reading's error when it cannot be read.
base::Status loadEarlierFrame(const std::string& path, int channels, image::Image& image) {
    const auto file = image::readImageFile(path, image::FinalSymlink::Refuse, image::ImageContent::Pixels);
    if (!file) return file.error();
    image.width = file->width;
    image.height = file->height;
    image.alpha = channels == 4;
    image.channels = channels;
    image.pixels.assign(image.byteCount(), 255);
    const int c = file->channels;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            auto* out = image.pixels.data() + std::size_t(image.height - 1 - y) * image.rowBytes() + std::size_t(x) * image.stride();
            const float* in = file->pixels.data() + (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * std::size_t(c);
            for (int k = 0; k < std::min(c, channels); ++k) out[k] = std::uint8_t(std::clamp(in[k], 0.0f, 1.0f) * 255.0f + 0.5f);
        }
    return {};
}
}  // namespace

std::vector<std::int64_t> framesOf(const sequence::FrameRange& range) {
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
    RenderReport report;
    const auto setUp = Clock::now();
    FrameRenderer renderer(scene, request.size, *context);
    report.startup.push_back({"renderer set up", setUp, Clock::now()});
    report.startup.insert(report.startup.end(), renderer.setupSteps().begin(), renderer.setupSteps().end());
    // Asked once the GL has started: the answer may wait for the image
    // library to load (image/image_library.hpp), which the GL's start-up overlaps.
    const auto asked = Clock::now();
    if (const base::Status writable = image::canWrite(request.pattern.extension(), scene.output.transparent()); !writable)
        throw base::UnsupportedFormat(writable.error().message);
    report.startup.push_back({"pattern's format checked (waits for the image library unless PNG)", asked, Clock::now()});
    // Before any frame: a label that cannot be drawn fails the render, never leaves frames without it.
    const base::Result<std::string> labelFont = prepareFrameLabels(scene);
    if (!labelFont) throw base::SystemFailure(labelFont.error().message);
    const scene::FrameLabel* label = scene.output.label ? &*scene.output.label : nullptr;
    const int channels = renderer.alpha() ? 4 : 3;

    report.glBackend = context->info().backend;
    report.glRenderer = context->info().renderer;
    report.glVersion = context->info().version;
    report.progress.total = std::int64_t(request.frames.size());
    report.channels = channels;
    const std::filesystem::path directory(request.outputDirectory);
    const auto pathOf = [&](std::int64_t f) { return (directory / request.pattern.fileName(f)).string(); };

    const sequence::PixelOptions pixelOptions{request.size.width, request.size.height, request.size.samples, request.pattern.extension()};
    const auto stamp = sequence::makeStamp(scene, pixelOptions, request.software, context->info().identity());
    if (!stamp) throw base::SystemFailure(stamp.error().message);
    report.stamp = *stamp;

    // Metadata common to every frame; the file sink appends the frame's own.
    image::FrameMetadata common;
    common.text = {{"Software", request.software},
                   // The file's name, never the path as typed: the same scene
                   // given as tr.toml, ./tr.toml or /abs/tr.toml gives the same
                   // bytes (its content is in the stamp).
                   {"versor:scene", std::filesystem::path(scene.file).filename().string()},
                   {"versor:gl_backend", context->info().backend},
                   {"versor:gl_renderer", context->info().renderer},
                   {"versor:gl_version", context->info().version},
                   {sequence::kStampAttribute, stamp->text()}};
    detail::FrameFileSink files(request.outputDirectory, request.pattern, common, request.encode, start);
    std::vector<FrameSink*> sinks{&files};
    sinks.insert(sinks.end(), request.sinks.begin(), request.sinks.end());

    // Contexts beyond the first draw only for sinks that take frames in any
    // order: an ordered sink holding frames back for one that another
    // context has yet to draw could take every buffer (frame_pipeline.hpp).
    const bool anyOrder = std::none_of(sinks.begin(), sinks.end(),
                                       [](const FrameSink* s) { return s->needsOrder() || s->wantsEarlierFrames(); });
    const int jobs = std::max(1, request.jobs);
    // Another context costs its start-up (a context and the shaders
    // compiled, about as long as drawing a few frames on llvmpipe), so each
    // is started only for a share of at least kFramesPerContext frames.
    const int worthIt = int(std::max<std::size_t>(1, request.frames.size() / kFramesPerContext));
    const int contexts = anyOrder ? std::clamp(std::min(request.contexts, worthIt), 1, kMaxContexts) : 1;
    detail::FramePipeline pipeline(sinks, jobs,
                                   buffersInFlight(request.size, channels, jobs) + request.sinks.size() +
                                       std::size_t(contexts - 1) * FrameRenderer::kFramesInFlight);
    const bool showEarlierFrames = pipeline.wantsEarlierFrames();

    // Each context takes the next frame of the request; frames reach the
    // sinks in the order they finish, each with its place in the request
    // (`order`, dense: one context never submits out of order with a
    // single context, and several only feed sinks that take any order).
    std::atomic<std::size_t> nextFrame{0};
    std::atomic<std::int64_t> submitted{0};  // the next frame's SinkFrame::order
    std::atomic<bool> abandon{false};        // another context failed
    std::mutex shared;                       // the report's counters, progress, kept files
    const auto progressed = [&] {
        const std::lock_guard lock(shared);
        report.progress.written = files.written();
        report.progress.seconds = elapsed();
        if (onProgress) onProgress(report.progress);
    };
    // One context's drawing loop; returns whether it drew every frame it took.
    // `firstSteps`: where the first frame's draw and read-back go (the first context's), or null.
    const auto drawFrames = [&](FrameRenderer& drawer, StageTimes& stages, std::int64_t& count, std::vector<TimedStep>* firstSteps) {
        bool firstDrawn = false, firstRead = false;
        std::vector<scene::ObjectState> states;
        // Frames drawn whose pixels the GL is still copying out, oldest
        // first, and the text of each one's label.
        std::deque<detail::DrawnFrame> drawn;
        std::deque<std::string> labelTexts;
        auto t0 = Clock::now();
        const auto lap = [&t0](double& stage) {
            const auto now = Clock::now();
            stage += std::chrono::duration<double>(now - t0).count();
            t0 = now;
        };
        const auto handOver = [&] {
            t0 = Clock::now();
            try {
                drawer.read(drawn.front().image);
            } catch (const base::SystemFailure& e) {  // the GL failed (a lost GPU): say which frame it was finishing
                throw base::SystemFailure("frame " + std::to_string(drawn.front().frame) + ": " + e.what());
            }
            if (firstSteps && !firstRead) {
                firstSteps->push_back({"first frame read back", t0, Clock::now()});
                firstRead = true;
            }
            if (label) {
                const base::Status labelled = drawFrameLabel(drawn.front().image, labelTexts.front(), label->corner,
                                                             scene.output.background, *labelFont);
                if (!labelled) throw base::SystemFailure("frame " + std::to_string(drawn.front().frame) + ": " + labelled.error().message);
                labelTexts.pop_front();
            }
            lap(stages.read);
            pipeline.submit(std::move(drawn.front()));
            drawn.pop_front();
            ++count;
            progressed();
        };
        for (std::size_t i; (i = nextFrame++) < request.frames.size();) {
            const std::int64_t f = request.frames[i];
            if (stop || pipeline.failed() || abandon) {
                // Another context may have drawn every frame after this one.
                while (!drawn.empty()) handOver();
                return false;
            }
            const double time = scene.output.timeOfFrame(f);
            if (request.resume) {
                sequence::FrameOnDisk disk = sequence::inspectFrame(pathOf(f));
                sequence::takeStampFromRecord(disk, request.pattern.extension(), f, request.pattern.fileName(f), request.recorded,
                                    request.recordedStamp);
                const auto mismatch = sequence::frameMismatch(disk, f, *stamp, request.size.width, request.size.height,
                                                    sequence::decodedChannels(request.pattern.extension(), channels));
                if (!mismatch) {
                    {
                        const std::lock_guard lock(shared);
                        ++report.progress.skipped;
                        files.keep({f, request.pattern.fileName(f), disk.bytes, disk.hash});
                    }
                    if (showEarlierFrames) {
                        // Frames before it go first, so a sink that needs order gets them in order.
                        while (!drawn.empty()) handOver();
                        image::Image image = pipeline.takeBuffer();
                        if (const base::Status loaded = loadEarlierFrame(pathOf(f), channels, image); !loaded)
                            throw base::SystemFailure("frame " + std::to_string(f) + ": " + loaded.error().message);
                        pipeline.submit({f, submitted++, time, true, std::move(image)});
                    }
                    continue;
                }
                if (disk.exists) {
                    const std::lock_guard lock(shared);
                    ++report.redrawn[*mismatch];
                }
            }
            t0 = Clock::now();
            image::Image buffer = pipeline.takeBuffer();
            lap(stages.waitForBuffer);
            scene::evaluateScene(scene, time, states);
            if (label) labelTexts.push_back(scene::labelText(*label, scene, f, time, states));
            lap(stages.evaluate);
            // Draw this frame before reading the previous one, so the GL
            // finishes that one while this one is being set up.
            try {
                drawer.draw(states);
            } catch (const base::SystemFailure& e) {
                throw base::SystemFailure("frame " + std::to_string(f) + ": " + e.what());
            }
            if (firstSteps && !firstDrawn) {
                firstSteps->push_back({"first frame drawn (llvmpipe compiles the shaders it runs with LLVM)", t0, Clock::now()});
                firstDrawn = true;
            }
            lap(stages.draw);
            drawn.push_back({f, submitted++, time, false, std::move(buffer)});
            // The first frame goes at once, not after the next is drawn: it
            // reaches the disk a frame's drawing sooner, and the later ones
            // keep the overlap.
            if (int(drawn.size()) == FrameRenderer::kFramesInFlight || count == 0) handOver();
        }
        while (!drawn.empty()) handOver();
        return true;
    };

    // The other contexts, each made, used and released on its own thread.
    // One that cannot start leaves its frames to the others; one that fails
    // while drawing fails the render, naming its frame.
    struct Helper {
        std::thread thread;
        StageTimes stages;
        bool started = false;
        std::int64_t frames = 0;
        bool drewAll = true;
        std::exception_ptr failure;
    };
    std::vector<Helper> helpers(std::size_t(contexts - 1));
    const std::string& firstBackend = context->info().backend;
    // "osmesa" and "egl-device" name their backend; "egl-surfaceless" is EGL's.
    const Backend helperBackend = parseBackend(firstBackend).value_or(Backend::Egl);
    const auto joinHelpers = [&] {
        for (Helper& h : helpers)
            if (h.thread.joinable()) h.thread.join();
    };
    try {
        for (Helper& h : helpers)
            h.thread = std::thread([&, &helper = h] {
                std::unique_ptr<GlContext> own;
                std::unique_ptr<FrameRenderer> other;
                try {
                    own = createOffscreenContext(helperBackend);
                    // Only the same renderer draws the same pixels (not llvmpipe beside a GPU).
                    if (own->info().backend != context->info().backend || own->info().renderer != context->info().renderer)
                        return;
                    other = std::make_unique<FrameRenderer>(scene, request.size, *own);
                } catch (const std::exception&) {
                    return;  // drawn by the other contexts instead
                }
                helper.started = true;
                try {
                    helper.drewAll = drawFrames(*other, helper.stages, helper.frames, nullptr);
                } catch (...) {
                    helper.failure = std::current_exception();
                    abandon = true;
                }
            });
    } catch (const std::system_error&) {  // no thread to be had: the first context draws alone
    }
    bool drewAll = true;
    report.framesPerContext.push_back(0);
    try {
        drewAll = drawFrames(renderer, report.stages, report.framesPerContext.front(), &report.startup);
    } catch (...) {
        abandon = true;
        joinHelpers();
        throw;
    }
    joinHelpers();
    for (Helper& h : helpers) {
        if (h.failure) std::rethrow_exception(h.failure);
        drewAll = drewAll && h.drewAll;
        if (h.started) report.framesPerContext.push_back(h.frames);
        report.stages.evaluate += h.stages.evaluate;
        report.stages.draw += h.stages.draw;
        report.stages.read += h.stages.read;
        report.stages.waitForBuffer += h.stages.waitForBuffer;
    }
    // An exception above leaves through the pipeline's destructor, which lets
    // the encoders finish the frames they hold; sinks that write one file of
    // every frame then publish nothing.
    if (const auto error = pipeline.finish(drewAll)) throw base::SystemFailure(*error);
    report.progress.written = files.written();
    report.interrupted = stop && report.progress.written + report.progress.skipped < report.progress.total;
    report.progress.seconds = elapsed();
    report.firstFrameSeconds = files.firstFileSeconds();
    if (const auto written = files.firstWrite()) {
        report.startup.push_back(*written);
        report.startup.push_back({"first frame on disk", written->end, written->end});
    }
    report.stages.encode = pipeline.sinkSeconds();
    report.files = files.records();
    return report;
}

}  // namespace versor::render
