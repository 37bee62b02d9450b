#pragma once
// Checks for a single picture file a command writes (-o of plot and sheet),
// made before any work so a bad path costs nothing.
#include <initializer_list>
#include <optional>
#include <string>

namespace versor::cli {

/// The lower-case extension of `path` with its dot (".svg"), or "".
std::string lowerExtension(const std::string& path);

/// Why `path` cannot be written as one of `extensions` (lower case, with the
/// dot): another extension, or a folder that does not exist. Nothing when
/// it can.
std::optional<std::string> outputFileProblem(const std::string& path, std::initializer_list<const char*> extensions);

}  // namespace versor::cli
