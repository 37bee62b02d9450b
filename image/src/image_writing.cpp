#include "versor/image/image_writing.hpp"

#include <string>

#include "versor/base/content_hash.hpp"
#include "versor/base/safe_files.hpp"
#include "versor/image/image_file.hpp"
#include "versor/image/image_library.hpp"

namespace versor::image {

std::optional<std::string> writerProblem(const std::string& extension, bool alpha) {
    return image::imageLibrary().writerProblem(extension, alpha);
}

std::optional<std::string> writeImageFile(const std::string& path, const Image& image, const FrameMetadata& metadata,
                                          const EncodeOptions& options, WrittenFile* written) {
    std::vector<unsigned char> bytes;
    if (auto problem = image::imageLibrary().encode(path, image, metadata, options, bytes)) return problem;
    const std::string_view file(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (written) *written = {file.size(), base::hashBytes(file)};
    return base::failureMessage(base::replaceFile(path, file));
}

bool isCompleteFrame(const std::string& path, int width, int height, int channels) {
    // A symlink or anything not a regular file under a frame's name is not
    // a frame: it is drawn again, and the rename replaces it.
    std::string error;
    const auto image = readImageFile(path, FinalSymlink::Refuse, ImageContent::Verify, error);
    return image && image->width == width && image->height == height && image->channels == channels;
}

}  // namespace versor::image
