// Fuzz target: a render manifest (versor-manifest-K-of-N.json), as `versor
// verify` reads one from a folder anyone may have written: parsed, every
// field checked, and what it holds used as verify uses it.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "versor/render/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace render = versor::render;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::string error;
    const auto manifest = render::parseManifest(text, "versor-manifest-0-of-1.json", error);
    if (!manifest) return 0;
    // What verify does with one: its stamp, its names, and writing it again.
    (void)render::RenderStamp::parse(manifest->stamp);
    (void)versor::scene::frameListText(manifest->sequence);
    (void)render::manifestText(*manifest);
    return 0;
}
