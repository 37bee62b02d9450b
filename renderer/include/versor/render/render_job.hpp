#pragma once
// Rendering a sequence of frames to files, and to any other frame sinks.
//
// One thread owns the GL context and draws; `jobs` encoder threads turn
// frames into files, and a sink that needs the frames in order (a preview
// video) gets them in order on a thread of its own. Frames travel between
// them through a bounded set of reused pixel buffers, so drawing and
// encoding overlap, every core works, and memory stays the same however
// many frames there are.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "versor/sequence/manifest.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/render/frame_renderer.hpp"
#include "versor/render/frame_sink.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/sequence/render_stamp.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/scene/scene.hpp"

namespace versor::render {

struct RenderRequest {
    std::string outputDirectory;
    sequence::FramePattern pattern;
    /// The frames to draw, in order: a range, a few chosen frames, or one
    /// shard of a sequence split between machines.
    std::vector<std::int64_t> frames;
    FrameSize size;
    int jobs = 1;              ///< encoder threads
    bool resume = false;       ///< skip frames whose file is whole and carries this render's stamp
    /// With resume: an earlier run's manifest records (by frame) and stamp, which
    /// stand in for the stamp of frames whose format holds none (WebP).
    std::vector<sequence::FrameRecord> recorded;
    std::string recordedStamp;
    image::EncodeOptions encode;
    std::string software;      ///< "versor 0.1.0", written into each file
    /// A context to draw with, made current on the drawing thread, so that a
    /// suite of scenes pays for one context; null: one is made for this call.
    GlContext* context = nullptr;
    Backend backend = Backend::Auto;  ///< the backend to start when `context` is null
    /// GL contexts drawing at once, each on a thread of its own with frames
    /// in flight: on llvmpipe one context leaves a third of two cores idle
    /// while its threads wait on each other within a frame (docs/performance.md).
    /// Every context draws the same pixels; the extra ones are made on the
    /// backend of the first. Used only when no sink needs frames in order and
    /// none wants a resumed run's frames (a preview draws with one).
    int contexts = 1;
    /// Where every frame goes besides its file (a preview): each sink sees
    /// every frame of `frames`, kept frames of a resumed run too if it
    /// wants them, and is finished before renderSequence returns or throws.
    std::vector<FrameSink*> sinks;
};

struct RenderProgress {
    std::int64_t written = 0;  ///< frames on disk, this run
    std::int64_t skipped = 0;  ///< frames already there (resume)
    std::int64_t total = 0;    ///< frames in the request
    double seconds = 0;        ///< since the render started
};

/// Seconds spent in each stage, summed over frames (encode over all threads).
struct StageTimes {
    double evaluate = 0;       ///< animation: every object's transform
    double draw = 0;           ///< issuing GL commands (llvmpipe rasterizes asynchronously)
    double read = 0;           ///< waiting for the frame to finish and copying it out, and drawing its label
    double waitForBuffer = 0;  ///< the drawing thread idle because every buffer is queued
    double encode = 0;         ///< encoding and writing files, all encoder threads together
};

struct RenderReport {
    RenderProgress progress;
    sequence::RenderStamp stamp;              ///< of this render, in every frame it wrote
    int channels = 3;               ///< of every frame: 3, or 4 for a transparent background
    /// Frames --resume found on disk and drew again, by why ("scene
    /// changed", "damaged"): frames that were missing are not counted.
    std::map<std::string, std::int64_t> redrawn;
    std::vector<sequence::FrameRecord> files; ///< every frame written or kept, by frame number
    double firstFrameSeconds = -1;  ///< when the first file was on disk; -1 if none
    std::string glBackend;   ///< GlContextInfo::backend: "egl-surfaceless", "osmesa", ...
    std::string glRenderer;  ///< GL_RENDERER
    std::string glVersion;   ///< GL_VERSION, which names the Mesa release
    StageTimes stages;
    /// Frames each GL context drew, the request's context first; one entry
    /// per context that started (RenderRequest::contexts).
    std::vector<std::int64_t> framesPerContext;
    /// The render's start-up on the steady clock, up to the first frame on
    /// disk: the renderer's set-up (the shaders), the wait for the image
    /// library, the first frame drawn (where llvmpipe compiles the shaders
    /// it runs with LLVM), read back, encoded and written. The context's own
    /// steps are in its GlContextInfo::startup.
    std::vector<TimedStep> startup;
    bool interrupted = false;
};

/// Every frame of an inclusive range.
std::vector<std::int64_t> framesOf(const sequence::FrameRange& range);

/// Renders the request into its output folder, which must exist. Calls
/// `onProgress` from the drawing thread after each frame is handed to the
/// encoders. Stops early, keeping every finished frame, when `stop` becomes
/// true. A sink's error stops the render like a failed write. Throws SystemFailure (with the frame number and the system's reason)
/// when the GL or a write fails, after which every file under a frame's name
/// is whole; UnsupportedRequest when the GL or the pattern's format cannot
/// honour the request.
RenderReport renderSequence(const scene::Scene& scene, const RenderRequest& request,
                            const std::function<void(const RenderProgress&)>& onProgress,
                            const std::atomic<bool>& stop);

/// What a render's manifest records beside its request and report.
struct ManifestFacts {
    std::string scene;                   ///< the scene as given ("<demo>" for the built-in)
    std::string pattern;                 ///< the file name pattern's text as given
    std::int64_t frameCount = 0;         ///< the scene's
    sequence::Shard shard;               ///< the part of `sequence` this render was given
    std::vector<std::int64_t> sequence;  ///< every frame of the render, all shards
};

/// Writes the manifest of a finished or interrupted render (what is on disk)
/// into the request's output folder, merged with an earlier one there that
/// can be read (an unreadable one is replaced). A failed write is a System error.
base::Status writeRenderManifest(const RenderRequest& request, const RenderReport& report, const ManifestFacts& facts);

}  // namespace versor::render
