#include "versor/sequence/frame_inspection.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include "versor/base/content_hash.hpp"
#include "versor/image/image_file.hpp"
#include "versor/base/file_access.hpp"

namespace versor::sequence {

namespace fs = std::filesystem;

bool formatHoldsStamp(const std::string& extension) {
    std::string e = extension;
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* holds : {".png", ".exr", ".tif", ".tiff", ".jpg", ".jpeg", ".tga"})
        if (e == holds) return true;
    return false;
}

int decodedChannels(const std::string& extension, int channels) {
    std::string e = extension;
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e == ".gif" ? 4 : channels;
}

void takeStampFromRecord(FrameOnDisk& disk, const std::string& extension, std::int64_t frame, const std::string& fileName,
                         const std::vector<FrameRecord>& records, const std::string& recordedStamp) {
    if (!disk.whole() || disk.stamp || formatHoldsStamp(extension)) return;
    const auto it = std::lower_bound(records.begin(), records.end(), frame,
                                     [](const FrameRecord& r, std::int64_t f) { return r.frame < f; });
    if (it == records.end() || it->frame != frame || it->fileName != fileName || it->bytes != disk.bytes || it->hash != disk.hash)
        return;
    disk.stamp = RenderStamp::parse(recordedStamp);
    disk.frameAttribute = std::to_string(frame);
}

FrameOnDisk inspectFrame(const std::string& path) {
    FrameOnDisk disk;
    std::error_code ec;
    const fs::file_status status = fs::symlink_status(path, ec);
    disk.exists = !ec && fs::exists(status);
    if (!disk.exists) {
        disk.problem = base::printable(path, 4096) + " is missing";
        return disk;
    }
    if (fs::is_symlink(status)) {
        disk.problem = base::printable(path, 4096) + " is a symlink, not a frame";
        return disk;
    }
    const auto bytes = base::readWholeFile(path, image::kMaxImageFileBytes);
    if (!bytes) {
        disk.problem = bytes.error().message;
        return disk;
    }
    disk.bytes = bytes->size();
    disk.hash = base::hashBytes(*bytes);
    const auto image = image::decodeImageFile(*bytes, path, image::ImageContent::Verify);
    if (!image) {
        disk.problem = image.error().message;
        return disk;
    }
    disk.width = image->width;
    disk.height = image->height;
    disk.channels = image->channels;
    disk.stamp = RenderStamp::parse(image->textValue(kStampAttribute));
    disk.frameAttribute = image->textValue("versor:frame");
    return disk;
}

std::optional<std::string> frameMismatch(const FrameOnDisk& disk, std::int64_t frame, const RenderStamp& expected,
                                         int width, int height, int channels) {
    if (!disk.whole()) return std::string(disk.exists ? "damaged" : "missing");
    if (auto stale = staleReason(expected, disk.stamp)) return stale;
    if (disk.frameAttribute != std::to_string(frame)) return std::string("another frame's file");
    if (disk.width != width || disk.height != height || disk.channels != channels) return std::string("damaged");
    return std::nullopt;
}

}  // namespace versor::sequence
