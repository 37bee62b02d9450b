// PNG encoders and decoders side by side, on the frames versor writes: a
// W1 render at 1280x720 (drawn first by the versor binary) for encoding,
// the goldens for decoding. One thread, each measurement the median of
// `--runs` passes over every frame, in the thread's CPU time. Prints two tables; never fails on time.
//
// Encoders: OpenImageIO (what versor used before), libpng and libspng
// called directly (both compress with zlib), and versor's own writer
// (image::encodePng: libdeflate). Decoders: OpenImageIO and versor's reader
// (image::decodePng: libspng).
//
//   png_bench [--versor build/bin/versor] [--workload bench/workloads/w1-icosphere-20k.toml]
//             [--goldens tests/golden] [--frames 12] [--runs 3]
#include <png.h>
#include <spng.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "versor/base/file_access.hpp"
#include "versor/image/image_library.hpp"
#include "versor/image/png_codec.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using versor::image::Image;
using versor::image::PngFilter;
using Bytes = std::vector<unsigned char>;

namespace {

std::string readFile(const fs::path& p) {
    auto bytes = versor::base::readWholeFile(p, std::size_t(1) << 30);
    if (!bytes) {
        std::fprintf(stderr, "png_bench: %s\n", bytes.error().message.c_str());
        std::exit(1);
    }
    return *bytes;
}

// A decoded PNG back as a frame (bottom-up rows, RGBA or RGB), as the renderer hands it over.
Image frameOf(const versor::image::ImageFile& f) {
    Image image{f.width, f.height, f.channels == 4, {}, f.channels == 4 ? 4 : 3};
    image.pixels.resize(image.byteCount());
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            unsigned char* p = image.pixels.data() + std::size_t(f.height - 1 - y) * image.rowBytes() + std::size_t(x) * image.stride();
            for (int c = 0; c < image.channels; ++c)
                p[c] = c < f.channels ? static_cast<unsigned char>(f.pixels[(std::size_t(y) * std::size_t(f.width) + std::size_t(x)) *
                                                                                 std::size_t(f.channels) + std::size_t(c)] * 255 + 0.5f)
                                      : 255;
        }
    return image;
}

// The frame's rows top-down in its file channels, which libpng and libspng take.
std::vector<unsigned char> packedRows(const Image& image) {
    const std::size_t channels = std::size_t(image.fileChannels());
    std::vector<unsigned char> rows(std::size_t(image.width) * std::size_t(image.height) * channels);
    unsigned char* o = rows.data();
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const unsigned char* p = image.pixelFromTop(x, y);
            for (std::size_t c = 0; c < channels; ++c) *o++ = p[c];
        }
    return rows;
}

Bytes libpngEncode(const Image& image, int level, int filter) {
    Bytes out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return {};
    }
    png_set_write_fn(
        png, &out,
        [](png_structp p, png_bytep data, png_size_t n) {
            auto* o = static_cast<Bytes*>(png_get_io_ptr(p));
            o->insert(o->end(), data, data + n);
        },
        [](png_structp) {});
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8,
                 image.alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, level);
    png_set_filter(png, 0, filter);
    png_write_info(png, info);
    const std::vector<unsigned char> rows = packedRows(image);
    const std::size_t stride = std::size_t(image.width) * std::size_t(image.fileChannels());
    for (int y = 0; y < image.height; ++y) png_write_row(png, rows.data() + std::size_t(y) * stride);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return out;
}

Bytes spngEncode(const Image& image, int level, int filter) {
    spng_ctx* ctx = spng_ctx_new(SPNG_CTX_ENCODER);
    spng_set_option(ctx, SPNG_ENCODE_TO_BUFFER, 1);
    spng_set_option(ctx, SPNG_IMG_COMPRESSION_LEVEL, level);
    spng_set_option(ctx, SPNG_FILTER_CHOICE, filter);
    spng_ihdr ihdr{};
    ihdr.width = std::uint32_t(image.width);
    ihdr.height = std::uint32_t(image.height);
    ihdr.bit_depth = 8;
    ihdr.color_type = image.alpha ? SPNG_COLOR_TYPE_TRUECOLOR_ALPHA : SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx, &ihdr);
    std::vector<unsigned char> rows = packedRows(image);
    Bytes out;
    if (spng_encode_image(ctx, rows.data(), rows.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE) == 0) {
        std::size_t size = 0;
        int error = 0;
        void* png = spng_get_png_buffer(ctx, &size, &error);
        if (png) {
            out.assign(static_cast<unsigned char*>(png), static_cast<unsigned char*>(png) + size);
            std::free(png);
        }
    }
    spng_ctx_free(ctx);
    return out;
}

