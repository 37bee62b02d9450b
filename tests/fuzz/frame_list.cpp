// Fuzz target: a frame list ("3,7-9,0-99:5"), as every `--frames` option,
// a manifest's "sequence" and "frames", a scene's [check] frames and a
// region's "frames" read one. The first byte chooses the scene's frame
// count; the rest is the list. Every list that passes is checked against the
// grammar's contract: frames sorted, each once, inside the scene; the ranges
// disjoint and apart, holding the same frames; written out and read back the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "versor/sequence/frames.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    // 1 to 254 frames, 65,536 (long stepped lists stay cheap to expand), or
    // every frame a scene may have (the bound on frame numbers itself).
    const std::int64_t frameCount = data[0] == 255   ? sequence::kLargestFrameNumber + 1
                                    : data[0] == 254 ? 65536
                                                     : std::int64_t(data[0]) + 1;
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    // The same list where no scene bounds it (a sheet's folder of frames, a
    // region's frames): it names the same frames; the scene's list fails when
    // the list is bad or names a frame past the scene's end, and also when a
    // stepped range is written to end past it ("0-65537:3" in 65,536 frames),
    // though its step stops inside.
    const auto unbounded = sequence::parseFrameList(text);
    if (text.empty() && unbounded) std::abort();  // an empty list names no frame
    const auto ranges = sequence::selectFrameRanges(text, frameCount);
    if (!text.empty() && ranges) {  // an empty list is every frame of the scene
        if (!unbounded || *ranges != *unbounded) std::abort();
        if (!unbounded->empty() && unbounded->back().last >= frameCount) std::abort();
    }
    if (!ranges) return 0;
    for (std::size_t i = 0; i < ranges->size(); ++i) {
        const sequence::FrameRange& r = (*ranges)[i];
        if (r.first < 0 || r.last < r.first || r.last >= frameCount) std::abort();
        if (i > 0 && r.first <= (*ranges)[i - 1].last + 1) std::abort();  // overlapping or touching
    }
    const std::string written = sequence::rangeListText(*ranges);
    // The frames themselves only for lists of a few thousand, so that one
    // input costs microseconds and the fuzzer keeps exploring.
    if (sequence::framesInRanges(*ranges) <= 4096) {
        const auto frames = sequence::selectFrameList(text, frameCount);
        if (!frames || *frames != sequence::framesOfRanges(*ranges)) std::abort();
        if (std::int64_t(frames->size()) != sequence::framesInRanges(*ranges)) std::abort();
        if (sequence::rangesOfFrames(*frames) != *ranges) std::abort();
        if (written != sequence::frameListText(*frames)) std::abort();
    }
    if (!written.empty()) {
        const auto again = sequence::selectFrameRanges(written, frameCount);
        if (!again || *again != *ranges) std::abort();
    }
    return 0;
}
