#pragma once
// Where rendered frames go: frame files, a preview (a GIF, a video), or both.
//
// renderSequence hands every frame to each sink of the render. A sink says
// whether it needs the frames in the order of the request (a video: each
// frame follows the one before it) or takes them in any order, from several
// threads at once (frame files: each is its own file, so encoder threads
// write them side by side). The sink layer (frame_pipeline.hpp) restores the
// order for the sinks that need it, however the frames were drawn: drawing
// may finish frames out of order (several contexts with frames in flight),
// a sink never sees that.
#include <cstdint>
#include <optional>
#include <string>

#include "versor/image/image.hpp"

namespace versor::render {

/// One frame as a sink receives it. The image is lent for the call only.
struct SinkFrame {
    std::int64_t frame = 0;    ///< the frame number, as in file names
    std::int64_t order = 0;    ///< position among the frames of this render, 0, 1, 2, ... without gaps
    double time = 0;           ///< seconds, the scene's time of the frame
    /// True when the frame was not drawn by this render but read from the
    /// file an earlier run left (--resume): a sink that wrote it then skips it.
    bool fromEarlierRun = false;
    const image::Image& image;
};

class FrameSink {
public:
    virtual ~FrameSink() = default;
    FrameSink() = default;
    FrameSink(const FrameSink&) = delete;
    FrameSink& operator=(const FrameSink&) = delete;

    /// True: consume() is called for one frame at a time, by `order`, 0
    /// first, on one thread. False: consume() may be called from several
    /// threads at once, in any order.
    virtual bool needsOrder() const = 0;
    /// True when the sink wants frames an earlier run left on disk too
    /// (fromEarlierRun): a preview of the whole sequence does, files do not.
    virtual bool wantsEarlierFrames() const = 0;
    /// Takes one frame. An error message stops the render: no frame is
    /// handed to any sink after it, and finish(false) follows.
    [[nodiscard]] virtual std::optional<std::string> consume(const SinkFrame& frame) = 0;
    /// After the last frame: `complete` when every frame of the render
    /// reached every sink. A sink that writes one file of all frames
    /// publishes it only when complete, and leaves no trace otherwise.
    [[nodiscard]] virtual std::optional<std::string> finish(bool complete) = 0;
};

}  // namespace versor::render
