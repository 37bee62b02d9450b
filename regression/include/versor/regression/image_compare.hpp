#pragma once
// Comparing two images with OpenImageIO (ImageBufAlgo::compare), and the
// picture of their difference.
//
// "Exact" means the same stored pixels. Errors are measured on the images as
// they look over black: straight colour (PNG) is multiplied by alpha first,
// so an edge pixel of alpha 1/255, whose straight colour 8 bits cannot pin
// down, moves the measure by at most 1/255 and not by its whole colour;
// alpha itself is compared as a channel.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "versor/regression/tolerances.hpp"
#include "versor/scene/scene.hpp"
#include "versor/render/image_file.hpp"

namespace versor::regression {

enum class Verdict {
    Exact,     ///< the same stored pixels
    Pass,      ///< within the tolerances
    Fail,      ///< outside them
    Mismatch,  ///< different sizes or channel counts: not comparable
    Unreadable ///< a file could not be read
};

struct Comparison {
    Verdict verdict = Verdict::Unreadable;
    std::string message;  ///< why it failed, or what could not be read
    int width = 0, height = 0, channels = 0;
    double maxError = 0, meanError = 0;
    int maxX = 0, maxY = 0, maxChannel = 0;  ///< where the largest error is (from the top left)
    std::int64_t differing = 0;              ///< pixels with an error above Tolerances::fail
    double differingPercent = 0;
    bool passed() const { return verdict == Verdict::Exact || verdict == Verdict::Pass; }
};

/// Compares two images read with render::ImageContent::Pixels.
Comparison compareImages(const render::ImageFile& reference, const render::ImageFile& actual, const Tolerances& tolerances);

/// `actual` with its pixels inside `ignore` (clipped to the image) replaced
/// by the reference's, so that neither the comparison nor the difference
/// image sees them; `actual` unchanged when the images differ in size.
render::ImageFile withIgnoredRegions(render::ImageFile actual, const render::ImageFile& reference,
                                     const std::vector<scene::PixelRect>& ignore);

/// Compares `actual` with `reference`, files a user named (symlinks followed).
Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& tolerances);

/// Writes the difference of two same-sized images to `output` (through
/// render::writeImageFile): the reference dimmed to a third, with each
/// pixel's largest channel error amplified ×`gain` added in red. Returns an
/// error message, or nothing.
[[nodiscard]] std::optional<std::string> writeDifferenceImage(const render::ImageFile& reference,
                                                              const render::ImageFile& actual, const std::string& output,
                                                              double gain = 8);
/// The same for files a user named.
[[nodiscard]] std::optional<std::string> writeDifferenceImage(const std::string& reference, const std::string& actual,
                                                              const std::string& output, double gain = 8);

/// One line for a person: "exact", "pass: ...", "FAIL: ...".
std::string describe(const Comparison& c, const Tolerances& tolerances);

}  // namespace versor::regression
