#include "versor/regression/image_compare.hpp"

#include <algorithm>
#include <cmath>

#include "versor/base/number_text.hpp"
#include "versor/regression/antialiasing.hpp"
#include "versor/regression/ssim.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/sequence/frame_pattern.hpp"
#include "versor/base/file_access.hpp"

namespace versor::regression {

namespace {
// Channel `c` of pixel `p` as the image looks over black: straight colour
// multiplied by alpha; premultiplied and opaque images as they are.
struct OverBlack {
    const image::ImageFile& image;
    float at(std::size_t p, int c) const {
        const float* px = image.pixels.data() + p * std::size_t(image.channels);
        const bool scale = image.straightAlpha && image.alphaChannel >= 0 && c != image.alphaChannel;
        return scale ? px[c] * px[image.alphaChannel] : px[c];
    }
};

base::Result<image::ImageFile> readUserImage(const std::string& path) {
    return image::readImageFile(path, image::FinalSymlink::Follow, image::ImageContent::Pixels);
}

// What one part of a partition measured.
struct PartFigures {
    std::int64_t pixels = 0, differing = 0, antialiased = 0;
    double sum = 0, max = 0;
    std::size_t maxPixel = 0;
    int maxChannel = 0;
    std::int64_t ssimPixels = 0;  ///< of `pixels`, those SSIM is measured at
    double ssimSum = 0, ssimWorst = 1;
    std::size_t ssimWorstPixel = 0;
};
}  // namespace

std::optional<std::string> Tolerances::problem() const {
    for (const scene::CheckMetric m : scene::kAllCheckMetrics) {
        const scene::CheckMetricInfo& info = scene::infoOf(m);
        const double value = scene::fieldOf(*this, m);
        if (!(value >= info.low && value <= info.high))  // false for NaN
            // The value exactly, so that one a hair out of range never reads as the end it passed.
            return "the tolerance " + std::string(info.key) + " is " + base::roundTripText(value) + ", not a number from " +
                   base::roundTripText(info.low) + " to " + base::roundTripText(info.high);
    }
    return std::nullopt;
}

Comparison compareImages(const image::ImageFile& reference, const image::ImageFile& actual, const Tolerances& t) {
    return compareImages(reference, actual, PixelPartition::whole(t));
}

Comparison compareImages(const image::ImageFile& reference, const image::ImageFile& actual, const PixelPartition& partition) {
    Comparison c;
    c.width = reference.width, c.height = reference.height, c.channels = reference.channels;
    for (const JudgedPart& part : partition.parts) {
        if (auto problem = part.tolerances.problem()) {
            c.verdict = Verdict::Fail;  // no judgement, so no pass
            c.message = (part.name.empty() ? "" : part.name + ": ") + *problem;
            return c;
        }
    }
    if (reference.width != actual.width || reference.height != actual.height || reference.channels != actual.channels) {
        c.verdict = Verdict::Mismatch;
        c.message = "the images are not comparable: " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                    " with " + std::to_string(reference.channels) + " channels against " + std::to_string(actual.width) + "x" +
                    std::to_string(actual.height) + " with " + std::to_string(actual.channels);
        return c;
    }
    const std::size_t pixelCount = std::size_t(reference.width) * std::size_t(reference.height);
    const std::size_t n = std::size_t(reference.channels);
    if (partition.parts.empty() || (!partition.partOf.empty() && partition.partOf.size() != pixelCount) ||
        reference.pixels.size() != pixelCount * n || actual.pixels.size() != pixelCount * n) {
        c.verdict = Verdict::Fail;
        c.message = "the pixels to compare do not match the images' size";
        return c;
    }
    // NaN is never above a limit: an image holding values that are not
    // finite numbers cannot be measured, wherever they are.
    for (const auto& [image, name] : {std::pair{&reference, "reference"}, std::pair{&actual, "actual"}}) {
        const auto count = std::count_if(image->pixels.begin(), image->pixels.end(), [](float v) { return !std::isfinite(v); });
        if (count) {
            c.verdict = Verdict::Fail;
            c.message = std::string("the ") + name + " image holds " + std::to_string(count) +
                        " values that are not finite numbers (NaN or infinity), which no tolerance can measure";
            return c;
        }
    }
    std::vector<PartFigures> figures(partition.parts.size());
    bool storedSame = true;
    const OverBlack a{reference}, b{actual};
    bool tolerateAntialiasing = false, judgeSsim = false;
    for (const JudgedPart& part : partition.parts) {
        tolerateAntialiasing = tolerateAntialiasing || part.tolerances.antialiasing == scene::AntialiasingMode::Tolerate;
        judgeSsim = judgeSsim || part.tolerances.metric == scene::CompareMetric::Ssim;
    }
    const AntialiasingRule antialiasing(reference, actual);
    const SsimMap ssim = judgeSsim ? ssimMap(reference, actual) : SsimMap{};
    for (std::size_t p = 0; p < pixelCount; ++p) {
        const std::uint16_t label = partition.at(p);
        if (label == PixelPartition::kIgnored || label >= figures.size()) {
            ++c.ignored;
            // Not judged, but "exact" must still mean every pixel equal.
            const auto begin = std::ptrdiff_t(p * n), end = std::ptrdiff_t((p + 1) * n);
            const bool same = std::equal(reference.pixels.begin() + begin, reference.pixels.begin() + end, actual.pixels.begin() + begin);
            c.ignoredDiffering += same ? 0 : 1;
            continue;
        }
        PartFigures& f = figures[label];
        const Tolerances& t = partition.parts[label].tolerances;
        ++f.pixels;
        double pixelSum = 0, pixelMax = 0;
        int pixelMaxChannel = 0;
        for (int ch = 0; ch < int(n); ++ch) {
            const std::size_t i = p * n + std::size_t(ch);
            storedSame = storedSame && reference.pixels[i] == actual.pixels[i];
            const double e = std::fabs(double(a.at(p, ch)) - double(b.at(p, ch)));
            pixelSum += e;
            if (e > pixelMax) pixelMax = e, pixelMaxChannel = ch;
        }
        if (t.metric == scene::CompareMetric::Ssim) {
            const int x = int(p % std::size_t(reference.width)), y = int(p / std::size_t(reference.width));
            if (ssim.inside(x, y)) {
                const double s = ssim.values[p];
                ++f.ssimPixels;
                f.ssimSum += s;
                if (s < f.ssimWorst || f.ssimPixels == 1) f.ssimWorst = s, f.ssimWorstPixel = p;
            }
        }
        const bool differs = pixelMax > t.fail;
        if (differs && t.antialiasing == scene::AntialiasingMode::Tolerate && antialiasing.forgives(p)) {
            ++f.antialiased;  // forgiven: judged as if equal
            continue;
        }
        f.sum += pixelSum;
        if (pixelMax > f.max) f.max = pixelMax, f.maxPixel = p, f.maxChannel = pixelMaxChannel;
        f.differing += differs;
    }
    c.compared = std::int64_t(pixelCount) - c.ignored;
    if (storedSame && c.ignoredDiffering == 0) {
        c.verdict = Verdict::Exact;
        if (judgeSsim) c.ssim = 1;  // equal images are perfectly similar, whatever their size
        return c;
    }
    std::string why;
    std::int64_t compared = 0, ssimPixels = 0;
    double sum = 0, ssimSum = 0;
    for (std::size_t k = 0; k < figures.size(); ++k) {
        const PartFigures& f = figures[k];
        const Tolerances& t = partition.parts[k].tolerances;
        compared += f.pixels;
        sum += f.sum;
        c.differing += f.differing;
        c.antialiased += f.antialiased;
        if (f.ssimPixels) {
            if (ssimPixels == 0 || f.ssimWorst < c.ssimWorst) {
                c.ssimWorst = f.ssimWorst;
                c.ssimWorstX = int(f.ssimWorstPixel % std::size_t(reference.width));
                c.ssimWorstY = int(f.ssimWorstPixel / std::size_t(reference.width));
            }
            ssimPixels += f.ssimPixels;
            ssimSum += f.ssimSum;
        }
        if (f.max > c.maxError) {
            c.maxError = f.max;
            c.maxX = int(f.maxPixel % std::size_t(reference.width)), c.maxY = int(f.maxPixel / std::size_t(reference.width));
            c.maxChannel = f.maxChannel;
        }
        if (f.pixels == 0) continue;
        const double percent = 100.0 * double(f.differing) / double(f.pixels);
        const double mean = f.sum / (double(f.pixels) * double(n));
        const std::string in = partition.parts[k].name.empty() ? "" : " in " + partition.parts[k].name;
        const auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
        // Within only when provably so: a NaN on either side fails.
        const auto exceeds = [](double value, double limit) { return !(value <= limit); };
        // A figure printed beside the limit it failed is printed with
        // figuresBeside, so the two never read the same ("0.001 is above
        // 0.001"); figures that are only reported (describe(), the HTML
        // report's tables and bars) keep their few digits.
        if (t.metric == scene::CompareMetric::Ssim) {
            // SSIM alone judges the part; the pixel figures are still reported.
            if (f.ssimPixels == 0) {
                add("no pixel" + in + " lies " + std::to_string(kSsimRadius) + " or more pixels inside the frame, where SSIM is measured");
            } else if (const double ssimMean = f.ssimSum / double(f.ssimPixels); !(ssimMean >= t.ssimFail)) {
                const base::FiguresBeside shown = base::figuresBeside(ssimMean, t.ssimFail, 4);
                add("the mean SSIM" + in + " " + shown.measured + " is below " + shown.limit);
            }
            continue;
        }
        if (exceeds(percent, t.failPercent)) {
            const base::FiguresBeside shown = base::figuresBeside(percent, t.failPercent, 3);
            add(shown.measured + "%" + " of pixels" + in + " differ by more than " + base::significant(t.fail, 4) + " (at most " +
                shown.limit + "%" + " may)");
        }
        if (exceeds(f.max, t.hardFail)) {
            const base::FiguresBeside shown = base::figuresBeside(f.max, t.hardFail, 4);
            add("a pixel" + in + " differs by " + shown.measured + ", above the hard limit " + shown.limit);
        }
        if (exceeds(mean, t.meanFail)) {
            const base::FiguresBeside shown = base::figuresBeside(mean, t.meanFail, 3);
            add("the mean error" + in + " " + shown.measured + " is above " + shown.limit);
        }
    }
    c.meanError = compared ? sum / (double(compared) * double(n)) : 0;
    if (ssimPixels) c.ssim = ssimSum / double(ssimPixels);
    c.differingPercent = compared ? 100.0 * double(c.differing) / double(compared) : 0;
    c.verdict = why.empty() ? Verdict::Pass : Verdict::Fail;
    c.message = why;
    return c;
}

Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& t) {
    Comparison c;
    const auto a = readUserImage(reference);
    if (!a) {
        c.message = a.error().message;
        return c;
    }
    const auto b = readUserImage(actual);
    if (!b) {
        c.message = b.error().message;
        return c;
    }
    return compareImages(*a, *b, t);
}

