#pragma once
// --backend auto|egl|egl-device|osmesa, shared by the commands that draw (render,
// check). VERSOR_BACKEND gives a default for every run; the option wins.
#include <CLI/CLI.hpp>
#include <string>

#include "versor/base/result.hpp"
#include "versor/render/gl_context.hpp"

namespace versor::cli {

void addBackendOption(CLI::App& command, std::string& backend);

/// The backend the option (or else VERSOR_BACKEND, or else auto) names.
/// Fails (bad input) with a message naming the accepted values for an
/// unknown name.
base::Result<render::Backend> chooseBackend(const std::string& option);

}  // namespace versor::cli
