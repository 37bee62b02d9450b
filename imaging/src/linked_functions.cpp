#include "image_functions.hpp"

namespace versor::imaging {

const ImageLibrary& linkedImageLibrary() {
    static const ImageLibrary table{detail::writerProblem, detail::encode,         detail::decode,
                                    detail::rasterize,     detail::textWidth,      detail::drawLabels,
                                    detail::openGif,       detail::appendGifFrame, detail::closeGif};
    return table;
}

}  // namespace versor::imaging
