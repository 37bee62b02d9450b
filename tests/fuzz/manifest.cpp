// Fuzz target: a render manifest (versor-manifest-K-of-N.json), as `versor
// verify` reads one from a folder anyone may have written: parsed, every
// field checked, and what it holds used as verify uses it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "versor/sequence/manifest.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto manifest = sequence::parseManifest(text, "versor-manifest-0-of-1.json");
    if (!manifest) return 0;
    // What verify does with one: its stamp, its names, and writing it again.
    (void)sequence::RenderStamp::parse(manifest->stamp);
    (void)versor::sequence::rangeListText(manifest->sequence);
    // Its frame lists are ranges as selectFrameRanges makes them: sorted, apart, within the frames a scene may have.
    for (const auto* ranges : {&manifest->sequence, &manifest->frames})
        for (std::size_t i = 0; i < ranges->size(); ++i) {
            const versor::sequence::FrameRange& r = (*ranges)[i];
            if (r.first < 0 || r.last < r.first || r.last > versor::sequence::kLargestFrameNumber) std::abort();
            if (i > 0 && r.first <= (*ranges)[i - 1].last + 1) std::abort();
        }
    // A recorded frame count bounds the sequence.
    if (manifest->frameCount > 0 && !manifest->sequence.empty() && manifest->sequence.back().last >= manifest->frameCount) std::abort();
    for (const sequence::FrameRecord& r : manifest->files)
        if (!versor::sequence::rangesContain(manifest->frames, r.frame)) std::abort();
    (void)sequence::manifestText(*manifest);
    return 0;
}