// The encoding thread's own CPU time: on a shared machine wall time counts
// the other processes too, and the encoders run on one thread each anyway.
double threadMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double medianMs(std::vector<double> runs) {
    std::sort(runs.begin(), runs.end());
    return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"png_bench: PNG encoders and decoders on versor's frames"};
    std::string versor = "build/bin/versor", workload = "bench/workloads/w1-icosphere-20k.toml", goldens = "tests/golden";
    int frameCount = 12, runs = 3;
    app.add_option("--versor", versor);
    app.add_option("--workload", workload);
    app.add_option("--goldens", goldens);
    app.add_option("--frames", frameCount);
    app.add_option("--runs", runs);
    CLI11_PARSE(app, argc, argv);

    // The frames: every tenth of W1's, as versor draws and writes them.
    const fs::path scratch = fs::temp_directory_path() / ("png_bench." + std::to_string(::getpid()));
    const std::string command = versor + " render " + workload + " -q --frames 0-" + std::to_string(frameCount * 10 - 1) +
                                ":10 -o " + scratch.string();
    if (std::system(command.c_str()) != 0) {
        std::fprintf(stderr, "png_bench: %s failed\n", command.c_str());
        return 1;
    }
    std::vector<Image> frames;
    for (const auto& entry : fs::directory_iterator(scratch))
        if (entry.path().extension() == ".png") {
            const auto f = versor::image::decodePng(readFile(entry.path()), entry.path().string(), versor::image::ImageContent::Pixels);
            if (f) frames.push_back(frameOf(*f));
        }
    fs::remove_all(scratch);
    if (frames.empty()) return 1;

    struct Encoder {
        std::string name;
        int level;
        std::string filter;
        std::function<Bytes(const Image&)> encode;
    };
    std::vector<Encoder> encoders;
    const versor::image::FrameMetadata none;
    for (const int level : {1, 3, 6}) {
        encoders.push_back({"OpenImageIO (zlib)", level, "none", [level, &none](const Image& f) {
                                return *versor::image::imageLibrary().encode("f.png", f, none, {level, PngFilter::None});
                            }});
        encoders.push_back({"libpng (zlib)", level, "none", [level](const Image& f) { return libpngEncode(f, level, PNG_FILTER_NONE); }});
        encoders.push_back({"libspng (zlib)", level, "none",
                            [level](const Image& f) { return spngEncode(f, level, SPNG_FILTER_CHOICE_NONE); }});
        encoders.push_back({"versor (libdeflate)", level, "none", [level, &none](const Image& f) {
                                return *versor::image::encodePng("f.png", f, none, {level, PngFilter::None});
                            }});
    }
    for (const auto& [name, filter] : {std::pair{"up", PngFilter::Up}, {"paeth", PngFilter::Paeth}, {"adaptive", PngFilter::Adaptive}})
        encoders.push_back({"versor (libdeflate)", 6, name, [filter = filter, &none](const Image& f) {
                                return *versor::image::encodePng("f.png", f, none, {6, filter});
                            }});
    for (const int level : {4, 5})
        encoders.push_back({"versor (libdeflate)", level, "none", [level, &none](const Image& f) {
                                return *versor::image::encodePng("f.png", f, none, {level, PngFilter::None});
                            }});
    encoders.push_back({"versor (libdeflate)", 9, "none", [&none](const Image& f) {
                            return *versor::image::encodePng("f.png", f, none, {9, PngFilter::None});
                        }});

    std::printf("PNG encoding, %zu W1 frames of %dx%d, one thread, CPU ms, median of %d runs\n\n", frames.size(), frames[0].width,
                frames[0].height, runs);
    std::printf("| encoder | level | filter | ms/frame | KiB/frame |\n|---|---|---|---|---|\n");
    for (const Encoder& e : encoders) {
        std::vector<double> times;
        double bytes = 0;
        for (int run = 0; run < runs; ++run) {
            bytes = 0;
            const double start = threadMs();
            for (const Image& f : frames) bytes += double(e.encode(f).size());
            times.push_back((threadMs() - start) / double(frames.size()));
        }
        std::printf("| %s | %d | %s | %.2f | %.1f |\n", e.name.c_str(), e.level, e.filter.c_str(), medianMs(times),
                    bytes / double(frames.size()) / 1024);
    }

    // Decoding: every golden, and the W1 frames as versor writes them.
    std::vector<std::pair<std::string, std::string>> goldenFiles, frameFiles;
    for (const auto& entry : fs::recursive_directory_iterator(goldens))
        if (entry.path().extension() == ".png") goldenFiles.emplace_back(entry.path().string(), readFile(entry.path()));
    for (const Image& f : frames) {
        const Bytes b = *versor::image::encodePng("f.png", f, none, {});
        frameFiles.emplace_back("f.png", std::string(b.begin(), b.end()));
    }
    std::printf("\nPNG decoding to float pixels, one thread, CPU ms, median of %d runs\n\n", runs);
    std::printf("| files | decoder | ms/file |\n|---|---|---|\n");
    for (const auto& [label, files] : {std::pair{"goldens", &goldenFiles}, {"W1 frames", &frameFiles}})
        for (const bool ours : {false, true}) {
            std::vector<double> times;
            for (int run = 0; run < runs; ++run) {
                const double start = threadMs();
                for (const auto& [name, bytes] : *files) {
                    const auto f = ours ? versor::image::decodePng(bytes, name, versor::image::ImageContent::Pixels)
                                        : versor::image::imageLibrary().decode(bytes, name, versor::image::ImageContent::Pixels);
                    if (!f) return 1;
                }
                times.push_back((threadMs() - start) / double(files->size()));
            }
            std::printf("| %s (%zu) | %s | %.2f |\n", label, files->size(), ours ? "versor (libspng)" : "OpenImageIO (libpng)",
                        medianMs(times));
        }
    return 0;
}
