#pragma once
#include <string_view>

namespace versor::cli {

/// The built-in demo scene: scenes/demo.toml, compiled into the binary.
std::string_view demoSceneText();

}  // namespace versor::cli
