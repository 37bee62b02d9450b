// Fuzz target: a golden image, as `versor check` reads one from a pull
// request's golden folder and compares it with a rendered frame. The input is
// the golden's bytes under a .png name (OpenImageIO picks the reader by the
// extension and tries the others when that one fails, as for a file); the
// frame is a fixed 16x16 RGB image, the size of some seeds, so inputs of its
// size and channels reach the comparison of pixels.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "versor/regression/image_compare.hpp"

namespace {
std::vector<unsigned char> frame;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // One thread: the machine's cores run the fuzzer, and findings reproduce.
    OIIO::attribute("threads", 1);
    OIIO::ImageBuf image(OIIO::ImageSpec(16, 16, 3, OIIO::TypeDesc::UINT8));
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const float pixel[3] = {float(x) / 15, float(y) / 15, 0.5f};
            image.setpixel(x, y, pixel);
        }
    OIIO::Filesystem::IOVecOutput bytes(frame);
    image.set_write_ioproxy(&bytes);
    if (!image.write("frame.png")) std::abort();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace regression = versor::regression;
    const regression::Tolerances tolerances;
    const regression::Comparison c =
        regression::compareImageBytes(std::span(data, size), "golden.png", frame, "frame.png", tolerances);
    (void)regression::describe(c, tolerances);
    return 0;
}
