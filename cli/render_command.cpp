// versor render SCENE | --demo: the main job.
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <future>
#include <iostream>
#include <utility>
#include <vector>

#include <unistd.h>

#include "backend_option.hpp"
#include "commands.hpp"
#include "demo_scene.hpp"
#include "output_file.hpp"
#include "progress_printer.hpp"
#include "scene_input.hpp"
#include "usable_cores.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/pictures/preview.hpp"
#include "versor/sequence/manifest.hpp"
#include "versor/base/errors.hpp"
#include "versor/render/render_job.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/base/file_access.hpp"
#include "versor/sequence/frames.hpp"

namespace versor::cli {

namespace {
std::atomic<bool> gStop{false};
extern "C" void requestStop(int) { gStop = true; }

struct Options {
    std::string scene, output, frames, frame, shard, size, pattern = "frame_####.png", pngFilter = "none", backend, preview;
    int samples = 0, jobs = 0, contexts = 0, pngCompression = image::EncodeOptions{}.pngCompression;
    bool demo = false, resume = false, clean = false, quiet = false, timings = false;
    SceneInputOptions input;
};

image::PngFilter parsePngFilter(const std::string& name) {
    using image::PngFilter;
    return name == "sub" ? PngFilter::Sub : name == "up" ? PngFilter::Up : name == "average" ? PngFilter::Average
         : name == "paeth" ? PngFilter::Paeth : name == "adaptive" ? PngFilter::Adaptive : PngFilter::None;
}

int badInput(const std::string& message) {
    std::cerr << "versor render: " << message << "\n";
    return kBadInput;
}

// Why `preview` would overwrite a file this render (any shard of it) writes:
// a frame of the sequence or a manifest, in the output folder. Asked before
// any drawing, so a clash costs nothing.
std::optional<std::string> previewClash(const std::string& preview, const std::string& outputDirectory,
                                        const sequence::FramePattern& pattern, const std::string& patternText,
                                        const std::vector<std::int64_t>& sequence) {
    std::error_code ec;
    const std::filesystem::path path = std::filesystem::weakly_canonical(std::filesystem::absolute(preview, ec), ec);
    const std::filesystem::path folder = std::filesystem::weakly_canonical(std::filesystem::absolute(outputDirectory, ec), ec);
    if (ec || path.parent_path() != folder) return std::nullopt;
    const std::string name = path.filename().string();
    if (sequence::isManifestFileName(name)) return "is the name of the render's manifest in the output folder; name the preview otherwise";
    for (const std::int64_t f : sequence)
        if (pattern.fileName(f) == name)
            return "is the name of frame " + std::to_string(f) + " in the output folder (--pattern " + base::printable(patternText, 200) +
                   "); name the preview otherwise";
    return std::nullopt;
}

// WIDTHxHEIGHT, each side parsed whole: sscanf's %d wrapped 4294967328 to 32.
std::optional<std::pair<int, int>> parseSize(std::string_view text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string_view::npos) return std::nullopt;
    const auto side = [](std::string_view digits) -> std::optional<int> {
        int value = 0;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
        if (value < 1 || value > base::Limits::maxSide) return std::nullopt;
        return value;
    };
    const auto w = side(text.substr(0, x)), h = side(text.substr(x + 1));
    if (!w || !h || std::int64_t(*w) * *h > base::Limits::maxPixels) return std::nullopt;
    return std::pair{*w, *h};
}

void printTimings(const render::RenderReport& r, int encoderThreads) {
    const render::StageTimes& t = r.stages;
    const double n = double(std::max<std::int64_t>(r.progress.written, 1));
    std::string perContext;
    for (const std::int64_t frames : r.framesPerContext) perContext += " " + std::to_string(frames);
    std::printf("stage timings, milliseconds a frame (summed over the drawing threads, then the encoders):\n"
                "  evaluate %.3f  draw %.3f  read back %.3f  waiting for a free buffer %.3f\n"
                "  encode and write %.3f (summed over encoder threads)\n"
                "first frame on disk %.3f s after the render started\n"
                "GL backend %s: %s\n"
                "GL contexts %zu, frames drawn by each:%s; encoder threads %d\n",
                1e3 * t.evaluate / n, 1e3 * t.draw / n, 1e3 * t.read / n, 1e3 * t.waitForBuffer / n, 1e3 * t.encode / n,
                r.firstFrameSeconds, r.glBackend.c_str(), r.glRenderer.c_str(), r.framesPerContext.size(), perContext.c_str(),
                encoderThreads);
}

using Clock = std::chrono::steady_clock;

// Seconds since the kernel started this process (/proc/self/stat's
// starttime, in clock ticks since boot, against CLOCK_BOOTTIME: the
// resolution is a tick, 10 ms on most kernels); nothing where not known.
std::optional<double> processAge() {
    std::FILE* file = std::fopen("/proc/self/stat", "r");
    if (!file) return std::nullopt;
    char buffer[1024];
    const std::size_t n = std::fread(buffer, 1, sizeof buffer - 1, file);
    std::fclose(file);
    buffer[n] = '\0';
    // Field 2, the name, is in brackets and may hold spaces; starttime is field 22.
    const char* p = std::strrchr(buffer, ')');
    if (!p) return std::nullopt;
    for (int field = 2; field < 22 && p; ++field) p = std::strchr(p + 1, ' ');
    if (!p) return std::nullopt;
    unsigned long long ticks = 0;
    if (std::sscanf(p + 1, "%llu", &ticks) != 1) return std::nullopt;
    const long perSecond = sysconf(_SC_CLK_TCK);
    timespec now{};
    if (perSecond <= 0 || clock_gettime(CLOCK_BOOTTIME, &now) != 0) return std::nullopt;
    const double age = double(now.tv_sec) + 1e-9 * double(now.tv_nsec) - double(ticks) / double(perSecond);
    return age >= 0 ? std::optional(age) : std::nullopt;
}

// The start-up, step by step, in milliseconds from the command's start:
// each line a step's length and when it ran, steps inside another indented.
// `beside`: steps on threads of their own, overlapping the others.
void printStartup(const std::vector<render::TimedStep>& steps, const std::vector<render::TimedStep>& beside,
                  Clock::time_point commandStart, std::optional<double> age) {
    const auto ms = [&](Clock::time_point t) { return 1e3 * std::chrono::duration<double>(t - commandStart).count(); };
    if (age) std::printf("start-up, milliseconds from the command's start (the process started %.1f ms before it):\n", 1e3 * *age);
    else std::printf("start-up, milliseconds from the command's start (when the process started is not known here):\n");
    if (age) std::printf("  %-70s %9.3f ms\n", "process start to the command (to a clock tick)", 1e3 * *age);
    std::vector<Clock::time_point> open;  // ends of the steps the next ones may be inside
    std::optional<Clock::time_point> onDisk;
    for (const render::TimedStep& step : steps) {
        if (step.name == "first frame on disk") {
            onDisk = step.end;
            continue;
        }
        while (!open.empty() && step.begin >= open.back()) open.pop_back();
        const std::string name = std::string(2 * open.size(), ' ') + step.name;
        std::printf("  %-70s %9.3f ms  (%9.3f to %9.3f)\n", name.c_str(), ms(step.end) - ms(step.begin), ms(step.begin), ms(step.end));
        open.push_back(step.end);
    }
    for (const render::TimedStep& step : beside)
        std::printf("  %-70s %9.3f ms  (%9.3f to %9.3f)\n", step.name.c_str(), ms(step.end) - ms(step.begin), ms(step.begin), ms(step.end));
    if (!onDisk) return;
    std::printf("first frame on disk %.3f ms after the command started", ms(*onDisk));
    if (age) std::printf(", %.3f ms after the process started", ms(*onDisk) + 1e3 * *age);
    std::printf("\n");
}

int run(const Options& o) {
    const auto commandStart = Clock::now();
    const std::optional<double> age = o.timings ? processAge() : std::nullopt;
    if (o.demo == !o.scene.empty()) return badInput("give a SCENE file or --demo (one of them)");
    std::optional<scene::Scene> loaded;
    if (o.demo) {
        auto result = io::loadSceneText(demoSceneText(), "<demo>");
        result.diagnostics.print(std::cerr);
        loaded = std::move(result.scene);
        if (loaded) loaded->name = "demo";
    } else {
        loaded = loadSceneReporting(o.scene, o.input);
    }
    if (!loaded) return kBadInput;
    scene::Scene& s = *loaded;
    std::vector<render::TimedStep> startup{{"scene loaded", commandStart, Clock::now()}};

    render::RenderRequest request;
    request.software = std::string("versor ") + VERSOR_VERSION;
    request.size = {s.output.width, s.output.height, s.output.samples};
    if (!o.size.empty()) {
        const auto size = parseSize(o.size);
        if (!size) return badInput("--size: expected WIDTHxHEIGHT in pixels, each 1 to 16384 and at most 8192·8192 in all, found \"" + base::printable(o.size, 40) + "\"");
        request.size.width = size->first, request.size.height = size->second;
    }
    if (o.samples) request.size.samples = o.samples;
    const auto pattern = sequence::FramePattern::parse(o.pattern);
    if (!pattern) return badInput("--pattern: " + pattern.error().message);
    // Whether the pattern's format can be written is asked by renderSequence
    // once the GL has started (base::UnsupportedFormat): the image library
    // it needs loads meanwhile.
    request.pattern = *pattern;
    if (!o.frames.empty() && !o.frame.empty()) return badInput("give --frames or --frame, not both");
    if (!o.frame.empty() && o.frame.find_first_of("-,:") != std::string::npos)
        return badInput("--frame: expected one frame number from 0, found \"" + base::printable(o.frame, 40) + "\"");
    const auto sequence = sequence::selectFrameList(o.frame.empty() ? o.frames : o.frame, s.output.frameCount);
    if (!sequence) return badInput(std::string(o.frame.empty() ? "--frames: " : "--frame: ") + sequence.error().message);
    sequence::Shard shard;
    if (!o.shard.empty()) {
        const auto parsed = sequence::parseShard(o.shard);
        if (!parsed) return badInput("--shard: " + parsed.error().message);
        shard = *parsed;
    }
    const auto [begin, end] = sequence::shardBounds(sequence->size(), shard);
    request.frames.assign(sequence->begin() + std::ptrdiff_t(begin), sequence->begin() + std::ptrdiff_t(end));
    request.jobs = o.jobs > 0 ? o.jobs : int(usableCores());
    request.resume = o.resume;
    // A second context pays where llvmpipe leaves cores idle. Measured on 2
    // cores (docs/performance.md, "Two GL contexts"), one context already
    // keeps them ~175% busy: a second saved ~4% of W1's time for 20% more
    // memory, and made W2 slower; so it is the default only from 4 cores.
    request.contexts = o.contexts > 0 ? o.contexts : usableCores() >= 4 ? 2 : 1;
    const auto backend = chooseBackend(o.backend);
    if (!backend) return badInput(backend.error().message);
    request.backend = *backend;
    request.encode.pngCompression = o.pngCompression;
    request.encode.pngFilter = parsePngFilter(o.pngFilter);
    request.outputDirectory = o.output.empty() ? (std::filesystem::path("out") / s.name).string() : o.output;
    // A bad -o fails before any drawing. The folders made for it are removed
    // again when the pattern's format turns out not to be writable.
    std::filesystem::path firstMade = request.outputDirectory;
    std::error_code ec;
    for (std::filesystem::path p = firstMade; !p.empty() && !std::filesystem::exists(p, ec); p = p.parent_path())
        if (p.has_relative_path()) firstMade = p;
    if (std::filesystem::exists(firstMade, ec)) firstMade.clear();
    if (const base::Status prepared = base::prepareOutputFolder(request.outputDirectory, "output folder"); !prepared) {
        if (prepared.error().isBadInput()) return badInput(prepared.error().message);
        std::cerr << "versor render: error: " << prepared.error().message << "\n";
        return kSystemFailure;
    }

    // Frames of the pattern beyond this scene's last, left by a longer
    // render: refused unless --clean removes them, since they are files this
    // render did not draw (docs/scale-out.md, "A shorter render").
    {
        const auto removed = sequence::clearFramesBeyond(request.outputDirectory, *pattern, s.output.frameCount, o.clean, o.pattern,
                                                         "--pattern", "--clean");
        if (!removed) {
            if (removed.error().isBadInput()) return badInput(removed.error().message);
            std::cerr << "versor render: error: " << removed.error().message << "\n";
            return kSystemFailure;
        }
        if (!removed->empty() && !o.quiet)
            std::printf("removed %zu %s beyond the scene's %lld (--clean)\n", removed->size(), removed->size() == 1 ? "frame" : "frames",
                        static_cast<long long>(s.output.frameCount));
    }

    // The preview: a name something can write, and its encoder there, before any frame is drawn.
    std::unique_ptr<render::FrameSink> previewSink;
    std::optional<pictures::PreviewFormat> previewFormat;
    const pictures::PreviewRate previewRate = pictures::previewRate(s.output.fps, request.frames);
    if (!o.preview.empty()) {
        previewFormat = pictures::previewFormatOf(o.preview);
        if (!previewFormat)
            return badInput("--preview: expected a file name ending in " + pictures::previewExtensions() + ", found \"" +
                            base::printable(o.preview, 200) + "\"");
        if (const auto problem = outputFileProblem(o.preview, {".gif", ".webp", ".apng", ".mp4", ".webm"}))
            return badInput("--preview " + base::printable(o.preview, 200) + ": " + *problem);
        if (const auto clash = previewClash(o.preview, request.outputDirectory, *pattern, o.pattern, *sequence))
            return badInput("--preview " + base::printable(o.preview, 200) + ": " + *clash);
    }
    if (!o.preview.empty() && request.frames.empty()) {
        // Nothing to show: no file is better than an empty one under the final name.
        std::cerr << "versor render: --preview " << base::printable(o.preview, 200)
                  << ": this render has no frames (an empty shard), so no preview is written\n";
    } else if (!o.preview.empty()) {
        if (const auto problem = pictures::previewEncoderProblem(*previewFormat)) {
            std::cerr << "versor render: error: --preview " << base::printable(o.preview, 200) << ": " << *problem << "\n";
            return kSystemFailure;
        }
        try {
            previewSink = pictures::makePreviewSink({o.preview, *previewFormat, previewRate.fps, request.size.width, request.size.height, &gStop});
        } catch (const base::SystemFailure& e) {
            std::cerr << "versor render: error: " << e.what() << "\n";
            return kSystemFailure;
        }
        request.sinks.push_back(previewSink.get());
    }

    std::signal(SIGINT, requestStop);
    std::signal(SIGTERM, requestStop);
    std::signal(SIGXFSZ, SIG_IGN);  // a file size limit fails the write (EFBIG), which is reported
    ProgressPrinter progress(o.quiet);
    std::unique_ptr<render::GlContext> context;
    try {
        // The GL's libraries first, then OpenImageIO's (when frames are not
        // PNG, which versor writes itself, or a preview is asked for) on a
        // thread of its own while the shaders compile and the first frames
        // are drawn: glibc's dynamic loader opens one library at a time, so
        // loading both at once would only hold the GL back (docs/performance.md).
        limitLlvmpipeThreads();
        const auto contextBegin = Clock::now();
        context = render::createOffscreenContext(request.backend);
        startup.push_back({"GL context (" + context->info().backend + ")", contextBegin, Clock::now()});
        std::vector<render::TimedStep> contextSteps = context->info().startup;
        std::sort(contextSteps.begin(), contextSteps.end(), [](const auto& a, const auto& b) { return a.begin < b.begin; });
        startup.insert(startup.end(), contextSteps.begin(), contextSteps.end());
        request.context = context.get();
        // PNG frames are written by versor itself; the image library is
        // loaded (in the background) only for another format, a preview or a label.
        // With --timings it is awaited on a thread of this command's, which
        // times it; the render waits for it the same way.
        const bool needsImageLibrary = !image::isPngExtension(request.pattern.extension().substr(1)) || previewFormat || s.output.label.has_value();
        std::future<std::optional<render::TimedStep>> imageLoad;
        if (needsImageLibrary && o.timings) {
            imageLoad = std::async(std::launch::async, []() -> std::optional<render::TimedStep> {
                const auto loadBegin = Clock::now();
                try {
                    image::imageLibrary();
                } catch (const std::exception&) {
                    return std::nullopt;  // the render reports it
                }
                return render::TimedStep{"image library loaded (on a thread of its own, beside what follows)", loadBegin, Clock::now()};
            });
        } else if (needsImageLibrary) {
            image::startLoadingImageLibrary();
        }
        const auto manifestPath = std::filesystem::path(request.outputDirectory) / sequence::manifestFileName(shard);
        if (o.resume) {
            // An earlier manifest that cannot be read vouches for nothing.
            if (const auto earlier = sequence::readManifest(manifestPath)) {
                request.recorded = earlier->files;
                request.recordedStamp = earlier->stamp;
            }
        }
        const render::RenderReport report = render::renderSequence(
            s, request, [&](const render::RenderProgress& p) { progress.update(p); }, gStop);
        // The manifest lists what is on disk, an interrupted run's frames too.
        const render::ManifestFacts facts{o.demo ? std::string("<demo>") : o.scene, o.pattern, s.output.frameCount, shard, *sequence};
        if (const base::Status written = render::writeRenderManifest(request, report, facts); !written) {
            progress.abandon();
            std::cerr << "versor render: error: the manifest: " << written.error().message << "\n";
            return kSystemFailure;
        }
        progress.finish(report, request.outputDirectory);
        if (previewSink && !report.interrupted && !o.quiet)
            std::printf("preview %s: %s (%s)\n", o.preview.c_str(), pictures::previewTiming(*previewFormat, previewRate.fps).c_str(),
                        previewRate.description.c_str());
        if (o.timings) {
            printTimings(report, request.jobs);
            std::vector<render::TimedStep> beside;
            if (imageLoad.valid())
                if (auto loadedLibrary = imageLoad.get()) beside.push_back(std::move(*loadedLibrary));
            startup.insert(startup.end(), report.startup.begin(), report.startup.end());
            printStartup(startup, beside, commandStart, age);
        }
        if (report.interrupted) {
            std::cerr << "versor render: interrupted; the frames on disk are whole. Run again with --resume to finish.\n";
            return kInterrupted;
        }
        return kSuccess;
    } catch (const base::UnsupportedFormat& e) {
        progress.abandon();
        // Only empty folders go: nothing was written there.
        if (!firstMade.empty())
            for (std::filesystem::path p = request.outputDirectory; std::filesystem::remove(p, ec) && p != firstMade;)
                p = p.parent_path();
        return badInput(std::string("--pattern: ") + e.what());
    } catch (const base::UnsupportedRequest& e) {
        progress.abandon();
        return badInput(e.what());
    } catch (const base::SystemFailure& e) {
        progress.abandon();
        if (gStop) {  // a sink stopped by the signal (an encoder program killed): an interruption, not a failure
            std::cerr << "versor render: interrupted; the frames on disk are whole, no preview is written. Run again with --resume to finish.\n";
            return kInterrupted;
        }
        std::cerr << "versor render: error: " << e.what() << "\n";
        return kSystemFailure;
    } catch (const std::exception& e) {  // out of memory, or a failure nobody foresaw: a message, not an abort
        progress.abandon();
        std::cerr << "versor render: error: " << e.what() << "\n";
        return kSystemFailure;
    }
}
}  // namespace

