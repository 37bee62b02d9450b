#include "output_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "versor/base/file_access.hpp"

namespace versor::cli {

namespace fs = std::filesystem;

std::string lowerExtension(const std::string& path) {
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}

std::optional<std::string> outputFileProblem(const std::string& path, std::initializer_list<const char*> extensions) {
    const std::string extension = lowerExtension(path);
    if (std::find_if(extensions.begin(), extensions.end(), [&](const char* e) { return extension == e; }) == extensions.end()) {
        std::string allowed;
        for (const char* e : extensions) allowed += std::string(allowed.empty() ? "" : " or ") + e;
        return "expected a file name ending in " + allowed +
               (extension.empty() ? std::string(", found none") : ", found \"" + base::printable(extension) + "\"");
    }
    const fs::path folder = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return "the folder " + base::printable(folder.string(), 4096) + " does not exist";
    if (fs::is_directory(path, ec)) return "is a folder";
    return std::nullopt;
}

}  // namespace versor::cli
