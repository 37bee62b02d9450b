#pragma once
// The structural similarity index (SSIM) of two images: Z. Wang, A. C.
// Bovik, H. R. Sheikh and E. P. Simoncelli, "Image quality assessment: from
// error visibility to structural similarity", IEEE Trans. Image Processing
// 13(4), 2004, computed as scikit-image's structural_similarity does with
// gaussian_weights=True, sigma=1.5, use_sample_covariance=False and
// data_range=1:
// - on luma, 0.2125 R + 0.7154 G + 0.0721 B (skimage's rgb2gray) of the
//   colour as versor's comparison sees it, over black (straight colour
//   times alpha); a grey image's value. Alpha has no part of its own: a
//   pixel that differs only in alpha differs in SSIM by its colour over black;
// - local means, variances and covariance under a Gaussian window of
//   sigma 1.5 cut at radius int(3.5·1.5 + 0.5) = 5 (11 by 11 pixels),
//   applied down the columns then along the rows with the image mirrored at
//   its edges (scipy's mode "reflect": d c b a | a b c d);
// - SSIM = (2 μx μy + C1)(2 σxy + C2) / ((μx² + μy² + C1)(σx² + σy² + C2)),
//   C1 = 0.01², C2 = 0.03²;
// - the mean over the pixels at least 5 from every edge (skimage crops that
//   border, where the window reaches past the image, before averaging).
#include <cstddef>
#include <vector>

#include "versor/image/image_file.hpp"

namespace versor::regression {

inline constexpr double kSsimSigma = 1.5;
inline constexpr int kSsimRadius = 5;  ///< int(3.5 * kSsimSigma + 0.5)

struct SsimMap {
    int width = 0, height = 0;
    std::vector<double> values;  ///< per pixel, rows from the top; meaningful where inside()
    /// Whether pixel (x, y) is one the mean is taken over: kSsimRadius or more from every edge.
    bool inside(int x, int y) const {
        return x >= kSsimRadius && y >= kSsimRadius && x < width - kSsimRadius && y < height - kSsimRadius;
    }
};

/// The SSIM of each pixel of two images of one size and channel count.
/// Images narrower or lower than 2·kSsimRadius + 1 pixels have no pixel
/// inside(): an empty map's mean is not defined.
SsimMap ssimMap(const image::ImageFile& a, const image::ImageFile& b);

/// The luma SSIM works on, per pixel, rows from the top.
std::vector<double> ssimLuma(const image::ImageFile& image);

}  // namespace versor::regression
