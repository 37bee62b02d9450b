#pragma once
// What the command and its image plugin agree on: the symbol's name and what it returns.
#include <cstddef>

#include "versor/image/image_library.hpp"

namespace versor::image::detail {

// v2: the table's functions return base::Result and base::Status; a v1
// plugin (optional messages and string& errors) is refused by its name.
inline constexpr const char* kPluginSymbol = "versor_image_library_v2";

struct PluginEntry {
    const char* version;     ///< VERSOR_VERSION of the build that made the plugin
    std::size_t tableBytes;  ///< sizeof(ImageLibrary) there
    const ImageLibrary* table;
};

}  // namespace versor::image::detail

/// The plugin's entry point, looked up by kPluginSymbol.
extern "C" const versor::image::detail::PluginEntry* versor_image_library_v2();