Command addRenderCommand(CLI::App& app) {
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene to a PNG frame sequence");
    cmd->add_option("scene", o->scene, "Scene file (TOML)");
    cmd->add_flag("--demo", o->demo, "Render the built-in demo scene (to out/demo/)");
    cmd->add_option("-o,--output", o->output, "Output folder (default: out/<scene name>/)");
    cmd->add_option("--frames", o->frames, "Frames: N, A-B (inclusive), A-B:STEP, or a list of them, e.g. 3,7-9");
    cmd->add_option("--shard", o->shard, "Render only part K/N of the frames (K from 0), for N machines");
    cmd->add_option("--frame", o->frame, "One frame N");
    cmd->add_option("--size", o->size, "Frame size WIDTHxHEIGHT, overriding the scene");
    cmd->add_option("--samples", o->samples, "Anti-aliasing samples per pixel, overriding the scene")->check(CLI::Range(1, 16));
    cmd->add_option("--pattern", o->pattern, "File names; # runs become the zero-padded frame number")->capture_default_str();
    cmd->add_option("--jobs", o->jobs, "Encoder threads (default: the cores this process may use, affinity and CPU quota counted)")->check(CLI::Range(1, 256));
    cmd->add_option("--png-compression", o->pngCompression, "PNG deflate level, 0 (fastest, uncompressed) to 9 (smallest)")
        ->check(CLI::Range(0, 9))->capture_default_str();
    cmd->add_option("--png-filter", o->pngFilter, "PNG row filter: none, sub, up, average, paeth or adaptive")
        ->check(CLI::IsMember({"none", "sub", "up", "average", "paeth", "adaptive"}))->capture_default_str();
    cmd->add_option("--preview", o->preview,
                    "Also write the frames as one animated FILE: .gif, .webp, .apng, .mp4 or .webm (the last three need ffmpeg), at the scene's fps divided by the frames' step");
    cmd->add_option("--gl-contexts", o->contexts,
                    "GL contexts drawing at once, each on its own thread (default: 2 where 4 or more cores may be used, else 1)")
        ->check(CLI::Range(1, 8));
    cmd->add_flag("--resume", o->resume, "Skip frames whose files are already whole");
    cmd->add_flag("--clean", o->clean,
                  "Remove the frames of --pattern in the output folder numbered beyond the scene's last (a longer render's); "
                  "without it a render refuses to start beside them");
    cmd->add_flag("-q,--quiet", o->quiet, "Print nothing but errors");
    cmd->add_flag("--timings", o->timings, "Print the time spent in each stage of the pipeline, the start-up step by step up to the first frame on disk, and the GL backend");
    addBackendOption(*cmd, o->backend);
    addSceneInputOptions(*cmd, o->input);
    return {cmd, [o]() { return run(*o); }};
}

}  // namespace versor::cli
