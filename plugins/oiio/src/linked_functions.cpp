#include "image_functions.hpp"

namespace versor::oiio {

const image::ImageLibrary& linkedImageLibrary() {
    static const image::ImageLibrary table{detail::canWrite,      detail::encode,         detail::decode,
                                    detail::rasterize,     detail::textWidth,      detail::drawLabels,
                                    detail::openGif,       detail::appendGifFrame, detail::closeGif};
    return table;
}

}  // namespace versor::oiio
