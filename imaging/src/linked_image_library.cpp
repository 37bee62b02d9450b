// imageLibrary() for programs that link OpenImageIO (versor::imaging): the
// functions are already here, so there is nothing to load.
#include "versor/imaging/image_library.hpp"

namespace versor::imaging {

const ImageLibrary& imageLibrary() { return linkedImageLibrary(); }

void startLoadingImageLibrary() {}

}  // namespace versor::imaging
