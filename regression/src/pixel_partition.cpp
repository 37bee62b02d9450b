#include "versor/regression/pixel_partition.hpp"

#include <algorithm>

#include "versor/image/image_file.hpp"
#include "versor/base/errors.hpp"

namespace versor::regression {

namespace {
[[noreturn]] void badMask(const scene::CheckSource& source, std::string message) {
    throw base::UnsupportedRequest(base::format({base::Severity::Error, source.where, source.path, std::move(message)}));
}

MaskImage readMask(const std::string& path, const scene::CheckSource& source, int width, int height) {
    // The path was resolved (every symlink followed) and confined when the scene was loaded.
    const auto image = image::readImageFile(path, image::FinalSymlink::Follow, image::ImageContent::Pixels);
    if (!image) badMask(source, "cannot use the mask image: " + image.error().message);
    if (image->width != width || image->height != height)
        badMask(source, "the mask image is " + std::to_string(image->width) + "x" + std::to_string(image->height) +
                            ", and a mask must be the frames' size, " + std::to_string(width) + "x" + std::to_string(height));
    MaskImage mask{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height))};
    const std::size_t n = std::size_t(image->channels);
    for (std::size_t p = 0; p < mask.selected.size(); ++p) {
        const float* px = image->pixels.data() + p * n;
        const bool opaque = image->alphaChannel < 0 || px[image->alphaChannel] >= 0.5f;
        mask.selected[p] = px[0] >= 0.5f && opaque;
    }
    return mask;
}

std::string nameOf(const scene::CheckRegion& r) {
    return r.source.path + " (" + r.source.where.file + ":" + std::to_string(r.source.where.line) + ")";
}

void noteIgnoring(PixelPartition& p, const scene::CheckSource& source) {
    if (p.ignoredBy.empty()) p.firstIgnoredAt = source.where;
    p.ignoredBy.push_back(source.path + " (" + source.where.file + ":" + std::to_string(source.where.line) + ":" +
                          std::to_string(source.where.column) + ")");
}

void paintRect(PixelPartition& p, const scene::PixelRect& r, std::uint16_t label) {
    const std::int64_t w = p.width, h = p.height;
    const std::int64_t x0 = std::clamp<std::int64_t>(r.x, 0, w), x1 = std::clamp<std::int64_t>(r.x + r.width, 0, w);
    const std::int64_t y0 = std::clamp<std::int64_t>(r.y, 0, h), y1 = std::clamp<std::int64_t>(r.y + r.height, 0, h);
    for (std::int64_t y = y0; y < y1; ++y)
        std::fill(p.partOf.begin() + std::ptrdiff_t(y * w + x0), p.partOf.begin() + std::ptrdiff_t(y * w + x1), label);
}

void paintMask(PixelPartition& p, const MaskImage& mask, std::uint16_t label) {
    for (std::size_t i = 0; i < p.partOf.size(); ++i)
        if (mask.selected[i]) p.partOf[i] = label;
}
}  // namespace

MaskImages readMasks(const scene::CheckSettings& pixels, int width, int height) {
    MaskImages masks;
    const auto add = [&](const std::string& path, const scene::CheckSource& source) {
        if (!path.empty() && !masks.count(path)) masks.emplace(path, readMask(path, source, width, height));
    };
    add(pixels.ignoreMask, pixels.ignoreMaskSource);
    for (const scene::CheckRegion& r : pixels.regions) add(r.mask, r.maskSource);
    return masks;
}

PixelPartition partitionFor(const scene::CheckSettings& pixels, const Tolerances& base, std::int64_t frame, int width,
                            int height, const MaskImages& masks) {
    PixelPartition p = PixelPartition::whole(base);
    p.width = width;
    p.height = height;
    const bool anyRegion = std::any_of(pixels.regions.begin(), pixels.regions.end(),
                                       [&](const scene::CheckRegion& r) { return r.appliesTo(frame); });
    if (!anyRegion && pixels.ignore.empty() && pixels.ignoreMask.empty()) return p;
    p.partOf.assign(std::size_t(width) * std::size_t(height), 0);
    const auto maskOf = [&](const std::string& path) -> const MaskImage& {
        const auto it = masks.find(path);
        if (it == masks.end()) throw base::SystemFailure("the mask " + path + " was not read before comparing");
        return it->second;
    };
    for (const scene::CheckRegion& r : pixels.regions) {
        if (!r.appliesTo(frame)) continue;
        std::uint16_t label = PixelPartition::kIgnored;
        if (r.ignore) noteIgnoring(p, r.source);
        else {
            label = std::uint16_t(p.parts.size());
            p.parts.push_back({nameOf(r), overridesOf(r).over(base)});
        }
        if (r.rect) paintRect(p, *r.rect, label);
        else if (!r.mask.empty()) paintMask(p, maskOf(r.mask), label);
        else std::fill(p.partOf.begin(), p.partOf.end(), label);
    }
    // Ignoring wins over every region: what the scene says not to compare is never compared.
    for (std::size_t i = 0; i < pixels.ignore.size(); ++i) {
        paintRect(p, pixels.ignore[i], PixelPartition::kIgnored);
        if (i < pixels.ignoreSources.size()) noteIgnoring(p, pixels.ignoreSources[i]);
    }
    if (!pixels.ignoreMask.empty()) {
        paintMask(p, maskOf(pixels.ignoreMask), PixelPartition::kIgnored);
        noteIgnoring(p, pixels.ignoreMaskSource);
    }
    return p;
}

}  // namespace versor::regression
