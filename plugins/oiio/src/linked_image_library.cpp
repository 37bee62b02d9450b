// imageLibrary() for programs that link OpenImageIO (versor::oiio): the
// functions are already here, so there is nothing to load.
#include "image_functions.hpp"
#include "versor/image/image_library.hpp"

namespace versor::image {

const ImageLibrary& imageLibrary() { return oiio::linkedImageLibrary(); }

void startLoadingImageLibrary() {}

}  // namespace versor::image
