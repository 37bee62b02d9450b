#include "versor/image/png_codec.hpp"

#include <libdeflate.h>
#include <spng.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "versor/base/file_access.hpp"
#include "versor/base/limits.hpp"

namespace versor::image {

namespace {

// ---- writing ---------------------------------------------------------------

void putU32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

// A chunk: length, type, data, and the CRC-32 of type and data (clause 5.3).
void putChunk(std::vector<unsigned char>& out, const char (&type)[5], const unsigned char* data, std::size_t size) {
    putU32(out, std::uint32_t(size));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    if (size) out.insert(out.end(), data, data + size);
    putU32(out, std::uint32_t(libdeflate_crc32(0, out.data() + start, out.size() - start)));
}

// The Paeth predictor (clause 9.4).
inline unsigned char paeth(int a, int b, int c) {
    const int p = a + b - c;
    const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return static_cast<unsigned char>(a);
    return static_cast<unsigned char>(pb <= pc ? b : c);
}

// Row `cur` (with `prev` above it, zeros for the first row) filtered with
// filter type `type` (clause 9.2) into `out`.
void filterRow(int type, const unsigned char* cur, const unsigned char* prev, std::size_t n, std::size_t bpp,
               unsigned char* out) {
    switch (type) {
        case 0: std::memcpy(out, cur, n); return;
        case 1:
            for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<unsigned char>(cur[i] - (i >= bpp ? cur[i - bpp] : 0));
            return;
        case 2:
            for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<unsigned char>(cur[i] - prev[i]);
            return;
        case 3:
            for (std::size_t i = 0; i < n; ++i)
                out[i] = static_cast<unsigned char>(cur[i] - ((i >= bpp ? cur[i - bpp] : 0) + prev[i]) / 2);
            return;
        default:
            for (std::size_t i = 0; i < n; ++i)
                out[i] = static_cast<unsigned char>(
                    cur[i] - paeth(i >= bpp ? cur[i - bpp] : 0, prev[i], i >= bpp ? prev[i - bpp] : 0));
            return;
    }
}

// libpng's adaptive choice: the filter whose output, read as signed bytes,
// has the least sum of magnitudes; ties go to the lower filter type.
int adaptiveFilter(const unsigned char* cur, const unsigned char* prev, std::size_t n, std::size_t bpp,
                   std::vector<unsigned char>& scratch) {
    int best = 0;
    std::uint64_t bestSum = UINT64_MAX;
    scratch.resize(n);
    for (int type = 0; type < 5; ++type) {
        filterRow(type, cur, prev, n, bpp, scratch.data());
        std::uint64_t sum = 0;
        for (std::size_t i = 0; i < n; ++i) sum += scratch[i] < 128 ? scratch[i] : 256 - scratch[i];
        if (sum < bestSum) best = type, bestSum = sum;
    }
    return best;
}

int filterType(PngFilter filter) {
    switch (filter) {
        case PngFilter::None: return 0;
        case PngFilter::Sub: return 1;
        case PngFilter::Up: return 2;
        case PngFilter::Average: return 3;
        case PngFilter::Paeth: return 4;
        case PngFilter::Adaptive: return -1;
    }
    return 0;
}

// One compressor per level per encoder thread: allocating one costs more
// than compressing a small frame, and a compressor is not shared between
// threads (libdeflate.h).
struct CompressorDeleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};
libdeflate_compressor* compressorFor(int level) {
    thread_local std::array<std::unique_ptr<libdeflate_compressor, CompressorDeleter>, 10> compressors;
    auto& slot = compressors[std::size_t(level)];
    if (!slot) slot.reset(libdeflate_alloc_compressor(level));
    return slot.get();
}

// ---- reading ---------------------------------------------------------------

struct ContextDeleter {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

// What libspng's error means, in a sentence for a person.
std::string reasonFor(int error) {
    switch (error) {
        case SPNG_ESIGNATURE: return "it does not begin with the PNG signature";
        case SPNG_IO_EOF:
        case SPNG_EOF:
        case SPNG_EIDAT_TOO_SHORT: return "it is cut short (truncated)";
        case SPNG_ECHUNK_CRC: return "a chunk's CRC does not match its contents (the file is damaged)";
        case SPNG_EIDAT_STREAM:
        case SPNG_EZLIB: return "its compressed image data is damaged";
        case SPNG_ECHUNK_LIMITS:
        case SPNG_ECHUNK_STDLEN:
            return "a chunk declares more bytes than the file holds or a PNG chunk may have (it is truncated or corrupt)";
        case SPNG_EUSER_WIDTH:
        case SPNG_EUSER_HEIGHT:
        case SPNG_EWIDTH:
        case SPNG_EHEIGHT:
            return "its width or height is out of range; versor reads at most " + std::to_string(base::Limits::maxPixels) +
                   " pixels";
        case SPNG_EMEM: return "there is not enough memory to decode it";
        default: return std::string("it is not a valid PNG file (") + spng_strerror(error) + ")";
    }
}

// The file's text chunks, in the order they come, before the image data.
std::vector<std::pair<std::string, std::string>> textOf(spng_ctx* ctx) {
    std::vector<std::pair<std::string, std::string>> text;
    std::uint32_t n = 0;
    if (spng_get_text(ctx, nullptr, &n) != 0 || n == 0) return text;
    std::vector<spng_text> chunks(n);
    if (spng_get_text(ctx, chunks.data(), &n) != 0) return text;
    for (std::uint32_t i = 0; i < n; ++i)
        text.emplace_back(chunks[i].keyword, std::string(chunks[i].text, chunks[i].length));
    return text;
}

// 8- and 16-bit codes as 0..1, the way OpenImageIO converts them
// (convert_type: the code times the float reciprocal of its maximum), so both
// readers give the same float for every code.
float unitOf8(unsigned code) { return float(code) * (1.0f / 255.0f); }
float unitOf16(unsigned code) { return float(code) * (1.0f / 65535.0f); }

}  // namespace

base::Result<std::vector<unsigned char>> encodePng(const std::string& path, const Image& image,
                                                   const FrameMetadata& metadata, const EncodeOptions& options) {
    const int level = std::clamp(options.pngCompression, 0, 9);
    libdeflate_compressor* compressor = compressorFor(level);
    if (!compressor)
        return base::Error::system("cannot encode " + base::printable(path, kShownImagePathBytes) + ": out of memory");
    const std::size_t channels = std::size_t(image.fileChannels());
    const std::size_t rowBytes = std::size_t(image.width) * channels;
    // Rows in memory are the file's rows when the image holds just the
    // channels written (RGB frames, RGBA ones); an opaque RGBA image drops alpha.
    if (image.alpha && image.channels != 4)
        throw std::logic_error("encodePng(): an image with alpha has " + std::to_string(image.channels) + " channels in memory");
    const bool asStored = image.stride() == channels;
    const auto fileRow = [&](const std::uint8_t* src, unsigned char* to) {
        if (asStored) std::memcpy(to, src, rowBytes);
        else
            for (std::size_t x = 0; x < std::size_t(image.width); ++x) std::memcpy(to + x * 3, src + x * image.stride(), 3);
    };

    // The rows top-down, alpha dropped from opaque frames, each behind its
    // filter-type byte. The buffers stay with the encoder thread for its
    // next frame: clearing and freeing 2 x 2.7 MiB a 720p frame cost as
    // much as a tenth of the compression.
    thread_local std::vector<unsigned char> filtered;
    // The compressed data's room is the bound for incompressible input, but
    // only the pages deflate writes (a frame's 60 KiB of 2.7 MiB) are ever
    // touched: default-initialised, never cleared, so the rest stays unmapped.
    thread_local std::unique_ptr<unsigned char[]> compressed;
    thread_local std::size_t compressedRoom = 0;
    if (filtered.size() < (rowBytes + 1) * std::size_t(image.height)) filtered.resize((rowBytes + 1) * std::size_t(image.height));
    std::vector<unsigned char> prev(rowBytes, 0), cur(rowBytes), scratch;
    const int fixed = filterType(options.pngFilter);
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t* src = image.pixelFromTop(0, y);
        unsigned char* out = filtered.data() + std::size_t(y) * (rowBytes + 1);
        if (fixed == 0) {  // no filter: the row goes straight to its place
            out[0] = 0;
            fileRow(src, out + 1);
            continue;
        }
        fileRow(src, cur.data());
        const int type = fixed >= 0 ? fixed : adaptiveFilter(cur.data(), prev.data(), rowBytes, channels, scratch);
        out[0] = static_cast<unsigned char>(type);
        filterRow(type, cur.data(), prev.data(), rowBytes, channels, out + 1);
        std::swap(prev, cur);
    }
    const std::size_t filteredBytes = (rowBytes + 1) * std::size_t(image.height);
    const std::size_t bound = libdeflate_zlib_compress_bound(compressor, filteredBytes);
    if (compressedRoom < bound) {
        compressed.reset(new unsigned char[bound]);
        compressedRoom = bound;
    }
    const std::size_t compressedBytes =
        libdeflate_zlib_compress(compressor, filtered.data(), filteredBytes, compressed.get(), compressedRoom);

