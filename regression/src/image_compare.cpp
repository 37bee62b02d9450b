#include "versor/regression/image_compare.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>

#include "number_text.hpp"
#include "versor/render/frame_files.hpp"
#include "versor/scene/file_access.hpp"

namespace versor::regression {

namespace {
namespace IBA = OIIO::ImageBufAlgo;

// An ImageBuf over an ImageFile's pixels (no copy; OpenImageIO only reads them).
OIIO::ImageBuf wrap(const render::ImageFile& f) {
    OIIO::ImageSpec spec(f.width, f.height, f.channels, OIIO::TypeDesc::FLOAT);
    spec.alpha_channel = f.alphaChannel;
    return OIIO::ImageBuf(spec, const_cast<float*>(f.pixels.data()));
}

// The image as it looks over black: straight colour multiplied by alpha;
// premultiplied and opaque images as they are.
OIIO::ImageBuf seenOverBlack(const render::ImageFile& f) {
    OIIO::ImageBuf stored = wrap(f);
    if (!f.straightAlpha) return stored;
    return IBA::premult(stored);
}

std::optional<render::ImageFile> readUserImage(const std::string& path, std::string& error) {
    return render::readImageFile(path, render::FinalSymlink::Follow, render::ImageContent::Pixels, error);
}
}  // namespace

std::optional<std::string> Tolerances::problem() const {
    const struct {
        const char* name;
        double value, high;
    } limits[] = {{"fail", fail, 1}, {"fail_percent", failPercent, 100}, {"hard_fail", hardFail, 1}, {"mean_fail", meanFail, 1}};
    for (const auto& l : limits)
        if (!(l.value >= 0 && l.value <= l.high))  // false for NaN
            return std::string("the tolerance ") + l.name + " is " + detail::significant(l.value, 4) + ", not a number from 0 to " +
                   detail::significant(l.high, 4);
    return std::nullopt;
}

Comparison compareImages(const render::ImageFile& reference, const render::ImageFile& actual, const Tolerances& t) {
    Comparison c;
    c.width = reference.width, c.height = reference.height, c.channels = reference.channels;
    if (auto problem = t.problem()) {
        c.verdict = Verdict::Fail;  // no judgement, so no pass
        c.message = *problem;
        return c;
    }
    if (reference.width != actual.width || reference.height != actual.height || reference.channels != actual.channels) {
        c.verdict = Verdict::Mismatch;
        c.message = "the images are not comparable: " + std::to_string(reference.width) + "x" + std::to_string(reference.height) +
                    " with " + std::to_string(reference.channels) + " channels against " + std::to_string(actual.width) + "x" +
                    std::to_string(actual.height) + " with " + std::to_string(actual.channels);
        return c;
    }
    if (reference.pixels == actual.pixels) {
        c.verdict = Verdict::Exact;
        return c;
    }
    // OpenImageIO's compare skips NaN errors (NaN is never above a maximum):
    // an image holding values that are not finite numbers cannot be measured.
    for (const auto& [image, name] : {std::pair{&reference, "reference"}, std::pair{&actual, "actual"}}) {
        const auto count = std::count_if(image->pixels.begin(), image->pixels.end(), [](float v) { return !std::isfinite(v); });
        if (count) {
            c.verdict = Verdict::Fail;
            c.message = std::string("the ") + name + " image holds " + std::to_string(count) +
                        " values that are not finite numbers (NaN or infinity), which no tolerance can measure";
            return c;
        }
    }
    const OIIO::ImageBuf a = seenOverBlack(reference), b = seenOverBlack(actual);
    const IBA::CompareResults r = IBA::compare(a, b, float(t.fail), float(t.fail));
    c.maxError = r.maxerror;
    c.meanError = r.meanerror;
    c.maxX = r.maxx, c.maxY = r.maxy, c.maxChannel = r.maxc;
    c.differing = std::int64_t(r.nfail);
    c.differingPercent = 100.0 * double(r.nfail) / (double(reference.width) * double(reference.height));
    std::string why;
    const auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
    // Within only when provably so: a NaN on either side fails.
    const auto exceeds = [](double value, double limit) { return !(value <= limit); };
    if (exceeds(c.differingPercent, t.failPercent))
        add(detail::significant(c.differingPercent, 3) + "%" + " of pixels differ by more than " + detail::significant(t.fail, 4) +
            " (at most " + detail::significant(t.failPercent, 3) + "%" + " may)");
    if (exceeds(c.maxError, t.hardFail)) add("a pixel differs by " + detail::significant(c.maxError, 4) + ", above the hard limit " + detail::significant(t.hardFail, 4));
    if (exceeds(c.meanError, t.meanFail)) add("the mean error " + detail::significant(c.meanError, 3) + " is above " + detail::significant(t.meanFail, 3));
    c.verdict = why.empty() ? Verdict::Pass : Verdict::Fail;
    c.message = why;
    return c;
}

render::ImageFile withIgnoredRegions(render::ImageFile actual, const render::ImageFile& reference,
                                     const std::vector<scene::PixelRect>& ignore) {
    if (reference.width != actual.width || reference.height != actual.height || reference.channels != actual.channels ||
        reference.pixels.size() != actual.pixels.size())
        return actual;
    const std::int64_t w = actual.width, h = actual.height, n = actual.channels;
    for (const scene::PixelRect& r : ignore) {
        const std::int64_t x0 = std::clamp<std::int64_t>(r.x, 0, w), x1 = std::clamp<std::int64_t>(r.x + r.width, 0, w);
        const std::int64_t y0 = std::clamp<std::int64_t>(r.y, 0, h), y1 = std::clamp<std::int64_t>(r.y + r.height, 0, h);
        for (std::int64_t y = y0; y < y1; ++y) {
            const std::size_t begin = std::size_t((y * w + x0) * n), end = std::size_t((y * w + x1) * n);
            std::copy(reference.pixels.begin() + std::ptrdiff_t(begin), reference.pixels.begin() + std::ptrdiff_t(end),
                      actual.pixels.begin() + std::ptrdiff_t(begin));
        }
    }
    return actual;
}

Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& t) {
    Comparison c;
    const auto a = readUserImage(reference, c.message);
    if (!a) return c;
    const auto b = readUserImage(actual, c.message);
    if (!b) return c;
    return compareImages(*a, *b, t);
}

