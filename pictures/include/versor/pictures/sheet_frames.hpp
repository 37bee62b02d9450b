#pragma once
// Where a contact sheet's frames come from: image files in a folder (a
// render's output), or a scene drawn in memory.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "versor/pictures/contact_sheet.hpp"
#include "versor/sequence/frames.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/scene/scene.hpp"

namespace versor::pictures {

/// An image file of a folder, with the frame number its name ends in.
struct FrameFile {
    std::filesystem::path path;
    std::optional<std::int64_t> frame;  ///< the last run of digits in its name, when it has one
};

/// The regular files of `folder` whose extension names an image format
/// versor reads (.png, .tif, .tiff, .exr, .jpg, .jpeg, .tga, .webp), by
/// frame number and then by name; only those whose number lies in `frames`
/// (sorted, disjoint ranges) when it is given (files without a number then
/// left out). A System error when the folder cannot be listed.
base::Result<std::vector<FrameFile>> listFrameFiles(const std::filesystem::path& folder,
                                                    const std::optional<std::vector<sequence::FrameRange>>& frames);

/// Decodes a frame file as a tile, its time from the `versor:time` versor
/// writes into frames. The reading's error, naming the file, when it is not
/// an image.
base::Result<SheetTile> readFrameFile(const FrameFile& file);

/// Draws `frames` of `scene` with a GL context of its own. Throws
/// base::UnsupportedRequest and base::SystemFailure as FrameRenderer does.
std::vector<SheetTile> renderFrames(const scene::Scene& scene, const std::vector<std::int64_t>& frames,
                                    render::Backend backend = render::Backend::Auto);

}  // namespace versor::pictures
