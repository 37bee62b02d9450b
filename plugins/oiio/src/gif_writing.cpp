// Animated GIF with OpenImageIO: each frame a subimage appended to the file
// (pictures' GIF preview calls this through the image library).
//
// OpenImageIO's GIF writer takes a frame's delay as int(100 / FramesPerSecond),
// truncated, from the attribute read as a float; given the rational
// 100/delay, that is exactly `delayHundredths`. Without a rational it writes
// 1 frame a second.
#include <OpenImageIO/imageio.h>

#include <memory>

#include "image_functions.hpp"
#include "library_text.hpp"

// The writer the table hands out as an opaque pointer (image_library.hpp).
struct versor::image::GifWriter {
    std::string path;
    OIIO::ImageSpec spec;
    std::unique_ptr<OIIO::ImageOutput> out;
    bool started = false;  ///< the file is open: its first frame is in
};

namespace versor::oiio::detail {

using image::GifWriter;

base::Result<GifWriter*> openGif(const std::string& path, int width, int height, int delayHundredths) {
    auto gif = std::make_unique<GifWriter>();
    gif->path = path;
    gif->spec = OIIO::ImageSpec(width, height, 3, OIIO::TypeDesc::UINT8);
    const int rational[2] = {100, delayHundredths};
    gif->spec.attribute("FramesPerSecond", OIIO::TypeRational, rational);
    gif->spec.attribute("oiio:LoopCount", 0);  // loop for ever
    gif->out = OIIO::ImageOutput::create("gif");
    if (!gif->out) return base::Error::system("OpenImageIO has no GIF writer: " + detail::libraryText(OIIO::geterror()));
    return gif.release();
}

base::Status appendGifFrame(GifWriter* gif, const std::uint8_t* rgb) {
    // The first frame opens the file; each later one appends a subimage.
    const bool opened = gif->started ? gif->out->open(gif->path, gif->spec, OIIO::ImageOutput::AppendSubimage)
                                     : gif->out->open(gif->path, gif->spec);
    gif->started = gif->started || opened;
    if (!opened || !gif->out->write_image(OIIO::TypeDesc::UINT8, rgb))
        return base::Error::system("cannot write the GIF: " + detail::libraryText(gif->out->geterror()));
    return {};
}

base::Status closeGif(GifWriter* gif) {
    const std::unique_ptr<GifWriter> owned(gif);
    if (!gif->started) return {};
    if (gif->out->close()) return {};
    return base::Error::system("cannot write the GIF " + gif->path + ": " + detail::libraryText(gif->out->geterror()));
}

}  // namespace versor::oiio::detail
