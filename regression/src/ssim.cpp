#include "versor/regression/ssim.hpp"

#include <array>
#include <cmath>

namespace versor::regression {

namespace {
// scipy.ndimage.gaussian_filter1d's weights: exp(-x²/2σ²) for x in
// -radius..radius, normalised to sum 1.
std::array<double, 2 * kSsimRadius + 1> gaussianWeights() {
    std::array<double, 2 * kSsimRadius + 1> w{};
    double sum = 0;
    for (int x = -kSsimRadius; x <= kSsimRadius; ++x) sum += w[std::size_t(x + kSsimRadius)] = std::exp(-0.5 / (kSsimSigma * kSsimSigma) * x * x);
    for (double& v : w) v /= sum;
    return w;
}

// Index `i` of a line of `n` mirrored at its ends (d c b a | a b c d | d c
// b a), for i within n of the line.
int reflected(int i, int n) {
    if (i < 0) return -i - 1;
    if (i >= n) return 2 * n - i - 1;
    return i;
}

// The Gaussian-weighted local mean of `v` (w×h, rows from the top).
std::vector<double> blurred(const std::vector<double>& v, int w, int h) {
    static const auto weights = gaussianWeights();
    std::vector<double> down(v.size()), out(v.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int k = -kSsimRadius; k <= kSsimRadius; ++k)
                s += weights[std::size_t(k + kSsimRadius)] * v[std::size_t(reflected(y + k, h)) * std::size_t(w) + std::size_t(x)];
            down[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
    for (int y = 0; y < h; ++y) {
        const double* row = down.data() + std::size_t(y) * std::size_t(w);
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int k = -kSsimRadius; k <= kSsimRadius; ++k) s += weights[std::size_t(k + kSsimRadius)] * row[reflected(x + k, w)];
            out[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
    }
    return out;
}
}  // namespace

std::vector<double> ssimLuma(const image::ImageFile& image) {
    const std::size_t count = std::size_t(image.width) * std::size_t(image.height);
    const std::size_t n = std::size_t(image.channels);
    std::vector<double> luma(count);
    const bool scale = image.straightAlpha && image.alphaChannel >= 0;
    for (std::size_t p = 0; p < count; ++p) {
        const float* px = image.pixels.data() + p * n;
        const double alpha = scale ? double(px[image.alphaChannel]) : 1.0;
        const double y = image.channels >= 3 ? 0.2125 * double(px[0]) + 0.7154 * double(px[1]) + 0.0721 * double(px[2]) : double(px[0]);
        luma[p] = y * alpha;
    }
    return luma;
}

SsimMap ssimMap(const image::ImageFile& a, const image::ImageFile& b) {
    SsimMap map;
    map.width = a.width, map.height = a.height;
    const int w = a.width, h = a.height;
    if (w < 2 * kSsimRadius + 1 || h < 2 * kSsimRadius + 1) return map;
    const std::vector<double> x = ssimLuma(a), y = ssimLuma(b);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) xx[i] = x[i] * x[i], yy[i] = y[i] * y[i], xy[i] = x[i] * y[i];
    const std::vector<double> ux = blurred(x, w, h), uy = blurred(y, w, h);
    const std::vector<double> uxx = blurred(xx, w, h), uyy = blurred(yy, w, h), uxy = blurred(xy, w, h);
    constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;  // (K1·L)², (K2·L)², data range L = 1
    map.values.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double vx = uxx[i] - ux[i] * ux[i], vy = uyy[i] - uy[i] * uy[i], vxy = uxy[i] - ux[i] * uy[i];
        map.values[i] = ((2 * ux[i] * uy[i] + c1) * (2 * vxy + c2)) / ((ux[i] * ux[i] + uy[i] * uy[i] + c1) * (vx + vy + c2));
    }
    return map;
}

}  // namespace versor::regression
