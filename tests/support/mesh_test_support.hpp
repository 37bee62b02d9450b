#pragma once
// Helpers for the mesh reader tests: a scratch folder in the build tree,
// writers of binary fixtures, base64 for data: URIs, parsing with the message
// kept, and checks that print the text they searched.
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <doctest/doctest.h>
#include <glm/geometric.hpp>

#include "versor/io/mesh_formats.hpp"
#include "versor/scene/mesh.hpp"
#include "text_checks.hpp"  // CHECK_CONTAINS, CHECK_NOT_CONTAINS

namespace versor::test {

namespace fs = std::filesystem;

/// A folder of its own under the build tree for one test, emptied first and
/// removed afterwards.
class ScratchFolder {
public:
    explicit ScratchFolder(const std::string& name)
        : path_(fs::path(VERSOR_TEST_SCRATCH_DIR) / (name + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
        path_ = fs::canonical(path_);
    }
    ~ScratchFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;

    const fs::path& path() const { return path_; }
    /// Writes `bytes` to `name` (folders made as needed); returns its path.
    fs::path write(const std::string& name, const std::string& bytes) const {
        const fs::path file = path_ / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }

private:
    fs::path path_;
};

/// Little- or big-endian binary data, written value by value.
class Bytes {
public:
    explicit Bytes(bool bigEndian = false) : big_(bigEndian) {}
    Bytes& text(std::string_view s) { out_ += s; return *this; }
    Bytes& u8(std::uint8_t v) { return put(v, 1); }
    Bytes& u16(std::uint16_t v) { return put(v, 2); }
    Bytes& u32(std::uint32_t v) { return put(v, 4); }
    Bytes& i16(std::int16_t v) { return put(std::uint16_t(v), 2); }
    Bytes& i32(std::int32_t v) { return put(std::uint32_t(v), 4); }
    Bytes& f32(float v) { return put(std::bit_cast<std::uint32_t>(v), 4); }
    Bytes& f64(double v) { return put(std::bit_cast<std::uint64_t>(v), 8); }
    Bytes& vec3(float x, float y, float z) { return f32(x).f32(y).f32(z); }
    /// Zero bytes up to a multiple of four (GLB chunks), or `fill`.
    Bytes& pad4(char fill = '\0') {
        while (out_.size() % 4) out_ += fill;
        return *this;
    }
    const std::string& str() const { return out_; }
    std::size_t size() const { return out_.size(); }

private:
    Bytes& put(std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) out_ += char((v >> (8 * (big_ ? n - 1 - i : i))) & 0xff);
        return *this;
    }
    bool big_;
    std::string out_;
};

inline std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        std::uint32_t n = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
        if (i + 1 < bytes.size()) n |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
        if (i + 2 < bytes.size()) n |= std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
        out += digits[(n >> 18) & 63];
        out += digits[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? digits[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? digits[n & 63] : '=';
    }
    return out;
}

/// A GLB container of `json` and, when not empty, a BIN chunk of `bin`.
inline std::string glb(const std::string& json, const std::string& bin = {}) {
    Bytes jsonChunk;
    jsonChunk.text(json).pad4(' ');
    Bytes binChunk;
    binChunk.text(bin).pad4();
    const std::size_t length = 12 + 8 + jsonChunk.size() + (bin.empty() ? 0 : 8 + binChunk.size());
    Bytes out;
    out.text("glTF").u32(2).u32(std::uint32_t(length));
    out.u32(std::uint32_t(jsonChunk.size())).text("JSON").text(jsonChunk.str());
    if (!bin.empty()) out.u32(std::uint32_t(binChunk.size())).text("BIN").u8(0).text(binChunk.str());
    return out.str();
}

struct Parsed {
    std::optional<scene::Mesh> mesh;
    std::string error;
};

/// Parses bytes as `format`, named `name` in messages, reading no other file.
inline Parsed parse(const std::string& bytes, io::MeshFormat format, std::size_t maxTriangles = 1'000'000,
                    const std::string& name = "test") {
    Parsed out;
    out.mesh = io::parseMesh(bytes, format, io::MeshSource{.name = name, .folder = {}, .policy = nullptr},
                                maxTriangles, out.error);
    return out;
}

/// Every normal unit, every position finite.
inline void checkWellFormed(const scene::Mesh& mesh) {
    REQUIRE(mesh.triangleCount() > 0);
    for (const scene::Vertex& v : mesh.vertices) {
        CHECK(std::isfinite(v.position.x));
        CHECK(std::isfinite(v.position.y));
        CHECK(std::isfinite(v.position.z));
        CHECK(glm::length(v.normal) == doctest::Approx(1.0).epsilon(1e-5));
    }
    for (const std::uint32_t i : mesh.indices) CHECK(i < mesh.vertices.size());
}

/// The unit normal of triangle `t` by its winding.
inline glm::vec3 faceNormal(const scene::Mesh& mesh, std::size_t t) {
    const glm::vec3 a = mesh.vertices[mesh.indices[3 * t]].position, b = mesh.vertices[mesh.indices[3 * t + 1]].position,
                    c = mesh.vertices[mesh.indices[3 * t + 2]].position;
    return glm::normalize(glm::cross(b - a, c - a));
}

}  // namespace versor::test
