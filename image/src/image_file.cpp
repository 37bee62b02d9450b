#include "versor/image/image_file.hpp"

#include <algorithm>
#include <filesystem>

#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"
#include "versor/base/file_access.hpp"

namespace versor::image {

namespace fs = std::filesystem;

std::string ImageFile::textValue(std::string_view name) const {
    for (const auto& [key, value] : text)
        if (key == name) return value;
    // Formats that keep only their own fields hold versor's in ImageDescription
    // as "versor:frame=N;versor:stamp=..." (imaging's encode); TGA reads its
    // comment back as 80-byte lines joined by newlines, which are dropped.
    if (name.substr(0, 7) != "versor:") return "";
    std::string described;
    for (const auto& [key, value] : text)
        if (key == "ImageDescription") described = value;
    std::erase(described, '\n');
    for (std::size_t start = 0; start < described.size();) {
        const std::size_t end = std::min(described.find(';', start), described.size());
        const std::string_view field = std::string_view(described).substr(start, end - start);
        if (field.size() > name.size() && field.substr(0, name.size()) == name && field[name.size()] == '=')
            return std::string(field.substr(name.size() + 1));
        start = end + 1;
    }
    return "";
}

namespace {
constexpr std::size_t kShownPathBytes = kShownImagePathBytes;

base::Result<std::string> readBytes(const std::string& path, FinalSymlink symlinks) {
    std::error_code ec;
    if (symlinks == FinalSymlink::Refuse) {
        if (fs::is_symlink(fs::symlink_status(path, ec)))
            return base::Error::badInput(base::printable(path, kShownPathBytes) +
                                         " is a symlink; versor reads only the file itself there");
        return base::readWholeFile(path, kMaxImageFileBytes);
    }
    const fs::path real = fs::canonical(path, ec);
    if (ec) return base::Error::badInput("cannot read " + base::printable(path, kShownPathBytes) + ": " + ec.message());
    return base::readWholeFile(real, kMaxImageFileBytes);
}

}  // namespace

base::Result<ImageFile> readImageFile(const std::string& path, FinalSymlink symlinks, ImageContent content) {
    if (const base::Result<std::string> extension = readerExtension(path); !extension) return extension.error();
    const base::Result<std::string> bytes = readBytes(path, symlinks);
    if (!bytes) return bytes.error();
    return decodeImageFile(*bytes, path, content);
}

base::Result<ImageFile> decodeImageFile(std::string_view bytes, const std::string& path, ImageContent content) {
    // PNG here, everything else through the image library (which loads it).
    const base::Result<std::string> extension = readerExtension(path);
    if (!extension) return extension.error();
    if (isPngExtension(*extension)) return decodePng(bytes, path, content);
    return image::imageLibrary().decode(bytes, path, content);
}

}  // namespace versor::image
