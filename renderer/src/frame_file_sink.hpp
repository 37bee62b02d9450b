#pragma once
// The sink that writes each frame to its own file (image/image_writing.hpp), from
// several encoder threads at once: frame files need no order.
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "versor/sequence/manifest.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/render/frame_sink.hpp"
#include "versor/render/render_job.hpp"

namespace versor::render::detail {

class FrameFileSink final : public FrameSink {
public:
    /// Writes into `directory` under `pattern`'s names, each file with
    /// `common`'s metadata and its own frame number and time. `start` is
    /// when the render started, for firstFileSeconds().
    FrameFileSink(std::string directory, sequence::FramePattern pattern, image::FrameMetadata common, image::EncodeOptions encode,
                  std::chrono::steady_clock::time_point start);

    bool needsOrder() const override { return false; }
    bool wantsEarlierFrames() const override { return false; }
    std::optional<std::string> consume(const SinkFrame& frame) override;
    std::optional<std::string> finish(bool) override { return std::nullopt; }

    /// Notes a file an earlier run left whole (--resume), so the report lists it.
    void keep(sequence::FrameRecord record);
    /// Every file written or kept, by frame number.
    std::vector<sequence::FrameRecord> records() const;
    std::int64_t written() const { return written_; }
    /// Seconds from the start to the first file on disk; -1 if none.
    double firstFileSeconds() const { return firstFile_; }
    /// When the first file on disk was encoded and written; nothing before it is.
    std::optional<TimedStep> firstWrite() const;

private:
    std::string directory_;
    sequence::FramePattern pattern_;
    image::FrameMetadata common_;
    image::EncodeOptions encode_;
    std::chrono::steady_clock::time_point start_;
    mutable std::mutex recordsMutex_;
    std::vector<sequence::FrameRecord> records_;
    std::atomic<std::int64_t> written_{0};
    std::atomic<double> firstFile_{-1};
    std::optional<TimedStep> firstWrite_;  // under recordsMutex_
};

}  // namespace versor::render::detail
