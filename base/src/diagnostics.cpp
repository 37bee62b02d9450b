#include "versor/base/diagnostics.hpp"

#include <algorithm>
#include <ostream>

namespace versor::base {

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
    ++errorCount_;
    add({Severity::Error, std::move(where), std::move(path), std::move(message)});
}

void Diagnostics::warning(SourceLocation where, std::string path, std::string message) {
    add({Severity::Warning, std::move(where), std::move(path), std::move(message)});
}

void Diagnostics::add(Diagnostic d) {
    if (items_.size() < kMaxKept) items_.push_back(std::move(d));
    else ++dropped_;
}

void Diagnostics::print(std::ostream& out) const {
    for (const Diagnostic& d : items_) out << format(d) << '\n';
    if (dropped_ > 0)
        out << (items_.back().where.file.empty() ? "<scene>" : items_.back().where.file) << ": " << dropped_
            << " more errors and warnings not shown\n";
}

Diagnostic Diagnostics::firstError(const std::string& file) const {
    const auto first = std::find_if(items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::Error; });
    if (first != items_.end()) return *first;
    Diagnostic counted;
    counted.where.file = file;
    counted.message = std::to_string(errorCount_) + " errors";
    return counted;
}

std::string Diagnostics::errorSummary(const std::string& file) const {
    return file + ": " + std::to_string(errorCount_) + (errorCount_ == 1 ? " error" : " errors");
}

}  // namespace versor::base
