#include "versor/render/image_file.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <memory>

#include "versor/imaging/image_library.hpp"
#include "versor/scene/file_access.hpp"
#include "versor/scene/loader.hpp"

namespace versor::render {

namespace fs = std::filesystem;

std::string ImageFile::textValue(std::string_view name) const {
    for (const auto& [key, value] : text)
        if (key == name) return value;
    return "";
}

namespace {
constexpr std::size_t kShownPathBytes = 4096;

std::optional<std::string> readBytes(const std::string& path, FinalSymlink symlinks, std::string& error) {
    std::error_code ec;
    if (symlinks == FinalSymlink::Refuse) {
        if (fs::is_symlink(fs::symlink_status(path, ec))) {
            error = scene::printable(path, kShownPathBytes) + " is a symlink; versor reads only the file itself there";
            return std::nullopt;
        }
        return scene::readWholeFile(path, kMaxImageFileBytes, error);
    }
    const fs::path real = fs::canonical(path, ec);
    if (ec) {
        error = "cannot read " + scene::printable(path, kShownPathBytes) + ": " + ec.message();
        return std::nullopt;
    }
    return scene::readWholeFile(real, kMaxImageFileBytes, error);
}

// The extension of `path` in lower case, without its dot, which names the
// reader; empty, with `error` set, when there is none.
std::string readerExtension(const std::string& path, std::string& error) {
    std::string extension = fs::path(path).extension().string();
    if (extension.size() < 2) {
        error = "cannot read " + scene::printable(path, kShownPathBytes) + ": without a file extension its image format is unknown";
        return "";
    }
    extension.erase(0, 1);
    std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return extension;
}
}  // namespace

std::optional<ImageFile> readImageFile(const std::string& path, FinalSymlink symlinks, ImageContent content,
                                       std::string& error) {
    if (readerExtension(path, error).empty()) return std::nullopt;
    const std::optional<std::string> bytes = readBytes(path, symlinks, error);
    if (!bytes) return std::nullopt;
    return decodeImageFile(*bytes, path, content, error);
}

std::optional<ImageFile> decodeImageFile(std::string_view bytes, const std::string& path, ImageContent content,
                                         std::string& error) {
    return imaging::imageLibrary().decode(bytes, path, content, error);
}

}  // namespace versor::render
