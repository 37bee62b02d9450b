#include "backend_option.hpp"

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

}  // namespace versor::cli
