#pragma once
// Comparing two images with OpenImageIO (ImageBufAlgo::compare), and the
// picture of their difference.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "versor/regression/tolerances.hpp"

namespace versor::regression {

enum class Verdict {
    Exact,     ///< the same pixels (equal SHA-1 of the pixel data)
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

/// Compares `actual` with `reference` (both files).
Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& tolerances);

/// compareFiles for two image files held in memory. Each name stands for
/// that file's path: its extension picks the format, as a path's does, and
/// messages name it. For callers that hold the bytes, such as the fuzz targets.
Comparison compareImageBytes(std::span<const unsigned char> reference, const std::string& referenceName,
                             std::span<const unsigned char> actual, const std::string& actualName,
                             const Tolerances& tolerances);

/// Writes the difference of two same-sized images: the reference dimmed to a
/// third, with each pixel's largest channel error amplified ×`gain` added in
/// red. Returns an error message, or nothing.
std::optional<std::string> writeDifferenceImage(const std::string& reference, const std::string& actual,
                                                const std::string& output, double gain = 8);

/// One line for a person: "exact", "pass: ...", "FAIL: ...".
std::string describe(const Comparison& c, const Tolerances& tolerances);

}  // namespace versor::regression
