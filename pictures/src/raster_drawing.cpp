#include "versor/imaging/image_library.hpp"
#include "versor/pictures/raster.hpp"

namespace versor::pictures {

std::optional<render::Image> rasterize(const Drawing& drawing, const std::string& fontPath, std::string& error) {
    return imaging::imageLibrary().rasterize(drawing, fontPath, error);
}

}  // namespace versor::pictures
