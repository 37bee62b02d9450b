#include "frame_file_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace versor::render::detail {

namespace {
// Every digit a double needs to read back the same.
std::string timeText(double t) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", t);
    return buffer;
}
}  // namespace

FrameFileSink::FrameFileSink(std::string directory, sequence::FramePattern pattern, image::FrameMetadata common, image::EncodeOptions encode,
                             std::chrono::steady_clock::time_point start)
    : directory_(std::move(directory)), pattern_(std::move(pattern)), common_(std::move(common)), encode_(encode),
      start_(start) {}

std::optional<std::string> FrameFileSink::consume(const SinkFrame& frame) {
    image::FrameMetadata metadata = common_;
    metadata.text.emplace_back("versor:frame", std::to_string(frame.frame));
    metadata.text.emplace_back("versor:time", timeText(frame.time));
    const std::string path = (std::filesystem::path(directory_) / pattern_.fileName(frame.frame)).string();
    const auto begin = std::chrono::steady_clock::now();
    image::WrittenFile file;
    std::optional<std::string> message;
    try {
        message = base::failureMessage(image::writeImageFile(path, frame.image, metadata, encode_, &file));
    } catch (const std::exception& e) {  // out of memory
        message = "cannot write " + path + ": " + e.what();
    }
    if (message) return message;
    keep({frame.frame, pattern_.fileName(frame.frame), file.bytes, file.hash});
    double expected = -1;
    const auto end = std::chrono::steady_clock::now();
    if (firstFile_.compare_exchange_strong(expected, std::chrono::duration<double>(end - start_).count())) {
        std::lock_guard lock(recordsMutex_);
        firstWrite_ = TimedStep{"first frame encoded and written", begin, end};
    }
    ++written_;
    return std::nullopt;
}

void FrameFileSink::keep(sequence::FrameRecord record) {
    std::lock_guard lock(recordsMutex_);
    records_.push_back(std::move(record));
}

std::optional<TimedStep> FrameFileSink::firstWrite() const {
    std::lock_guard lock(recordsMutex_);
    return firstWrite_;
}

std::vector<sequence::FrameRecord> FrameFileSink::records() const {
    std::lock_guard lock(recordsMutex_);
    std::vector<sequence::FrameRecord> sorted = records_;
    std::sort(sorted.begin(), sorted.end(), [](const sequence::FrameRecord& a, const sequence::FrameRecord& b) { return a.frame < b.frame; });
    return sorted;
}

}  // namespace versor::render::detail
