#pragma once
// A glTF 2.0 document loaded safely, and its accessors read with every
// bound checked: what the glTF mesh reader and the glTF scene importer share.
// Only the glTF sources include this header (tinygltf's is large).
#include <tiny_gltf.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "src/mesh_readers.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

/// Parses `bytes` (a GLB container when `binary`, else glTF JSON) into
/// `model`. The container and the JSON's shape are checked before tinygltf
/// sees them; buffers and images named by uri are read only through
/// `source.policy`; images are never decoded; the version must be 2.x and
/// every required extension one versor honours. False, with `error` naming
/// the file (never quoting it), otherwise.
bool loadGltfDocument(std::string_view bytes, bool binary, const MeshSource& source, tinygltf::Model& model,
                      std::string& error);

/// The roots of a document with no `scene`: every node that is no node's child.
std::vector<int> parentlessNodes(const tinygltf::Model& model);

/// "the file requires ..." is decided by this: required extensions versor
/// honours (see gltf_document.cpp).
bool extensionSupported(std::string_view name);

inline std::uint32_t loadLittleU32(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

/// The bytes of one size of glTF component, or 0 for a type glTF 2.0 does not define.
std::size_t componentSize(int componentType);

struct AccessorData {
    const unsigned char* base = nullptr;  ///< null: no bufferView, every value is 0 (or sparse's)
    std::size_t count = 0, stride = 0, size = 0;
    int componentType = 0, components = 0;
    bool normalized = false;
    /// A sparse accessor's substitutions (glTF 2.0, "Sparse Accessors"):
    /// `sparseCount` strictly increasing element indices of `sparseIndexSize`
    /// bytes, and their values, tightly packed; checked by checkAccessor.
    std::size_t sparseCount = 0, sparseIndexSize = 0;
    const unsigned char* sparseIndices = nullptr;
    const unsigned char* sparseValues = nullptr;

    static std::uint32_t load(const unsigned char* p, std::size_t size) {
        switch (size) {
            case 1: return p[0];
            case 2: return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8;
            default: return loadLittleU32(p);
        }
    }

    /// Sparse element i's index.
    std::uint32_t sparseIndex(std::size_t i) const { return load(sparseIndices + i * sparseIndexSize, sparseIndexSize); }

    /// Where `element`'s components are stored, or null when they are all 0.
    const unsigned char* elementBytes(std::size_t element) const {
        if (sparseCount > 0) {
            // Binary search over the increasing indices: O(log n), no copy of the accessor.
            std::size_t lo = 0, hi = sparseCount;
            while (lo < hi) {
                const std::size_t mid = lo + (hi - lo) / 2;
                if (sparseIndex(mid) < element) lo = mid + 1;
                else hi = mid;
            }
            if (lo < sparseCount && sparseIndex(lo) == element) return sparseValues + lo * size * std::size_t(components);
        }
        return base ? base + element * stride : nullptr;
    }

    // Component `c` of `element` as a number; integer types are scaled to
    // -1..1 or 0..1 when normalized (glTF 2.0, "Animations": the decoding of
    // normalized integers).
    double value(std::size_t element, int c) const {
        const unsigned char* p = elementBytes(element);
        if (!p) return 0;
        const std::uint32_t b = load(p + std::size_t(c) * size, size);
        switch (componentType) {
            case TINYGLTF_COMPONENT_TYPE_FLOAT: return double(std::bit_cast<float>(b));
            case TINYGLTF_COMPONENT_TYPE_BYTE: {
                const double v = double(std::int8_t(std::uint8_t(b)));
                return normalized ? std::max(v / 127.0, -1.0) : v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? b / 255.0 : double(b);
            case TINYGLTF_COMPONENT_TYPE_SHORT: {
                const double v = double(std::int16_t(std::uint16_t(b)));
                return normalized ? std::max(v / 32767.0, -1.0) : v;
            }
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? b / 65535.0 : double(b);
            default: return double(b);  // UNSIGNED_INT
        }
    }

    std::uint32_t index(std::size_t element) const {
        const unsigned char* p = elementBytes(element);
        return p ? load(p, size) : 0;
    }
};

/// Accessor `index` of `components` components (1: SCALAR, 2: VEC2, 3:
/// VEC3, 4: VEC4, 16: MAT4, whose float matrices need no column padding), checked to lie within its bufferView and buffer. `use` names what
/// it is for ("mesh 0 primitive 1 POSITION"), built only for a message.
/// The message, or nothing when `out` is ready.
std::optional<std::string> checkAccessor(const tinygltf::Model& model, int index, int components,
                                         const std::function<std::string()>& use, AccessorData& out);

/// checkAccessor once per accessor: a file may name one accessor from
/// millions of primitives or channels, and a sparse accessor's check is as
/// long as its substitutions.
class CheckedAccessors {
public:
    explicit CheckedAccessors(const tinygltf::Model& model) : model_(model) {}
    std::optional<std::string> get(int index, int components, const std::function<std::string()>& use, AccessorData& out) {
        const auto key = std::pair{index, components};
        if (const auto it = checked_.find(key); it != checked_.end()) {
            out = it->second;
            return std::nullopt;
        }
        auto problem = checkAccessor(model_, index, components, use, out);
        if (!problem) checked_.emplace(key, out);
        return problem;
    }

private:
    const tinygltf::Model& model_;
    std::map<std::pair<int, int>, AccessorData> checked_;
};

}  // namespace versor::io::detail
