#include "versor/image/image_writing.hpp"

#include <string>

#include "versor/base/content_hash.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/image/image_file.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"

namespace versor::image {

namespace {
// Whether `path` names a PNG file, which versor encodes itself.
bool namesPng(const std::string& path) {
    const base::Result<std::string> extension = readerExtension(path);
    return extension && isPngExtension(*extension);
}
}  // namespace

base::Status canWrite(const std::string& extension, bool alpha) {
    if (namesPng("probe" + extension)) return {};  // RGB and RGBA, written here
    return image::imageLibrary().canWrite(extension, alpha);
}

base::Status writeImageFile(const std::string& path, const Image& image, const FrameMetadata& metadata,
                            const EncodeOptions& options, WrittenFile* written) {
    const base::Result<std::vector<unsigned char>> bytes =
        namesPng(path) ? encodePng(path, image, metadata, options) : image::imageLibrary().encode(path, image, metadata, options);
    if (!bytes) return bytes.error();
    const std::string_view file(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    if (written) *written = {file.size(), base::hashBytes(file)};
    return base::replaceFile(path, file);
}

bool isCompleteFrame(const std::string& path, int width, int height, int channels) {
    // A symlink or anything not a regular file under a frame's name is not
    // a frame: it is drawn again, and the rename replaces it.
    const auto image = readImageFile(path, FinalSymlink::Refuse, ImageContent::Verify);
    return image && image->width == width && image->height == height && image->channels == channels;
}

}  // namespace versor::image
