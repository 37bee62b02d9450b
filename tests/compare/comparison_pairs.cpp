// versor_comparison_pairs: the image pairs the comparison tests share, and
// versor's own answer on one pair for the tests that ask another program.
//   versor_comparison_pairs pairs DIR      writes DIR/NAME-a.png and NAME-b.png
//   versor_comparison_pairs antialiased A B
//       prints "x y" (from the top left) for each pixel whose stored values
//       differ and that AntialiasingRule forgives, rows in order
// The pairs are drawn here, each pixel the coverage of a shape (4x4 samples)
// rounded to 8 bits: anti-aliased edges moved by a fraction of a pixel, as a
// small change of a rotation moves them, beside changes that are no
// anti-aliasing (noise, isolated pixels, a block of another colour).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "versor/image/image_file.hpp"
#include "versor/image/image_writing.hpp"
#include "versor/regression/antialiasing.hpp"

namespace {
using namespace versor;

struct Canvas {
    int width, height;
    bool alpha;
    std::vector<std::array<double, 4>> rgba;  // rows from the top, 0..1
    Canvas(int w, int h, bool a, std::array<double, 4> fill) : width(w), height(h), alpha(a), rgba(std::size_t(w * h), fill) {}

    // Paints `colour` over each pixel by the share of its 4x4 samples inside `shape`.
    void paint(const std::function<bool(double, double)>& shape, std::array<double, 4> colour) {
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                int inside = 0;
                for (int sy = 0; sy < 4; ++sy)
                    for (int sx = 0; sx < 4; ++sx) inside += shape(x + (sx + 0.5) / 4, y + (sy + 0.5) / 4) ? 1 : 0;
                const double c = inside / 16.0;
                auto& px = rgba[std::size_t(y * width + x)];
                if (alpha) {
                    // "over" in straight colour: the coverage becomes alpha.
                    const double a = c * colour[3] + px[3] * (1 - c * colour[3]);
                    for (int k = 0; k < 3; ++k)
                        px[std::size_t(k)] = a > 0 ? (colour[std::size_t(k)] * c * colour[3] + px[std::size_t(k)] * px[3] * (1 - c * colour[3])) / a : 0;
                    px[3] = a;
                } else {
                    for (int k = 0; k < 3; ++k) px[std::size_t(k)] = colour[std::size_t(k)] * c + px[std::size_t(k)] * (1 - c);
                }
            }
    }

    bool write(const std::string& path) const {
        image::Image out;
        out.width = width, out.height = height, out.alpha = alpha, out.channels = 4;
        out.pixels.resize(out.byteCount());
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                for (int k = 0; k < 4; ++k) {
                    const double v = rgba[std::size_t(y * width + x)][std::size_t(k)];
                    out.pixels[std::size_t((height - 1 - y) * width + x) * 4 + std::size_t(k)] =
                        std::uint8_t(std::lround(std::fmin(std::fmax(v, 0.0), 1.0) * 255));
                }
        const auto written = image::writeImageFile(path, out, {}, {});
        if (!written) std::fprintf(stderr, "%s\n", written.error().message.c_str());
        return bool(written);
    }
};

// A repeatable sequence in 0..1 (a 64-bit LCG), so that every run draws the same noise.
struct Random {
    std::uint64_t state;
    double next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return double(state >> 11) / double(1ULL << 53);
    }
};

auto disc(double cx, double cy, double r) {
    return [=](double x, double y) { return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r; };
}
auto halfPlane(double nx, double ny, double d) {
    return [=](double x, double y) { return nx * x + ny * y <= d; };
}

