#include "versor/regression/image_compare.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <cstdio>

#include "number_text.hpp"

namespace versor::regression {

namespace {
// Reads the file at `path`, or with `bytes` the file those bytes hold (then
// `path` only names it), every pixel as float. `bytes` must outlive `image`.
bool readInto(OIIO::ImageBuf& image, const std::string& path, std::string& error,
              OIIO::Filesystem::IOProxy* bytes = nullptr) {
    image.reset(path, 0, 0, nullptr, nullptr, bytes);
    if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        error = "cannot read " + path + ": " + image.geterror();
        return false;
    }
    return true;
}

Comparison compareImages(const OIIO::ImageBuf& a, const OIIO::ImageBuf& b, const Tolerances& t) {
    Comparison c;
    const OIIO::ImageSpec &sa = a.spec(), &sb = b.spec();
    c.width = sa.width, c.height = sa.height, c.channels = sa.nchannels;
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) {
        c.verdict = Verdict::Mismatch;
        c.message = "the images are not comparable: " + std::to_string(sa.width) + "x" + std::to_string(sa.height) + " with " +
                    std::to_string(sa.nchannels) + " channels against " + std::to_string(sb.width) + "x" +
                    std::to_string(sb.height) + " with " + std::to_string(sb.nchannels);
        return c;
    }
    if (OIIO::ImageBufAlgo::computePixelHashSHA1(a) == OIIO::ImageBufAlgo::computePixelHashSHA1(b)) {
        c.verdict = Verdict::Exact;
        return c;
    }
    const OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, float(t.fail), float(t.fail));
    c.maxError = r.maxerror;
    c.meanError = r.meanerror;
    c.maxX = r.maxx, c.maxY = r.maxy, c.maxChannel = r.maxc;
    c.differing = std::int64_t(r.nfail);
    c.differingPercent = 100.0 * double(r.nfail) / (double(sa.width) * double(sa.height));
    std::string why;
    const auto add = [&](const std::string& reason) { why += (why.empty() ? "" : "; ") + reason; };
    if (c.differingPercent > t.failPercent)
        add(detail::significant(c.differingPercent, 3) + "%" + " of pixels differ by more than " + detail::significant(t.fail, 4) +
            " (at most " + detail::significant(t.failPercent, 3) + "%" + " may)");
    if (c.maxError > t.hardFail) add("a pixel differs by " + detail::significant(c.maxError, 4) + ", above the hard limit " + detail::significant(t.hardFail, 4));
    if (c.meanError > t.meanFail) add("the mean error " + detail::significant(c.meanError, 3) + " is above " + detail::significant(t.meanFail, 3));
    c.verdict = why.empty() ? Verdict::Pass : Verdict::Fail;
    c.message = why;
    return c;
}

}  // namespace

Comparison compareFiles(const std::string& reference, const std::string& actual, const Tolerances& t) {
    OIIO::ImageBuf a, b;
    Comparison c;
    if (!readInto(a, reference, c.message) || !readInto(b, actual, c.message)) return c;
    return compareImages(a, b, t);
}

Comparison compareImageBytes(std::span<const unsigned char> reference, const std::string& referenceName,
                             std::span<const unsigned char> actual, const std::string& actualName, const Tolerances& t) {
    OIIO::Filesystem::IOMemReader referenceBytes(reference.data(), reference.size());
    OIIO::Filesystem::IOMemReader actualBytes(actual.data(), actual.size());
    OIIO::ImageBuf a, b;
    Comparison c;
    if (!readInto(a, referenceName, c.message, &referenceBytes) || !readInto(b, actualName, c.message, &actualBytes))
        return c;
    return compareImages(a, b, t);
}

std::optional<std::string> writeDifferenceImage(const std::string& reference, const std::string& actual,
                                                const std::string& output, double gain) {
    namespace IBA = OIIO::ImageBufAlgo;
    OIIO::ImageBuf a, b;
    std::string error;
    if (!readInto(a, reference, error) || !readInto(b, actual, error)) return error;
    const OIIO::ROI rgb(0, a.spec().width, 0, a.spec().height, 0, 1, 0, std::min(3, a.spec().nchannels));
    // One channel each: the largest channel error, and the reference's
    // brightest channel dimmed to a third so the red stands out on any colour.
    const OIIO::ImageBuf diff = IBA::maxchan(IBA::absdiff(a, b, rgb));
    const OIIO::ImageBuf grey = IBA::mul(IBA::maxchan(a, rgb), 0.33f);
    const OIIO::ImageBuf red = IBA::add(grey, IBA::mul(diff, float(gain)));
    const OIIO::ImageBuf rgbOut = IBA::channel_append(IBA::channel_append(red, grey), grey);
    const OIIO::ImageBuf clamped = IBA::clamp(rgbOut, 0.0f, 1.0f);
    if (!clamped.write(output, OIIO::TypeDesc::UINT8)) return "cannot write " + output + ": " + clamped.geterror();
    return std::nullopt;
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
