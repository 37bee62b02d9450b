#pragma once
// The sink layer between drawing and the frame sinks (frame_sink.hpp).
//
// The drawing side takes a pixel buffer, draws into it and submits it; the
// pipeline hands the frame to every sink and then returns the buffer. A
// fixed number of buffers travel round, so memory stays the same however
// many frames there are, and the drawing side waits when every buffer is in
// flight. `encoderThreads` threads feed the sinks that take frames in any
// order (several files written at once); one more thread, started only when
// a sink needs order, feeds those sinks frame after frame by SinkFrame::order,
// holding back frames that arrive before the ones they follow.
//
// takeBuffer() and submit() may be called from several drawing threads at
// once (one per context). Deadlock-free as long as the drawing side can
// submit every frame it holds without first taking another buffer: a frame
// held back waits only for frames already submitted or held by the drawing
// side.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bounded_queue.hpp"
#include "versor/render/frame_sink.hpp"
#include "versor/image/image.hpp"

namespace versor::render::detail {

struct DrawnFrame {
    std::int64_t frame = 0;
    std::int64_t order = 0;
    double time = 0;
    bool fromEarlierRun = false;
    image::Image image;
};

class FramePipeline {
public:
    /// Starts the threads; throws SystemFailure when the system has none to give.
    FramePipeline(std::vector<FrameSink*> sinks, int encoderThreads, std::size_t buffers);
    /// When finish() was not called (the drawing side threw): joins the
    /// threads and finishes every sink incomplete.
    ~FramePipeline();
    FramePipeline(const FramePipeline&) = delete;
    FramePipeline& operator=(const FramePipeline&) = delete;

    /// A buffer to draw into, waiting while every buffer is in flight.
    image::Image takeBuffer();
    /// Hands a drawn frame to the sinks. Each `order` from 0 up to the number
    /// of frames submitted, once, in any order.
    void submit(DrawnFrame frame);
    /// True once a sink has failed: the drawing side should stop.
    bool failed() const { return failed_; }
    /// Whether any sink wants frames an earlier run left on disk.
    bool wantsEarlierFrames() const;

    /// Waits until every submitted frame has passed every sink, then
    /// finishes the sinks, complete when `allSubmitted` (the drawing side
    /// submitted every frame of the render) and every frame reached every
    /// sink. Returns the first error: "frame N: ..." or a sink's finish error.
    [[nodiscard]] std::optional<std::string> finish(bool allSubmitted);

    /// Seconds spent in the sinks' consume(), summed over every thread.
    double sinkSeconds() const { return sinkSeconds_; }

private:
    void runUnordered();
    void runOrdered();
    void consumeOrFail(FrameSink& sink, const DrawnFrame& frame);
    void fail(const std::string& message);
    void stopThreads();

    std::vector<FrameSink*> unordered_, ordered_;
    BoundedQueue<DrawnFrame> toSinks_;
    BoundedQueue<image::Image> freeBuffers_;
    std::vector<std::thread> encoders_;
    std::thread orderedThread_;
    bool stopped_ = false;
    bool finished_ = false;

    // Frames waiting for the ordered sinks, by order.
    std::mutex heldMutex_;
    std::condition_variable heldChanged_;
    std::map<std::int64_t, DrawnFrame> held_;
    std::int64_t nextOrder_ = 0;
    bool noMoreFrames_ = false;

    std::atomic<std::int64_t> submitted_{0};
    std::atomic<std::int64_t> delivered_{0};  ///< frames through every sink
    std::atomic<double> sinkSeconds_{0};
    std::atomic<bool> failed_{false};
    std::mutex errorMutex_;
    std::string error_;
};

}  // namespace versor::render::detail
