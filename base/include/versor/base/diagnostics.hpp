#pragma once
// Messages about bad input, each pointing at a file, line and column.
//
// Loading a scene collects every error and warning it finds instead of
// stopping at the first, so a user fixes a file in one pass.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace versor::base {

struct SourceLocation {
    std::string file;
    std::uint32_t line = 0;    ///< 1-based; 0 when unknown
    std::uint32_t column = 0;  ///< 1-based; 0 when unknown
};

enum class Severity { Error, Warning };

struct Diagnostic {
    Severity severity = Severity::Error;
    SourceLocation where;
    std::string path;     ///< key path in the scene, e.g. "object[2].keys[3].angle"
    std::string message;  ///< what was found and what was expected
};

/// "file:line:column: error: path: message", the form compilers use, so
/// editors and CI logs link it to the place.
std::string format(const Diagnostic& d);

class Diagnostics {
public:
    void error(SourceLocation where, std::string path, std::string message);
    void warning(SourceLocation where, std::string path, std::string message);

    /// Messages kept; past this a file's further messages are only counted,
    /// so a hostile file cannot make the list grow without bound.
    static constexpr std::size_t kMaxKept = 1000;

    bool hasErrors() const { return errorCount_ > 0; }
    std::size_t errorCount() const { return errorCount_; }
    const std::vector<Diagnostic>& all() const { return items_; }
    /// Every message, one a line, in the order found.
    void print(std::ostream& out) const;
    /// The first error kept; where every message was dropped past kMaxKept,
    /// one naming `file` and the count, which is all that is known.
    /// Contract: hasErrors().
    Diagnostic firstError(const std::string& file) const;
    /// "FILE: 3 errors", the line that ends a failed load's messages.
    std::string errorSummary(const std::string& file) const;

private:
    void add(Diagnostic d);

    std::vector<Diagnostic> items_;
    std::size_t errorCount_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace versor::base