bool writePairs(const std::string& dir) {
    const std::array<double, 4> light{0.94, 0.94, 0.96, 1}, dark{0.15, 0.18, 0.25, 1}, orange{0.86, 0.55, 0.24, 1},
        blue{0.2, 0.55, 0.85, 1}, clear{0, 0, 0, 0};
    bool ok = true;
    const auto pair = [&](const std::string& name, const Canvas& a, const Canvas& b) {
        ok = a.write(dir + "/" + name + "-a.png") && b.write(dir + "/" + name + "-b.png") && ok;
    };
    {  // a disc moved by a third of a pixel
        Canvas a(96, 80, false, light), b = a;
        a.paint(disc(40, 40, 20), dark), b.paint(disc(40.35, 40.2, 20), dark);
        pair("disc-moved", a, b);
    }
    {  // a slanted edge moved by 0.4 pixels along its normal
        Canvas a(80, 64, false, dark), b = a;
        a.paint(halfPlane(0.96, 0.28, 40), orange), b.paint(halfPlane(0.96, 0.28, 40.4), orange);
        pair("edge-moved", a, b);
    }
    {  // a disc grown by half a pixel, colour on colour
        Canvas a(72, 72, false, blue), b = a;
        a.paint(disc(36, 35, 20), orange), b.paint(disc(36, 35, 20.5), orange);
        pair("disc-grown", a, b);
    }
    {  // thin bars turned by half a degree
        Canvas a(96, 64, false, light), b = a;
        for (int k = 0; k < 8; ++k) {
            const double d = 10.0 + 10 * k, t = 0.5 * 3.14159265358979 / 180;
            a.paint([=](double x, double y) { return std::fabs(x - d - 0.02 * y) < 0.9; }, dark);
            b.paint([=](double x, double y) { return std::fabs(x - d - (0.02 + t) * y) < 0.9; }, dark);
        }
        pair("bars-turned", a, b);
    }
    {  // an anti-aliased checkerboard moved by a quarter of a pixel
        Canvas a(64, 64, false, light), b = a;
        const auto checker = [](double ox) {
            return [=](double x, double y) { return (int(std::floor((x - ox) / 7.3)) + int(std::floor(y / 7.3))) % 2 == 0; };
        };
        a.paint(checker(0.3), blue), b.paint(checker(0.55), blue);
        pair("checker-moved", a, b);
    }
    {  // a transparent frame: a disc's coverage in alpha, moved
        Canvas a(64, 64, true, clear), b = a;
        a.paint(disc(30, 31, 18), orange), b.paint(disc(30.4, 31.3, 18), orange);
        pair("alpha-disc-moved", a, b);
    }
    {  // noise everywhere, a tenth of its pixels changed by a few levels: no anti-aliasing in sight
        Canvas a(64, 48, false, light);
        Random r{7};
        for (auto& px : a.rgba)
            for (int k = 0; k < 3; ++k) px[std::size_t(k)] = r.next();
        Canvas b = a;
        for (auto& px : b.rgba)
            if (r.next() < 0.1)
                for (int k = 0; k < 3; ++k) px[std::size_t(k)] = std::fmin(1, px[std::size_t(k)] + 4 / 255.0 * r.next());
        pair("noise", a, b);
    }
    {  // a flat field with isolated pixels changed, beside a disc moved: some forgiven, some not
        Canvas a(80, 64, false, light), b = a;
        a.paint(disc(50, 30, 12), blue), b.paint(disc(50.3, 30, 12), blue);
        Random r{11};
        for (int k = 0; k < 30; ++k) {
            auto& px = b.rgba[std::size_t(int(r.next() * 80 * 64))];
            px = {r.next(), r.next(), r.next(), 1};
        }
        pair("disc-and-specks", a, b);
    }
    {  // a smooth gradient, one block of it a few levels lighter
        Canvas a(64, 64, false, light);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) a.rgba[std::size_t(y * 64 + x)] = {x / 63.0, y / 63.0, 0.5, 1};
        Canvas b = a;
        for (int y = 20; y < 36; ++y)
            for (int x = 12; x < 40; ++x)
                for (int k = 0; k < 3; ++k) b.rgba[std::size_t(y * 64 + x)][std::size_t(k)] += 6 / 255.0;
        pair("gradient-block", a, b);
    }
    {  // two discs: one moved, one recoloured (a real change)
        Canvas a(96, 64, false, dark), b = a;
        a.paint(disc(24, 32, 14), orange), b.paint(disc(24.45, 32, 14), orange);
        a.paint(disc(70, 32, 14), blue), b.paint(disc(70, 32, 14), {0.3, 0.6, 0.8, 1});
        pair("moved-and-recoloured", a, b);
    }
    return ok;
}

int listAntialiased(const std::string& pathA, const std::string& pathB) {
    const auto a = image::readImageFile(pathA, image::FinalSymlink::Follow, image::ImageContent::Pixels);
    const auto b = image::readImageFile(pathB, image::FinalSymlink::Follow, image::ImageContent::Pixels);
    if (!a || !b) {
        std::fprintf(stderr, "%s\n", (!a ? a.error() : b.error()).message.c_str());
        return 2;
    }
    if (a->width != b->width || a->height != b->height || a->channels != b->channels) {
        std::fprintf(stderr, "the images are not comparable\n");
        return 2;
    }
    const regression::AntialiasingRule rule(*a, *b);
    const std::size_t n = std::size_t(a->channels);
    // A pixel differs as versor's comparison sees it at fail = 0: a channel
    // of the colour over black, or alpha, is not equal (two clear pixels of
    // different colour are the same).
    const auto value = [&](const image::ImageFile& i, std::size_t p, std::size_t c) {
        const float* px = i.pixels.data() + p * n;
        const bool scale = i.straightAlpha && i.alphaChannel >= 0 && int(c) != i.alphaChannel;
        return scale ? px[c] * px[i.alphaChannel] : px[c];
    };
    for (std::size_t p = 0; p < std::size_t(a->width) * std::size_t(a->height); ++p) {
        bool differs = false;
        for (std::size_t c = 0; c < n; ++c) differs = differs || value(*a, p, c) != value(*b, p, c);
        if (differs && rule.forgives(p)) std::printf("%zu %zu\n", p % std::size_t(a->width), p / std::size_t(a->width));
    }
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 2 && args[0] == "pairs") return writePairs(args[1]) ? 0 : 3;
    if (args.size() == 3 && args[0] == "antialiased") return listAntialiased(args[1], args[2]);
    std::fprintf(stderr, "usage: versor_comparison_pairs pairs DIR | antialiased A B\n");
    return 2;
}