    std::vector<unsigned char> png;
    png.reserve(compressedBytes + 1024);
    static constexpr unsigned char kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    png.insert(png.end(), std::begin(kSignature), std::end(kSignature));
    std::vector<unsigned char> header;
    putU32(header, std::uint32_t(image.width));
    putU32(header, std::uint32_t(image.height));
    // Bit depth 8; colour type 6 (RGBA) or 2 (RGB); deflate, adaptive filtering, no interlace.
    header.insert(header.end(), {8, static_cast<unsigned char>(image.alpha ? 6 : 2), 0, 0, 0});
    putChunk(png, "IHDR", header.data(), header.size());
    // The frame's values are sRGB-encoded (the renderer encodes them), so the
    // file says so as OpenImageIO's writer did (libpng's
    // png_set_sRGB_gAMA_and_cHRM): sRGB with its rendering intent, and the
    // gAMA and cHRM the specification asks to accompany it (clause 11.3.3.5,
    // ISO/IEC 15948 Table 11.1 for the values), in libpng's order.
    std::vector<unsigned char> gamma;
    putU32(gamma, 45455);
    putChunk(png, "gAMA", gamma.data(), gamma.size());
    static constexpr unsigned char kAbsoluteColorimetric = 3;  // PNG_sRGB_INTENT_ABSOLUTE, as OpenImageIO asked
    putChunk(png, "sRGB", &kAbsoluteColorimetric, 1);
    std::vector<unsigned char> chromaticities;
    for (std::uint32_t v : {31270u, 32900u, 64000u, 33000u, 30000u, 60000u, 15000u, 6000u}) putU32(chromaticities, v);
    putChunk(png, "cHRM", chromaticities.data(), chromaticities.size());
    // tEXt (clause 11.3.4.3): keyword, a zero byte, the text. A keyword is
    // 1-79 bytes; the text holds no zero byte. versor's keys and values keep
    // that; anything else is cut there, as libpng did.
    for (const auto& [key, value] : metadata.text) {
        const std::string keyword = key.substr(0, std::min(key.find('\0'), std::size_t(79)));
        if (keyword.empty()) continue;
        std::vector<unsigned char> chunk(keyword.begin(), keyword.end());
        chunk.push_back(0);
        chunk.insert(chunk.end(), value.begin(), value.begin() + std::ptrdiff_t(std::min(value.find('\0'), value.size())));
        putChunk(png, "tEXt", chunk.data(), chunk.size());
    }
    putChunk(png, "IDAT", compressed.get(), compressedBytes);
    putChunk(png, "IEND", nullptr, 0);
    // A thread that wrote one huge picture (a sheet, an 8K frame) keeps no 100 MiB buffer.
    constexpr std::size_t kKeptBytes = std::size_t(64) << 20;
    if (filtered.size() > kKeptBytes) std::vector<unsigned char>().swap(filtered);
    if (compressedRoom > kKeptBytes) compressed.reset(), compressedRoom = 0;
    return png;
}

