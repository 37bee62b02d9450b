// Fuzz target: a golden folder's record (versor-goldens.txt), as `versor
// check` reads one from a pull request: parsed, every line checked, and a
// manifest it accepts written again and read back as the same one.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "versor/regression/golden_manifest.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto manifest = regression::parseGoldenManifest(text, "versor-goldens.txt");
    if (!manifest) return 0;
    // What --update writes from it must read back whole and the same.
    const std::string again = regression::goldenManifestText(*manifest);
    const auto back = regression::parseGoldenManifest(again, "versor-goldens.txt");
    if (!back || regression::goldenManifestText(*back) != again) __builtin_trap();
    return 0;
}