std::array<float, 3> differenceColour(double error) {
    // Saturated hues only: the grey copy beneath them has none.
    static constexpr std::array<std::array<float, 4>, 4> kStops = {{
        {0.0f, 0.36f, 0.12f, 0.72f},   // violet: one level
        {0.4f, 0.86f, 0.10f, 0.60f},   // magenta
        {0.7f, 1.00f, 0.45f, 0.00f},   // orange
        {1.0f, 1.00f, 0.95f, 0.10f},   // yellow: kDifferenceScaleTop and above
    }};
    const double levels = std::max(1.0, error * 255);
    const float t = float(std::clamp(std::log(levels) / std::log(kDifferenceScaleTop * 255), 0.0, 1.0));
    std::size_t k = 1;
    while (k + 1 < kStops.size() && t > kStops[k][0]) ++k;
    const auto& lo = kStops[k - 1];
    const auto& hi = kStops[k];
    const float u = (t - lo[0]) / (hi[0] - lo[0]);
    return {lo[1] + u * (hi[1] - lo[1]), lo[2] + u * (hi[2] - lo[2]), lo[3] + u * (hi[3] - lo[3])};
}

base::Status writeDifferenceImage(const image::ImageFile& reference, const image::ImageFile& actual, const std::string& output,
                                  const PixelPartition* partition) {
    if (reference.width != actual.width || reference.height != actual.height || reference.channels != actual.channels)
        return base::Error::badInput("cannot write " + base::printable(output, 4096) + ": the images are not the same size");
    const std::size_t w = std::size_t(reference.width), h = std::size_t(reference.height);
    if (partition && !partition->partOf.empty() && partition->partOf.size() != w * h)
        return base::Error::badInput("cannot write " + base::printable(output, 4096) +
                                     ": the pixels to compare do not match the images' size");
    const OverBlack a{reference}, b{actual};
    image::Image picture;
    picture.width = reference.width;
    picture.height = reference.height;
    picture.pixels.assign(picture.byteCount(), 255);
    const auto byte = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
    for (std::size_t y = 0; y < h; ++y) {
        // versor's frame layout is bottom-up RGBA rows.
        std::uint8_t* row = picture.pixels.data() + (h - 1 - y) * picture.rowBytes();
        for (std::size_t x = 0; x < w; ++x) {
            const std::size_t p = y * w + x;
            float brightest = 0, error = 0;
            for (int ch = 0; ch < reference.channels; ++ch) {
                if (ch < 3 && ch != reference.alphaChannel) brightest = std::max(brightest, a.at(p, ch));
                error = std::max(error, std::fabs(a.at(p, ch) - b.at(p, ch)));
            }
            // The reference in grey, dimmed so that the brightest difference colour stands out on white.
            const float grey = 0.15f + 0.45f * std::clamp(brightest, 0.0f, 1.0f);
            std::array<float, 3> rgb = {grey, grey, grey};
            if (partition && partition->at(p) == PixelPartition::kIgnored) {
                if ((x + y) / 4 % 2 == 0) rgb = {0.25f, 0.75f, 0.80f};  // cyan stripes: not compared
            } else if (error > 0) {
                rgb = differenceColour(error);
            }
            for (int ch = 0; ch < 3; ++ch) row[x * picture.stride() + std::size_t(ch)] = byte(rgb[std::size_t(ch)]);
        }
    }
    return image::writeImageFile(output, picture, {}, {});
}

