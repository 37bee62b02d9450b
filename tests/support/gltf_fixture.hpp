#pragma once
// Small glTF 2.0 files made in the tests: binary data packed into one buffer
// (a base64 data: URI), accessors over it, and the JSON of nodes, meshes and
// animations written by each test. The expected values of a test come from
// closed forms in the test, never from reading the file back with versor.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace versor::test {

class GltfFixture {
public:
    /// An accessor of float components ("SCALAR", "VEC3", "VEC4"); its index.
    int floats(const std::vector<float>& values, const std::string& type, bool minMax = false) {
        const int components = componentsOf(type);
        std::string extra;
        if (minMax) {  // POSITION accessors must give min and max
            std::string lo = "[", hi = "[";
            for (int c = 0; c < components; ++c) {
                float mn = values[std::size_t(c)], mx = mn;
                for (std::size_t i = std::size_t(c); i < values.size(); i += std::size_t(components))
                    mn = std::min(mn, values[i]), mx = std::max(mx, values[i]);
                lo += (c ? "," : "") + number(mn);
                hi += (c ? "," : "") + number(mx);
            }
            extra = ",\"min\":" + lo + "],\"max\":" + hi + "]";
        }
        return add(values.data(), values.size() * 4, 5126, values.size() / std::size_t(components), type, false, extra);
    }
    /// Normalized (or not) signed shorts, for quantized rotation keys.
    int shorts(const std::vector<std::int16_t>& values, const std::string& type, bool normalized = true) {
        return add(values.data(), values.size() * 2, 5122, values.size() / std::size_t(componentsOf(type)), type, normalized, "");
    }
    int bytes(const std::vector<std::int8_t>& values, const std::string& type, bool normalized = true) {
        return add(values.data(), values.size(), 5120, values.size() / std::size_t(componentsOf(type)), type, normalized, "");
    }
    /// A sparse float accessor of `count` elements: over the elements of
    /// accessor `base` (or zeros when base < 0), `values` at `at` (unsigned
    /// shorts, as written: not checked here, so tests can break them).
    int sparseFloats(std::size_t count, const std::string& type, int base, const std::vector<std::uint16_t>& at,
                     const std::vector<float>& values) {
        const int indexView = rawView(at.data(), at.size() * 2), valueView = rawView(values.data(), values.size() * 4);
        std::string json = "{";
        if (base >= 0) json += "\"bufferView\":" + std::to_string(viewOf_[std::size_t(base)]) + ",";
        json += "\"componentType\":5126,\"count\":" + std::to_string(count) + ",\"type\":\"" + type +
                "\",\"sparse\":{\"count\":" + std::to_string(at.size()) + ",\"indices\":{\"bufferView\":" +
                std::to_string(indexView) + ",\"componentType\":5123},\"values\":{\"bufferView\":" + std::to_string(valueView) + "}}}";
        accessors_.push_back(json);
        viewOf_.push_back(-1);
        return int(accessors_.size()) - 1;
    }
    /// Unsigned bytes and shorts (joints; with `normalized`, weights and colours).
    int ubytes(const std::vector<std::uint8_t>& values, const std::string& type, bool normalized = false) {
        return add(values.data(), values.size(), 5121, values.size() / std::size_t(componentsOf(type)), type, normalized, "");
    }
    int ushorts(const std::vector<std::uint16_t>& values, const std::string& type, bool normalized = false) {
        return add(values.data(), values.size() * 2, 5123, values.size() / std::size_t(componentsOf(type)), type, normalized, "");
    }
    /// A bufferView of raw bytes (an embedded image); its index.
    int view(const std::vector<unsigned char>& bytes) { return rawView(bytes.data(), bytes.size()); }
    int indices(const std::vector<std::uint16_t>& values) {
        return add(values.data(), values.size() * 2, 5123, values.size(), "SCALAR", false, "");
    }

    /// A mesh of one triangle in the z = 0 plane, (0,0)-(1,0)-(0,1); its mesh index.
    int triangleMesh() {
        const int position = floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3", true);
        meshes_.push_back("{\"primitives\":[{\"attributes\":{\"POSITION\":" + std::to_string(position) + "}}]}");
        return int(meshes_.size()) - 1;
    }

    /// A mesh written by the test (its primitives' JSON); its index.
    int mesh(const std::string& json) {
        meshes_.push_back(json);
        return int(meshes_.size()) - 1;
    }
    /// The contents of the file's "materials" array.
    std::string materials;
    /// More top-level members, written as they are ("\"skins\":[...],\"images\":[...]").
    std::string topLevel;

    /// The whole file: `nodes`, `animations` and `scenes` are JSON arrays'
    /// contents as the test writes them.
    std::string json(const std::string& nodes, const std::string& animations, const std::string& scenes = "") const {
        std::string out = "{\"asset\":{\"version\":\"2.0\"},";
        if (!scenes.empty()) out += "\"scene\":0,\"scenes\":[" + scenes + "],";
        out += "\"nodes\":[" + nodes + "],";
        out += "\"meshes\":[" + join(meshes_) + "],";
        if (!materials.empty()) out += "\"materials\":[" + materials + "],";
        if (!topLevel.empty()) out += topLevel + ",";
        if (!animations.empty()) out += "\"animations\":[" + animations + "],";
        out += "\"accessors\":[" + join(accessors_) + "],";
        out += "\"bufferViews\":[" + join(views_) + "],";
        out += "\"buffers\":[{\"byteLength\":" + std::to_string(bin_.size()) +
               ",\"uri\":\"data:application/octet-stream;base64," + base64(bin_) + "\"}]}";
        return out;
    }

    static std::string base64(const std::vector<unsigned char>& bytes) {
        static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        std::string out;
        for (std::size_t i = 0; i < bytes.size(); i += 3) {
            const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
            std::uint32_t v = 0;
            for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? bytes[i + k] : 0u);
            for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(v >> (18 - 6 * k)) & 63] : '=';
        }
        return out;
    }

private:
    static int componentsOf(const std::string& type) {
        return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : type == "MAT4" ? 16 : 2;
    }
    static std::string number(float v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.9g", double(v));
        return text;
    }
    static std::string join(const std::vector<std::string>& parts) {
        std::string out;
        for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? "," : "") + parts[i];
        return out;
    }
    int rawView(const void* data, std::size_t size) {
        while (bin_.size() % 4) bin_.push_back(0);  // every accessor aligned to its component size
        const std::size_t offset = bin_.size();
        bin_.resize(offset + size);
        std::memcpy(bin_.data() + offset, data, size);
        views_.push_back("{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" + std::to_string(size) + "}");
        return int(views_.size()) - 1;
    }
    int add(const void* data, std::size_t size, int componentType, std::size_t count, const std::string& type, bool normalized,
            const std::string& extra) {
        rawView(data, size);
        viewOf_.push_back(int(views_.size()) - 1);
        accessors_.push_back("{\"bufferView\":" + std::to_string(views_.size() - 1) + ",\"componentType\":" +
                             std::to_string(componentType) + (normalized ? ",\"normalized\":true" : "") +
                             ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}");
        return int(accessors_.size()) - 1;
    }

    std::vector<unsigned char> bin_;
    std::vector<std::string> views_, accessors_, meshes_;
    std::vector<int> viewOf_;  ///< each accessor's bufferView, -1 for sparse ones
};

}  // namespace versor::test
