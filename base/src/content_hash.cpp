#include "versor/base/content_hash.hpp"

#include <xxhash.h>

#include <cstdio>
#include <new>
#include <vector>

#include "versor/base/file_access.hpp"

namespace versor::base {

namespace {
std::string hexOf(XXH128_hash_t hash) {
    char text[33];
    std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(hash.high64),
                  static_cast<unsigned long long>(hash.low64));
    return text;
}
}  // namespace

std::string hashBytes(std::string_view bytes) { return hexOf(XXH3_128bits(bytes.data(), bytes.size())); }

struct StreamingHash::State {
    XXH3_state_t* xxh = nullptr;
};

StreamingHash::StreamingHash() : state_(std::make_unique<State>()) {
    state_->xxh = XXH3_createState();
    if (!state_->xxh) throw std::bad_alloc();
    XXH3_128bits_reset(state_->xxh);
}

StreamingHash::~StreamingHash() { XXH3_freeState(state_->xxh); }

void StreamingHash::update(std::string_view bytes) { XXH3_128bits_update(state_->xxh, bytes.data(), bytes.size()); }

std::string StreamingHash::hex() const { return hexOf(XXH3_128bits_digest(state_->xxh)); }

Result<std::string> hashFile(const std::filesystem::path& path) {
    Result<InputFile> file = InputFile::open(path);
    if (!file) return std::move(file).error();
    StreamingHash hash;
    std::vector<char> buffer(1 << 20);
    for (;;) {
        const Result<std::size_t> n = file->read(buffer.data(), buffer.size());
        if (!n) return n.error();
        if (*n == 0) break;
        hash.update(std::string_view(buffer.data(), *n));
    }
    return hash.hex();
}

bool isHashText(std::string_view text) {
    return text.size() == 32 && text.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

}  // namespace versor::base
