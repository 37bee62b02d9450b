#include "frame_pipeline.hpp"

#include <system_error>

#include "versor/base/errors.hpp"

namespace versor::render::detail {

FramePipeline::FramePipeline(std::vector<FrameSink*> sinks, int encoderThreads, std::size_t buffers)
    : toSinks_(buffers), freeBuffers_(buffers) {
    for (FrameSink* sink : sinks) (sink->needsOrder() ? ordered_ : unordered_).push_back(sink);
    for (std::size_t i = 0; i < buffers; ++i) freeBuffers_.push(image::Image{});
    try {
        for (int j = 0; j < std::max(1, encoderThreads); ++j) encoders_.emplace_back([this] { runUnordered(); });
        if (!ordered_.empty()) orderedThread_ = std::thread([this] { runOrdered(); });
    } catch (const std::system_error& e) {  // the system has no thread to give: join those started
        stopThreads();
        throw base::SystemFailure(std::string("cannot start an encoder thread: ") + e.what());
    }
}

FramePipeline::~FramePipeline() {
    if (finished_) return;
    // The drawing side threw: the frames given so far pass through, then the
    // sinks are finished incomplete, so none publishes a partial file.
    stopThreads();
    for (auto* group : {&unordered_, &ordered_})
        for (FrameSink* sink : *group) {
            try {
                (void)sink->finish(false);
            } catch (const std::exception&) {  // an error is already on its way out
            }
        }
}

image::Image FramePipeline::takeBuffer() {
    // Never empty: the buffer queue is not closed while the drawing side runs.
    return std::move(*freeBuffers_.pop());
}

void FramePipeline::submit(DrawnFrame frame) {
    ++submitted_;
    toSinks_.push(std::move(frame));
}

bool FramePipeline::wantsEarlierFrames() const {
    for (const FrameSink* sink : unordered_)
        if (sink->wantsEarlierFrames()) return true;
    for (const FrameSink* sink : ordered_)
        if (sink->wantsEarlierFrames()) return true;
    return false;
}

void FramePipeline::fail(const std::string& message) {
    std::lock_guard lock(errorMutex_);
    if (!failed_.exchange(true)) error_ = message;
}

void FramePipeline::consumeOrFail(FrameSink& sink, const DrawnFrame& frame) {
    if (failed_ || (frame.fromEarlierRun && !sink.wantsEarlierFrames())) return;
    const auto start = std::chrono::steady_clock::now();
    std::optional<std::string> message;
    try {
        message = sink.consume({frame.frame, frame.order, frame.time, frame.fromEarlierRun, frame.image});
    } catch (const std::exception& e) {  // out of memory: an exception must not end the thread
        message = e.what();
    }
    sinkSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (message) fail("frame " + std::to_string(frame.frame) + ": " + *message);
}

void FramePipeline::runUnordered() {
    while (auto frame = toSinks_.pop()) {
        for (FrameSink* sink : unordered_) consumeOrFail(*sink, *frame);
        if (ordered_.empty()) {
            if (!failed_) ++delivered_;
            freeBuffers_.push(std::move(frame->image));
            continue;
        }
        std::lock_guard lock(heldMutex_);
        const std::int64_t order = frame->order;
        held_.emplace(order, std::move(*frame));
        heldChanged_.notify_all();
    }
}

void FramePipeline::runOrdered() {
    for (;;) {
        std::unique_lock lock(heldMutex_);
        heldChanged_.wait(lock, [&] { return noMoreFrames_ || held_.count(nextOrder_) != 0; });
        const auto next = held_.find(nextOrder_);
        if (next == held_.end()) break;  // no more frames will come, and this one never did
        DrawnFrame frame = std::move(next->second);
        held_.erase(next);
        ++nextOrder_;
        lock.unlock();
        for (FrameSink* sink : ordered_) consumeOrFail(*sink, frame);
        if (!failed_) ++delivered_;
        freeBuffers_.push(std::move(frame.image));
    }
    // Frames after a gap (the drawing side stopped early) are never shown:
    // their buffers simply go back.
    std::lock_guard lock(heldMutex_);
    for (auto& [order, frame] : held_) freeBuffers_.push(std::move(frame.image));
    held_.clear();
}

void FramePipeline::stopThreads() {
    if (stopped_) return;
    stopped_ = true;
    toSinks_.close();
    for (std::thread& t : encoders_)
        if (t.joinable()) t.join();
    {
        std::lock_guard lock(heldMutex_);
        noMoreFrames_ = true;
        heldChanged_.notify_all();
    }
    if (orderedThread_.joinable()) orderedThread_.join();
}

std::optional<std::string> FramePipeline::finish(bool allSubmitted) {
    stopThreads();
    finished_ = true;
    const bool complete = allSubmitted && !failed_ && delivered_ == submitted_;
    std::optional<std::string> firstFinishError;
    for (auto* group : {&unordered_, &ordered_})
        for (FrameSink* sink : *group) {
            std::optional<std::string> message;
            try {
                message = sink->finish(complete);
            } catch (const std::exception& e) {
                message = e.what();
            }
            if (message && !firstFinishError) firstFinishError = message;
        }
    if (failed_) return error_;
    return firstFinishError;
}

}  // namespace versor::render::detail
