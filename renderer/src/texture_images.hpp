#pragma once
// A glTF asset's base colour images decoded for the GL: the one place the
// renderer decodes a texture, at render time (loading, validating, sampling
// and exporting a scene never decode one).
#include <cstdint>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/scene/material.hpp"

namespace versor::render {

struct TexturePixels {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  ///< 8-bit sRGB-encoded RGBA, straight alpha, top row first
};

/// Decodes `image` (PNG or JPEG, by its bytes) to RGBA; grey and grey-alpha
/// images are expanded, opaque images get alpha 255. An image that does not
/// decode, or claims more than base::Limits::maxTextureSide pixels a side,
/// fails as bad input (the asset's bytes are the user's), naming
/// `image.path` and `image.file`.
base::Result<TexturePixels> decodeTextureImage(const scene::TextureImage& image);

}  // namespace versor::render
