#include "backend_option.hpp"

#include <cstdlib>

#include "versor/base/file_access.hpp"

namespace versor::cli {

void addBackendOption(CLI::App& command, std::string& backend) {
    std::string help = "GL backend: ";
    for (std::size_t i = 0; i < render::kBackends.size(); ++i) {
        const auto& row = render::kBackends[i];
        if (i) help += i + 1 == render::kBackends.size() ? " or " : ", ";
        help.append(row.name);
        if (!row.description.empty()) help.append(" (").append(row.description).append(")");
    }
    help += "; default $VERSOR_BACKEND, else " + std::string(render::nameOf(render::Backend::Auto)) + ". This build has: ";
    command.add_option("--backend", backend, help + render::builtBackends());
}

base::Result<render::Backend> chooseBackend(const std::string& option) {
    const char* environment = std::getenv("VERSOR_BACKEND");
    const bool fromOption = !option.empty();
    const std::string name = fromOption ? option : environment && *environment ? environment : std::string(render::nameOf(render::Backend::Auto));
    if (const auto backend = render::parseBackend(name)) return *backend;
    return base::Error::badInput(std::string(fromOption ? "--backend" : "VERSOR_BACKEND") + ": unknown backend \"" +
                                 base::printable(name, 40) + "\"; expected " + render::kBackendNames);
}

}  // namespace versor::cli
