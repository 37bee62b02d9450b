// The one symbol versor-imaging.so exports: the table of its functions, with
// the version of versor it was built with, so the command never calls into a
// plugin of another version (whose types may differ).
#include "versor/imaging/image_library.hpp"
#include "plugin_abi.hpp"

extern "C" __attribute__((visibility("default"))) const versor::imaging::detail::PluginEntry* versor_image_library_v1() {
    static const versor::imaging::detail::PluginEntry entry{VERSOR_VERSION, sizeof(versor::imaging::ImageLibrary),
                                                            &versor::imaging::linkedImageLibrary()};
    return &entry;
}