std::optional<std::string> writeDifferenceImage(const render::ImageFile& reference, const render::ImageFile& actual,
                                                const std::string& output, double gain) {
    if (reference.width != actual.width || reference.height != actual.height || reference.channels != actual.channels)
        return "cannot write " + scene::printable(output, 4096) + ": the images are not the same size";
    const OIIO::ImageBuf a = seenOverBlack(reference), b = seenOverBlack(actual);
    const OIIO::ROI rgb(0, reference.width, 0, reference.height, 0, 1, 0, std::min(3, reference.channels));
    // One channel each: the largest channel error, and the reference's
    // brightest channel dimmed to a third so the red stands out on any colour.
    const OIIO::ImageBuf diff = IBA::maxchan(IBA::absdiff(a, b, rgb));
    const OIIO::ImageBuf grey = IBA::mul(IBA::maxchan(a, rgb), 0.33f);
    const OIIO::ImageBuf red = IBA::add(grey, IBA::mul(diff, float(gain)));
    const OIIO::ImageBuf rgbOut = IBA::channel_append(IBA::channel_append(red, grey), grey);
    const OIIO::ImageBuf clamped = IBA::clamp(rgbOut, 0.0f, 1.0f);
    // Into versor's frame layout (bottom-up RGBA rows), so it is written as frames are.
    render::Image picture;
    picture.width = reference.width;
    picture.height = reference.height;
    picture.pixels.assign(picture.byteCount(), 255);
    const auto rowBytes = OIIO::stride_t(picture.rowBytes());
    std::uint8_t* topRow = picture.pixels.data() + std::size_t(picture.height - 1) * picture.rowBytes();
    if (!clamped.get_pixels(OIIO::ROI(0, picture.width, 0, picture.height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, topRow,
                            render::Image::kStride, -rowBytes))
        return "cannot make the difference image " + scene::printable(output, 4096) + ": " + scene::printable(clamped.geterror());
    return render::writeImageFile(output, picture, {}, {});
}

std::optional<std::string> writeDifferenceImage(const std::string& reference, const std::string& actual,
                                                const std::string& output, double gain) {
    std::string error;
    const auto a = readUserImage(reference, error);
    if (!a) return error;
    const auto b = readUserImage(actual, error);
    if (!b) return error;
    return writeDifferenceImage(*a, *b, output, gain);
}

std::string describe(const Comparison& c, const Tolerances& t) {
    switch (c.verdict) {
        case Verdict::Exact: return "exact";
        case Verdict::Unreadable:
        case Verdict::Mismatch: return "FAIL: " + c.message;
        case Verdict::Pass:
        case Verdict::Fail: break;
    }
    std::string figures = "max error " + detail::significant(c.maxError, 4) + " at (" + std::to_string(c.maxX) + ", " +
                          std::to_string(c.maxY) + "), mean " + detail::significant(c.meanError, 3) + ", " +
                          std::to_string(c.differing) + " pixels (" + detail::significant(c.differingPercent, 3) + "%" +
                          ") differ by more than " + detail::significant(t.fail, 4);
    return c.verdict == Verdict::Pass ? "pass: " + figures : "FAIL: " + c.message + " [" + figures + "]";
}

}  // namespace versor::regression
