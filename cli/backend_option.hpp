#pragma once
// --backend auto|egl|egl-device|osmesa, shared by the commands that draw (render,
// check). VERSOR_BACKEND gives a default for every run; the option wins.
#include <CLI/CLI.hpp>
#include <string>

#include "versor/base/result.hpp"
#include "versor/render/gl_context.hpp"

namespace versor::cli {

void addBackendOption(CLI::App& command, std::string& backend);
using render::chooseBackend;  // the option's value, else VERSOR_BACKEND, else auto

}  // namespace versor::cli