base::Result<ImageFile> decodePng(std::string_view bytes, const std::string& path, ImageContent content) {
    const std::string shown = base::printable(path, kShownImagePathBytes);
    const auto bad = [&](int error) { return base::Error::badInput("cannot read " + shown + ": " + reasonFor(error)); };
    if (const auto problem = pngStructureProblem(bytes)) return base::Error::badInput("cannot read " + shown + ": " + *problem);
    const std::unique_ptr<spng_ctx, ContextDeleter> owned(spng_ctx_new(0));
    spng_ctx* ctx = owned.get();
    if (!ctx) return base::Error::system("cannot read " + shown + ": out of memory");
    // Every CRC is checked, ancillary chunks' too (libspng would drop those
    // silently): a damaged frame is not whole. No chunk may claim more than
    // the file holds, and text chunks, however they inflate, at most 64 MiB.
    // The image's size is judged below, from the header, before any pixel.
    spng_set_crc_action(ctx, SPNG_CRC_ERROR, SPNG_CRC_ERROR);
    spng_set_chunk_limits(ctx, bytes.size(), std::size_t(64) << 20);
    if (const int e = spng_set_png_buffer(ctx, bytes.data(), bytes.size())) return bad(e);

    spng_ihdr ihdr{};
    if (const int e = spng_get_ihdr(ctx, &ihdr)) return bad(e);
    // Channels as OpenImageIO's reader gives them: grey 1, grey and alpha 2,
    // RGB and palette 3, RGBA 4; a tRNS chunk adds alpha.
    const bool grey = ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE || ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA;
    const bool ownAlpha = ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA || ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
    spng_trns trns{};
    const int trnsError = spng_get_trns(ctx, &trns);
    const bool alpha = ownAlpha || trnsError == 0;
    const int channelCount = (grey ? 1 : 3) + (alpha ? 1 : 0);
    // The header's word is not taken for what to allocate: a few bytes can
    // claim any size. Images as large as versor's largest frame are read.
    if (std::int64_t(ihdr.width) * ihdr.height > base::Limits::maxPixels)
        return base::Error::badInput("cannot read " + shown + ": it claims " + std::to_string(ihdr.width) + "x" +
                                     std::to_string(ihdr.height) + " pixels of " + std::to_string(channelCount) +
                                     " channels; versor reads at most " + std::to_string(base::Limits::maxPixels) +
                                     " pixels of 1 to 4 channels");
    if (trnsError != 0 && trnsError != SPNG_ECHUNKAVAIL) return bad(trnsError);

    ImageFile image;
    image.width = int(ihdr.width);
    image.height = int(ihdr.height);
    image.channels = channelCount;
    image.alphaChannel = alpha ? image.channels - 1 : -1;
    image.straightAlpha = alpha;  // PNG's colour is straight by definition (clause 4.3)
    image.text = textOf(ctx);
    if (content == ImageContent::Header) return image;

    // Every pixel goes through libspng's RGBA8 or RGBA16 (which expands
    // palette, grey and tRNS), a row at a time, so decoding costs one row
    // of memory beyond the floats asked for.
    const bool sixteen = ihdr.bit_depth == 16;
    const int format = sixteen ? SPNG_FMT_RGBA16 : SPNG_FMT_RGBA8;
    const std::size_t rowBytes = std::size_t(ihdr.width) * (sixteen ? 8 : 4);
    std::array<int, 4> pick{};  // which of R, G, B, A each channel is
    if (grey) pick = {0, 3, 0, 0};
    else pick = {0, 1, 2, 3};
    const std::size_t channels = std::size_t(image.channels);
    const std::size_t width = ihdr.width;
    if (content == ImageContent::Pixels) image.pixels.resize(width * ihdr.height * channels);
    const auto keep = [&](const unsigned char* row, std::size_t y) {
        if (content != ImageContent::Pixels) return;
        float* out = image.pixels.data() + y * width * channels;
        for (std::size_t x = 0; x < width; ++x)
            for (std::size_t c = 0; c < channels; ++c) {
                const std::size_t i = x * 4 + std::size_t(pick[c]);
                std::uint16_t v16;
                if (sixteen) std::memcpy(&v16, row + i * 2, 2);
                *out++ = sixteen ? unitOf16(v16) : unitOf8(row[i]);
            }
    };
    if (ihdr.interlace_method == SPNG_INTERLACE_NONE) {
        if (const int e = spng_decode_image(ctx, nullptr, 0, format, SPNG_DECODE_TRNS | SPNG_DECODE_PROGRESSIVE)) return bad(e);
        std::vector<unsigned char> row(rowBytes);
        for (std::size_t y = 0;; ++y) {
            const int e = spng_decode_row(ctx, row.data(), row.size());
            if (e != 0 && e != SPNG_EOI) return bad(e);
            if (y < ihdr.height) keep(row.data(), y);  // the call that gives the last row says SPNG_EOI
            if (e == SPNG_EOI) break;
        }
    } else {  // Adam7 comes a pass at a time: the whole image, then its rows
        std::vector<unsigned char> all(rowBytes * ihdr.height);
        if (const int e = spng_decode_image(ctx, all.data(), all.size(), format, SPNG_DECODE_TRNS)) return bad(e);
        for (std::size_t y = 0; y < ihdr.height; ++y) keep(all.data() + y * rowBytes, y);
    }
    // The chunks after the image data, up to IEND: a file cut short there is not whole.
    if (const int e = spng_decode_chunks(ctx)) return bad(e);
    return image;
}

}  // namespace versor::image
