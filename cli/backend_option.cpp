#include "backend_option.hpp"

#include <cstdlib>

#include "versor/base/file_access.hpp"

namespace versor::cli {

void addBackendOption(CLI::App& command, std::string& backend) {
    command.add_option("--backend", backend,
                       std::string("GL backend: auto (a GPU through EGL, else EGL surfaceless, else OSMesa), egl, "
                                   "egl-device (a GPU or a failure) or osmesa; default $VERSOR_BACKEND, else auto. "
                                   "This build has: ") +
                           render::builtBackends());
}

std::optional<render::Backend> chooseBackend(const std::string& option, std::string& error) {
    const char* environment = std::getenv("VERSOR_BACKEND");
    const bool fromOption = !option.empty();
    const std::string name = fromOption ? option : environment && *environment ? environment : "auto";
    if (const auto backend = render::parseBackend(name)) return backend;
    error = std::string(fromOption ? "--backend" : "VERSOR_BACKEND") + ": unknown backend \"" + base::printable(name, 40) +
            "\"; expected " + render::kBackendNames;
    return std::nullopt;
}

}  // namespace versor::cli
