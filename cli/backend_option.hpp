#pragma once
// --backend auto|egl|egl-device|osmesa, shared by the commands that draw (render,
// check). VERSOR_BACKEND gives a default for every run; the option wins.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "versor/render/gl_context.hpp"

namespace versor::cli {

void addBackendOption(CLI::App& command, std::string& backend);

/// The backend the option (or else VERSOR_BACKEND, or else auto) names.
/// Empty, with `error` set to a message naming the accepted values, for an
/// unknown name.
std::optional<render::Backend> chooseBackend(const std::string& option, std::string& error);

}  // namespace versor::cli