base::Status writeDifferenceImage(const std::string& reference, const std::string& actual, const std::string& output) {
    const auto a = readUserImage(reference);
    if (!a) return a.error();
    const auto b = readUserImage(actual);
    if (!b) return b.error();
    return writeDifferenceImage(*a, *b, output);
}

namespace {
// "69,600 px compared, 7,200 px (9.38%) ignored", when any pixel was left out.
std::string pixelsCounted(const Comparison& c) {
    if (c.ignored == 0) return "";
    const double total = double(c.compared + c.ignored);
    std::string text = base::grouped(c.compared) + " px compared, " + base::grouped(c.ignored) + " px (" +
                       base::significant(100.0 * double(c.ignored) / total, 3) + "%) ignored";
    if (c.ignoredDiffering) text += ", of which " + base::grouped(c.ignoredDiffering) + " differ";
    return text;
}
}  // namespace

std::string describe(const Comparison& c, const Tolerances& t) {
    const std::string counted = pixelsCounted(c);
    switch (c.verdict) {
        case Verdict::Exact: return counted.empty() ? "exact" : "exact: every pixel equal; " + counted;
        case Verdict::Unreadable:
        case Verdict::Mismatch: return "FAIL: " + c.message;
        case Verdict::Pass:
        case Verdict::Fail: break;
    }
    std::string figures = "max error " + base::significant(c.maxError, 4) + " at (" + std::to_string(c.maxX) + ", " +
                          std::to_string(c.maxY) + "), mean " + base::significant(c.meanError, 3) + ", " +
                          std::to_string(c.differing) + " pixels (" + base::significant(c.differingPercent, 3) + "%" +
                          ") differ by more than " + base::significant(t.fail, 4);
    if (c.antialiased) figures += ", " + base::grouped(c.antialiased) + " more forgiven as anti-aliasing";
    if (c.ssim)
        figures += "; mean SSIM " + base::significant(*c.ssim, 6) + ", worst " + base::significant(c.ssimWorst, 4) + " at (" +
                   std::to_string(c.ssimWorstX) + ", " + std::to_string(c.ssimWorstY) + ")";
    if (!counted.empty()) figures += "; " + counted;
    return c.verdict == Verdict::Pass ? "pass: " + figures : "FAIL: " + c.message + " [" + figures + "]";
}

}  // namespace versor::regression
