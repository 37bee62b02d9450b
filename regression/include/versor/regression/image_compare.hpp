#pragma once
// Comparing two images, and the picture of their difference.
//
// "Exact" means the same stored pixels, every one of them, ignored or not: a
// frame that passes because some pixels were tolerated or left out is a
// pass, and says how many. Errors are measured on the images as
// they look over black: straight colour (PNG) is multiplied by alpha first,
// so an edge pixel of alpha 1/255, whose straight colour 8 bits cannot pin
// down, moves the measure by at most 1/255 and not by its whole colour;
// alpha itself is compared as a channel.
//
// The measures are computed here, in one pass over the float pixels of both
// images (no image library's comparison is used): a channel's error is the
// absolute difference of its values (0..1); a pixel differs when any of its
// channels' errors is above its part's Tolerances::fail; the maximum is the
// largest channel error, and the mean the sum of channel errors over pixels
// times channels. Each part of a partition is judged on its own figures
// (fail_percent, hard_fail, mean_fail), or with metric = "ssim" on its mean
// SSIM alone (ssim_fail; ssim.hpp); with antialiasing = "tolerate" a
// differing pixel that looks like anti-aliasing (antialiasing.hpp) is
// counted apart and judged as if equal. An image holding NaN or infinity
// fails: no tolerance can measure it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "versor/base/result.hpp"
#include "versor/regression/pixel_partition.hpp"
#include "versor/regression/tolerances.hpp"
#include "versor/scene/scene.hpp"
#include "versor/image/image_file.hpp"

namespace versor::regression {

enum class Verdict {
    Exact,     ///< the same stored pixels, all of them
    Pass,      ///< within the tolerances (or equal where compared, different where ignored)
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
    std::int64_t differing = 0;              ///< pixels with an error above their part's Tolerances::fail
    double differingPercent = 0;             ///< of the pixels compared
    std::int64_t compared = 0;               ///< pixels compared
    std::int64_t ignored = 0;                ///< pixels left out by the scene's ignore rectangles, masks and regions
    std::int64_t ignoredDiffering = 0;       ///< of those, pixels whose stored values differ
    /// Pixels that differ but were forgiven as anti-aliasing (antialiasing =
    /// "tolerate", antialiasing.hpp): not in `differing`, nor in the
    /// maximum and mean, which measure the pixels judged.
    std::int64_t antialiased = 0;
    /// The mean SSIM (ssim.hpp) over the pixels of the parts judged by it
    /// (metric = "ssim"), and its worst pixel's: the centre of the least
    /// similar window; none when no part is.
    std::optional<double> ssim;
    double ssimWorst = 1;
    int ssimWorstX = 0, ssimWorstY = 0;
    bool passed() const { return verdict == Verdict::Exact || verdict == Verdict::Pass; }
};

/// Compares two images read with image::ImageContent::Pixels, every pixel
/// by `tolerances`.
Comparison compareImages(const image::ImageFile& reference, const image::ImageFile& actual, const Tolerances& tolerances);

/// The same with each part of `partition` judged by its own tolerances, and
/// its ignored pixels not compared; the images pass when every part does.
/// A partition of another size than the images (other than a whole one)
/// fails the comparison.
Comparison compareImages(const image::ImageFile& reference, const image::ImageFile& actual, const PixelPartition& partition);

/// Compares `actual` with `reference`, files a user named (symlinks followed).
Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& tolerances);

/// Writes the difference of two same-sized images to `output` (through
/// image::writeImageFile) as a heat map over a grey copy of the reference:
/// pixels that are the same show the reference in grey, each differing pixel
/// the colour of its largest channel error on differenceColour's scale, and
/// pixels the partition ignores (when given) grey and cyan stripes. No
/// colour of the scene can be mistaken for a difference. Fails as bad input
/// when the images (or the partition) are not of one size, and with the
/// kind of image::writeImageFile's failure when the file cannot be written.
base::Status writeDifferenceImage(const image::ImageFile& reference, const image::ImageFile& actual, const std::string& output,
                                  const PixelPartition* partition = nullptr);
/// The same for files a user named; a file that cannot be read fails with
/// the kind of image::readImageFile's failure.
base::Status writeDifferenceImage(const std::string& reference, const std::string& actual, const std::string& output);

/// The difference image's colour for a largest channel error `error` > 0:
/// violet at one 8-bit level, through magenta and orange, to yellow at
/// kDifferenceScaleTop and above (logarithmic, so a level's difference and
/// a gross one are both seen). RGB in 0..1.
std::array<float, 3> differenceColour(double error);
inline constexpr double kDifferenceScaleTop = 64.0 / 255;

/// One line for a person: "exact", "pass: ...", "FAIL: ...", with the
/// pixels compared and ignored where any were ignored.
std::string describe(const Comparison& c, const Tolerances& tolerances);

}  // namespace versor::regression
