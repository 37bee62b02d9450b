#pragma once
// The sink that writes each frame to its own file (frame_files.hpp), from
// several encoder threads at once: frame files need no order.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "versor/render/frame_files.hpp"
#include "versor/render/frame_sink.hpp"
#include "versor/render/render_job.hpp"

namespace versor::render::detail {

class FrameFileSink final : public FrameSink {
public:
    /// Writes into `directory` under `pattern`'s names, each file with
    /// `common`'s metadata and its own frame number and time. `start` is
    /// when the render started, for firstFileSeconds().
    FrameFileSink(std::string directory, FramePattern pattern, FrameMetadata common, EncodeOptions encode,
                  std::chrono::steady_clock::time_point start);

    bool needsOrder() const override { return false; }
    bool wantsEarlierFrames() const override { return false; }
    std::optional<std::string> consume(const SinkFrame& frame) override;
    std::optional<std::string> finish(bool) override { return std::nullopt; }

    /// Notes a file an earlier run left whole (--resume), so the report lists it.
    void keep(FrameRecord record);
    /// Every file written or kept, by frame number.
    std::vector<FrameRecord> records() const;
    std::int64_t written() const { return written_; }
    /// Seconds from the start to the first file on disk; -1 if none.
    double firstFileSeconds() const { return firstFile_; }

private:
    std::string directory_;
    FramePattern pattern_;
    FrameMetadata common_;
    EncodeOptions encode_;
    std::chrono::steady_clock::time_point start_;
    mutable std::mutex recordsMutex_;
    std::vector<FrameRecord> records_;
    std::atomic<std::int64_t> written_{0};
    std::atomic<double> firstFile_{-1};
};

}  // namespace versor::render::detail
