#include "versor/scene/diagnostics.hpp"

#include <ostream>

namespace versor::scene {

std::string format(const Diagnostic& d) {
    std::string out = d.where.file.empty() ? "<scene>" : d.where.file;
    if (d.where.line > 0) {
        out += ":" + std::to_string(d.where.line);
        if (d.where.column > 0) out += ":" + std::to_string(d.where.column);
    }
    out += d.severity == Severity::Error ? ": error: " : ": warning: ";
    if (!d.path.empty()) out += d.path + ": ";
    return out + d.message;
}

void Diagnostics::error(SourceLocation where, std::string path, std::string message) {
    items_.push_back({Severity::Error, std::move(where), std::move(path), std::move(message)});
    ++errorCount_;
}

void Diagnostics::warning(SourceLocation where, std::string path, std::string message) {
    items_.push_back({Severity::Warning, std::move(where), std::move(path), std::move(message)});
}

void Diagnostics::print(std::ostream& out) const {
    for (const Diagnostic& d : items_) out << format(d) << '\n';
}

}  // namespace versor::scene
