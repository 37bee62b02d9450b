// The one symbol versor-imaging.so exports: the table of its functions, with
// the version of versor it was built with, so the command never calls into a
// plugin of another version (whose types may differ).
#include "versor/image/image_library.hpp"
#include "versor/image/image_plugin.hpp"
#include "image_functions.hpp"

extern "C" __attribute__((visibility("default"))) const versor::image::detail::PluginEntry* versor_image_library_v2() {
    static const versor::image::detail::PluginEntry entry{VERSOR_VERSION, sizeof(versor::image::ImageLibrary),
                                                            &versor::oiio::linkedImageLibrary()};
    return &entry;
}
