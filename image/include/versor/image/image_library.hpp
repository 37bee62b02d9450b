#pragma once
// Everything versor asks of OpenImageIO, as one table of functions: every
// image format but PNG, which versor::image reads and writes itself
// (png_codec.hpp), and the text drawing of sheets and plots.
//
// Debian's OpenImageIO pulls in some 270 shared libraries (OpenCV, GDAL,
// FFmpeg, ...) that take longer to load than most of versor's commands take
// to run. So no code outside plugins/oiio/ includes an OpenImageIO header: it
// calls these functions instead, through imageLibrary(), and the table comes
// from one of two places, chosen when a program is linked:
//
// - the `versor` command loads it from its plugin (versor-imaging.so, beside
//   the command in ../<libdir>/versor/) with dlopen, the first time a command
//   needs one of its functions, or earlier on a background thread when a
//   command knows it will (startLoadingImageLibrary: `render` and `check` of
//   frames that are not PNG overlap the loading with reading the scene,
//   starting the GL and drawing the first frames);
// - every other program that links versor::image (the tests, a project
//   using the installed libraries) has the same functions linked in
//   (versor::oiio), and imageLibrary() simply returns them.
//
// The functions keep the contracts of the public ones that call them
// (image::writeImageFile, image::decodeImageFile, pictures::rasterize,
// pictures::makeSheet), which document them.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/image/drawing.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/image/image.hpp"
#include "versor/image/image_file.hpp"

namespace versor::image {

/// Text drawn onto a picture: centred on x, its baseline y pixels from the top.
struct Label {
    int x = 0, y = 0;
    std::string text;
};

/// An animated GIF being written (gif_writing.cpp); only the library sees inside.
struct GifWriter;

struct ImageLibrary {
    /// Whether files named like `extension` can be written (with alpha); bad input when not.
    base::Status (*canWrite)(const std::string& extension, bool alpha);
    /// `image` encoded in the format `path`'s extension names; a failure of
    /// the system names `path`.
    base::Result<std::vector<unsigned char>> (*encode)(const std::string& path, const image::Image& image,
                                                       const image::FrameMetadata& metadata,
                                                       const image::EncodeOptions& options);
    /// The bytes of an image file decoded; `path` names it and its extension
    /// picks the reader. Bad input when they are no image it can decode.
    base::Result<image::ImageFile> (*decode)(std::string_view bytes, const std::string& path, image::ImageContent content);
    /// A drawing in pixels (pictures/raster.hpp); a failure of the system names the font or the filter.
    base::Result<image::Image> (*rasterize)(const image::Drawing& drawing, const std::string& font);
    /// How wide `text` is in pixels at `size` in `font`, or -1 when the font cannot say.
    int (*textWidth)(const std::string& text, int size, const std::string& font);
    /// `labels` drawn onto the opaque `image` in `colour` (0..1 RGB) at `size`;
    /// a failure of the system names the font.
    base::Status (*drawLabels)(image::Image& image, const std::vector<Label>& labels, int size,
                               const std::array<float, 3>& colour, const std::string& font);
    /// A GIF of `width`x`height` frames shown `delayHundredths`/100 s each, to
    /// be written to `path`, looping for ever; a failure of the system when
    /// there is no GIF writer. closeGif frees it, whatever happened in between.
    base::Result<GifWriter*> (*openGif)(const std::string& path, int width, int height, int delayHundredths);
    /// One more frame, `width`x`height` RGB bytes, top row first.
    base::Status (*appendGifFrame)(GifWriter* gif, const std::uint8_t* rgb);
    /// Finishes the file (when any frame was written) and frees `gif`.
    base::Status (*closeGif)(GifWriter* gif);
};

/// The table. In the versor command the first call waits for the plugin to
/// load; a plugin that is missing, broken or from another version of versor
/// throws base::SystemFailure naming the file and what to install (exit 3).
const ImageLibrary& imageLibrary();

/// Starts loading the table on a background thread and returns at once; a
/// program that links the functions has nothing to load. Errors wait for
/// imageLibrary().
void startLoadingImageLibrary();


}  // namespace versor::image
