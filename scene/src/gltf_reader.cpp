// glTF 2.0 geometry, JSON (.gltf) and binary (.glb), through tinygltf as
// Debian ships it: a shared library built with its default configuration
// (its own file functions and stb_image compiled in), so this file defines no
// TINYGLTF_* macro and the header declares exactly what the library holds.
//
// What tinygltf is trusted with, and what it is not:
// - It parses the JSON and decodes data: URIs. Before it sees the bytes, the
//   GLB container is checked here (its own chunk bound is 8 bytes short), and
//   the JSON's nesting and number of values are bounded (tinygltf converts
//   `extras` and `extensions` recursively, so deep nesting would overflow the
//   stack).
// - Every other file it would read (a buffer's or an image's uri) goes
//   through the callbacks below, which resolve it with the scene's
//   ReadPolicy and read it with readWholeFile; a uri leading outside the
//   allowed folders is an error. Images are never decoded.
// - Its messages can quote the file (names, uris, the JSON around a syntax
//   error), so none is shown: each failure is described here instead.
// - Every accessor is checked here against its bufferView and buffer, every
//   index against the vertex count, whatever tinygltf checked.
//
// The geometry: the default scene (or scene 0), each node's matrix or TRS
// applied down the hierarchy into world-space triangles; TRIANGLES,
// TRIANGLE_STRIP and TRIANGLE_FAN primitives (points and lines skipped).
// Animation, skins and morph targets are not applied.
#include <tiny_gltf.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "mesh_readers.hpp"
#include "versor/quat/rotation.hpp"

namespace versor::scene::detail {

namespace {

namespace fs = std::filesystem;

/// tinygltf's handling of `extras` recurses once per level of nesting.
constexpr std::size_t kMaxJsonDepth = 64;
/// Each JSON value costs tinygltf and its JSON library around a hundred bytes.
constexpr std::size_t kMaxJsonValues = 2'000'000;
/// Pairs of a node's mesh and one of its primitives, triangles or not.
constexpr std::size_t kMaxPrimitiveInstances = 4'000'000;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;  // "BIN\0"

std::uint32_t loadLittleU32(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

const unsigned char* bytesOf(std::string_view s) { return reinterpret_cast<const unsigned char*>(s.data()); }

// --- Before tinygltf ----------------------------------------------------------

// The GLB container (glTF 2.0 spec, "Binary glTF Layout"): a 12-byte header,
// a JSON chunk, then optionally a BIN chunk, each chunk within the length.
// Sets `json` to the JSON chunk and `length` to the container's length.
bool checkGlb(std::string_view bytes, const MeshSource& source, std::string_view& json, std::size_t& length,
              std::string& error) {
    const auto fail = [&](const std::string& what) {
        error = at(source, what);
        return false;
    };
    if (bytes.size() < 20) return fail("too short for a GLB header and its JSON chunk");
    const unsigned char* b = bytesOf(bytes);
    if (loadLittleU32(b) != kGlbMagic) return fail("expected a GLB file, which begins with the bytes \"glTF\"");
    if (loadLittleU32(b + 4) != 2) return fail("a GLB container of a version other than 2; versor reads glTF 2.0");
    length = loadLittleU32(b + 8);
    if (length > bytes.size()) return fail("the GLB header declares more bytes than the file has (is it truncated?)");
    const std::uint64_t jsonLength = loadLittleU32(b + 12);
    if (loadLittleU32(b + 16) != kChunkJson) return fail("the first GLB chunk must be JSON");
    if (jsonLength == 0 || 20 + jsonLength > length) return fail("the JSON chunk runs past the end of the GLB container");
    const std::uint64_t rest = length - 20 - jsonLength;
    if (rest != 0) {
        if (rest < 8) return fail("a partial chunk header after the JSON chunk");
        const std::uint64_t binLength = loadLittleU32(b + 20 + jsonLength);
        if (loadLittleU32(b + 24 + jsonLength) != kChunkBin) return fail("the second GLB chunk must be BIN");
        if (binLength > rest - 8) return fail("the BIN chunk runs past the end of the GLB container");
    }
    json = bytes.substr(20, std::size_t(jsonLength));
    return true;
}

// Bounds the nesting and the number of values of the JSON, lexically: outside
// strings, every '[' or '{' opens a level and starts a value, every ',' starts
// a value. For valid JSON this is exact; invalid JSON fails in the parser.
bool checkJsonShape(std::string_view json, const MeshSource& source, std::string& error) {
    std::size_t depth = 0, values = 1, line = 1;
    bool inString = false, escaped = false;
    for (const char c : json) {
        if (c == '\n') ++line;
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            ++values;
            if (++depth > kMaxJsonDepth) {
                error = at(source, line, "the JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
                return false;
            }
        } else if (c == ']' || c == '}') {
            if (depth > 0) --depth;
        } else if (c == ',') {
            ++values;
        }
        if (values > kMaxJsonValues) {
            error = at(source, line, "the JSON holds more than " + std::to_string(kMaxJsonValues) + " values");
            return false;
        }
    }
    return true;
}

// --- The files a glTF names ----------------------------------------------------

// What tinygltf's file callbacks share while it loads. tinygltf parses every
// buffer before any image, and adds each to the model only once it is read,
// so the model's sizes at the time of a callback say which one it is for.
struct GltfFiles {
    struct Trouble {
        std::string what;
        std::size_t buffers = 0, images = 0;  ///< the model's sizes when it happened
    };
    const MeshSource* source = nullptr;
    fs::path folder;                       ///< uris are relative to it
    std::string base;                      ///< what tinygltf joins the uris to
    const tinygltf::Model* model = nullptr;
    std::size_t budget = 0;                ///< bytes the named files may still hold
    std::optional<Trouble> refused;        ///< a file that may not be read: always an error
    std::optional<Trouble> missing;        ///< a file that does not exist: an error for a buffer

    void note(std::optional<Trouble>& slot, std::string what) {
        if (!slot) slot = Trouble{std::move(what), model->buffers.size(), model->images.size()};
    }

    std::string allowedFolders() const {
        std::string out;
        for (const fs::path& root : source->policy->roots()) out += (out.empty() ? "" : ", ") + root.string();
        return printable(out.empty() ? "none" : out);
    }

    // The file a path tinygltf asks about stands for, if it may be read.
    // tinygltf asks for base + "/" + uri, then for "./" + uri (relative to the
    // working directory); only the first can ever be allowed.
    std::optional<fs::path> resolve(const std::string& path) {
        if (!source->policy) {
            note(refused, "its uri names a file, and this mesh may read no other file");
            return std::nullopt;
        }
        const std::string prefix = base.ends_with('/') ? base : base + "/";
        if (path.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
        const std::string written = path.substr(prefix.size());
        if (written.empty()) {
            note(missing, "it has no uri (only the first buffer of a GLB may have none)");
            return std::nullopt;
        }
        if (written.find('\0') != std::string::npos) {
            note(refused, "its uri holds a NUL character");
            return std::nullopt;
        }
        std::string ignored;  // quotes the uri
        if (auto resolved = source->policy->resolve(folder, written, ignored)) return resolved;
        // Refused: say whether it lies outside the allowed folders (whether or
        // not it exists) or does not exist inside them. The decision above is
        // the policy's; this only chooses the message.
        std::error_code ec;
        const fs::path target = fs::weakly_canonical(folder / written, ec);
        if (ec || !source->policy->allows(target))
            note(refused, "its uri leads outside the folders this scene may read (" + allowedFolders() +
                              "); pass --allow-read DIR to allow another folder");
        else
            note(missing, "the file its uri names does not exist");
        return std::nullopt;
    }
};

bool fileExists(const std::string& path, void* files) { return static_cast<GltfFiles*>(files)->resolve(path).has_value(); }

// No ~ or environment variable is ever expanded.
std::string expandFilePath(const std::string& path, void*) { return path; }

bool readFile(std::vector<unsigned char>* out, std::string*, const std::string& path, void* user) {
    GltfFiles& files = *static_cast<GltfFiles*>(user);
    const std::optional<fs::path> file = files.resolve(path);
    if (!file) return false;
    std::string error;
    const std::optional<std::string> bytes = readWholeFile(*file, files.budget, error);
    if (!bytes) {
        // readWholeFile names the file, whose path comes from the uri: say "its file" instead.
        const std::string shown = printable(file->string());
        for (std::size_t at = error.find(shown); at != std::string::npos; at = error.find(shown))
            error.replace(at, shown.size(), "its file");
        if (error.find("at most") != std::string::npos)
            error += " (a glTF and the files it names may hold at most " + std::to_string(kMaxAssetFileBytes) +
                     " bytes together)";
        files.note(files.refused, error);
        return false;
    }
    files.budget -= bytes->size();
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are not drawn: their bytes are accepted and never decoded.
bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
    return true;
}

// --- tinygltf's failures, described without its text ---------------------------

// The number after `label` in `text` (digits only), or 0.
std::size_t numberAfter(const std::string& text, std::string_view label) {
    const std::size_t at = text.find(label);
    if (at == std::string::npos) return 0;
    std::size_t value = 0;
    const char* begin = text.data() + at + label.size();
    std::from_chars(begin, text.data() + text.size(), value);
    return value;
}

std::string describeFailure(const std::string& err, const tinygltf::Model& model, const MeshSource& source) {
    const auto has = [&](std::string_view s) { return err.find(s) != std::string::npos; };
    const std::string buffer = "buffer " + std::to_string(model.buffers.size());
    // The JSON library's syntax errors say "parse error at line L, column C".
    if (has("parse error at line")) {
        const std::size_t line = numberAfter(err, "at line "), column = numberAfter(err, ", column ");
        return at(source, line, "column " + std::to_string(column) + ": not valid JSON");
    }
    if (has("parse_error") || has("json.exception")) return at(source, "not valid JSON");
    if (has("asset\" object not found")) return at(source, "the JSON has no \"asset\" object with a \"version\"");
    if (has("Root element is not a JSON object")) return at(source, "the JSON is not an object");
    if (has("File size mismatch"))
        return at(source, buffer + ": the file its uri names does not hold byteLength bytes");
    if (has("Failed to decode 'uri'"))
        return at(source, buffer + ": its data: URI is not base64 of byteLength bytes");
    if (has("Invalid `byteLength'") || has("empty BIN chunk"))
        return at(source, buffer + ": the GLB's BIN chunk is smaller than its byteLength");
    if (has("byteStride")) return at(source, "a bufferView's byteStride must be a multiple of 4 from 4 to 252");
    if (has("componentType")) return at(source, "an accessor has an unknown componentType");
    if (has("`type` for accessor")) return at(source, "an accessor has an unknown type");
    if (has("indices accessor out of bounds") || has("invalid bufferView"))
        return at(source, "a primitive's indices name an accessor or bufferView that does not exist");
    if (has("GLB") || has("glTF binary") || has("Chunk"))
        return at(source, "not a valid GLB container");
    return at(source, "not a glTF 2.0 file versor can read: a required property is missing or has the wrong type");
}

// --- Extensions -----------------------------------------------------------------

// Required extensions versor honours: KHR_mesh_quantization (positions and
// normals of integer component types, which every accessor here may have),
// and those that change only materials, textures and lights, which versor
// never reads.
bool extensionSupported(std::string_view name) {
    static constexpr std::string_view kSupported[] = {
        "KHR_mesh_quantization", "KHR_texture_transform", "KHR_texture_basisu", "EXT_texture_webp",
        "EXT_texture_avif",      "KHR_lights_punctual",   "KHR_materials_variants",
    };
    for (const std::string_view s : kSupported)
        if (name == s) return true;
    return name.starts_with("KHR_materials_");
}

// An extension's name for a message: extension names are identifiers, and
// anything else is not shown.
std::string extensionShown(const std::string& name) {
    const bool identifier = !name.empty() && name.size() <= 64 &&
                            std::all_of(name.begin(), name.end(), [](char c) {
                                return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                            });
    return identifier ? "\"" + name + "\"" : "whose name is not an identifier";
}

// --- Accessors -----------------------------------------------------------------

std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;  // not a glTF 2.0 accessor component type
    }
}

// An accessor's elements, checked to lie within its bufferView and buffer.
struct AccessorData {
    const unsigned char* base = nullptr;  ///< null: no bufferView, every value is 0
    std::size_t count = 0, stride = 0, size = 0;
    int componentType = 0, components = 0;
    bool normalized = false;

    std::uint32_t bits(std::size_t element, int c) const {
        const unsigned char* p = base + element * stride + std::size_t(c) * size;
        switch (size) {
            case 1: return p[0];
            case 2: return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8;
            default: return loadLittleU32(p);
        }
    }

    // Component `c` of `element` as a number; integer types are scaled to
    // -1..1 or 0..1 when normalized (glTF 2.0, "Animations": the decoding of
    // normalized integers).
    double value(std::size_t element, int c) const {
        if (!base) return 0;
        const std::uint32_t b = bits(element, c);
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

    std::uint32_t index(std::size_t element) const { return base ? bits(element, 0) : 0; }
};

class GltfGeometry {
public:
    GltfGeometry(const tinygltf::Model& model, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
                 std::string& error)
        : model_(model), source_(source), maxTriangles_(maxTriangles), mesh_(mesh), error_(error) {}

    bool build() {
        if (!model_.asset.version.starts_with("2.")) return fail("asset.version is not 2.x; versor reads glTF 2.0");
        for (const std::string& name : model_.extensionsRequired)
            if (!extensionSupported(name))
                return fail("the file requires the extension " + extensionShown(name) + ", which versor does not support");
        std::vector<Instance> instances;
        if (!collectInstances(instances)) return false;
        for (const Instance& instance : instances) {
            const tinygltf::Mesh& mesh = model_.meshes[std::size_t(instance.mesh)];
            for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
                if (++primitiveInstances_ > kMaxPrimitiveInstances)
                    return fail("more than " + std::to_string(kMaxPrimitiveInstances) + " primitives in the scene's nodes");
                if (!addPrimitive(std::size_t(instance.mesh), p, instance.world)) return false;
            }
        }
        return true;
    }

private:
    struct Instance {
        int mesh;
        glm::dmat4 world;
    };

    bool fail(const std::string& what) {
        error_ = at(source_, what);
        return false;
    }

    // What an accessor is for ("mesh 0 primitive 1 POSITION"), made into
    // text only for a message: a file may have millions of primitives.
    struct Use {
        std::size_t mesh, primitive;
        const char* attribute;  ///< null: the primitive itself
        std::string text() const {
            return "mesh " + std::to_string(mesh) + " primitive " + std::to_string(primitive) +
                   (attribute ? " " + std::string(attribute) : "");
        }
    };

    // --- Nodes -------------------------------------------------------------

    bool collectInstances(std::vector<Instance>& out) {
        const std::size_t nodeCount = model_.nodes.size();
        std::vector<int> roots;
        if (!model_.scenes.empty()) {
            const int chosen = model_.defaultScene >= 0 ? model_.defaultScene : 0;
            if (std::size_t(chosen) >= model_.scenes.size()) return fail("the default scene does not exist");
            roots = model_.scenes[std::size_t(chosen)].nodes;
        } else {
            // No scene: every node that is no node's child.
            std::vector<char> child(nodeCount, 0);
            for (const tinygltf::Node& n : model_.nodes)
                for (const int c : n.children)
                    if (c >= 0 && std::size_t(c) < nodeCount) child[std::size_t(c)] = 1;
            for (std::size_t i = 0; i < nodeCount; ++i)
                if (!child[i]) roots.push_back(int(i));
        }
        // Depth first without recursion (a chain of nodes can be as long as
        // the file allows); each node at most once, so the hierarchy is a
        // forest as glTF requires and no cycle or shared child can multiply
        // the work.
        std::vector<char> visited(nodeCount, 0);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto r = roots.rbegin(); r != roots.rend(); ++r) stack.emplace_back(*r, glm::dmat4(1));
        while (!stack.empty()) {
            const auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || std::size_t(index) >= nodeCount) return fail("a scene or node names node " + std::to_string(index) + ", which does not exist");
            if (visited[std::size_t(index)])
                return fail("node " + std::to_string(index) + " is reached twice: glTF nodes must form trees");
            visited[std::size_t(index)] = 1;
            const tinygltf::Node& node = model_.nodes[std::size_t(index)];
            glm::dmat4 local(1);
            if (!localMatrix(node, std::size_t(index), local)) return false;
            const glm::dmat4 world = parent * local;
            if (node.mesh >= 0) {
                if (std::size_t(node.mesh) >= model_.meshes.size())
                    return fail("node " + std::to_string(index) + " names a mesh that does not exist");
                out.push_back({node.mesh, world});
            }
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.emplace_back(*c, world);
        }
        return true;
    }

    // A node's matrix, or T·R·S (glTF 2.0, "Transformations").
    bool localMatrix(const tinygltf::Node& node, std::size_t index, glm::dmat4& out) {
        const auto which = [&] { return "node " + std::to_string(index) + ": "; };  // built only for a message
        const auto finite = [](const std::vector<double>& v) {
            return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
        };
        if (!node.matrix.empty()) {
            if (node.matrix.size() != 16 || !finite(node.matrix)) return fail(which() + "matrix must be 16 finite numbers");
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) out[c][r] = node.matrix[std::size_t(4 * c + r)];  // column-major
            return true;
        }
        glm::dvec3 t(0), s(1);
        glm::dmat3 rotation(1);
        if (!node.translation.empty()) {
            if (node.translation.size() != 3 || !finite(node.translation)) return fail(which() + "translation must be 3 finite numbers");
            t = {node.translation[0], node.translation[1], node.translation[2]};
        }
        if (!node.scale.empty()) {
            if (node.scale.size() != 3 || !finite(node.scale)) return fail(which() + "scale must be 3 finite numbers");
            s = {node.scale[0], node.scale[1], node.scale[2]};
        }
        if (!node.rotation.empty()) {
            const auto& q = node.rotation;  // x, y, z, w
            const std::optional<Quatd> unit =
                q.size() == 4 ? normalized(Quatd::fromXyzw(q[0], q[1], q[2], q[3])) : std::nullopt;
            if (!unit) return fail(which() + "rotation must be a quaternion x, y, z, w of non-zero finite length");
            rotation = toMatrix3(*unit);
        }
        out = glm::dmat4(1);
        for (int c = 0; c < 3; ++c) out[c] = glm::dvec4(rotation[c] * s[c], 0);
        out[3] = glm::dvec4(t, 1);
        return true;
    }

    // --- Accessors -----------------------------------------------------------

    // Accessor `index`, of `components` components, checked against its
    // bufferView and buffer; `use` says what it is for, in messages.
    bool accessor(int index, int components, const Use& use, AccessorData& out) {
        if (index < 0 || std::size_t(index) >= model_.accessors.size()) return fail(use.text() + " names an accessor that does not exist");
        const tinygltf::Accessor& a = model_.accessors[std::size_t(index)];
        const auto name = [&] { return use.text() + " (accessor " + std::to_string(index) + ")"; };  // only for a message
        if (a.sparse.isSparse) return fail(name() + " is sparse, which versor does not support");
        const int expected = components == 1 ? TINYGLTF_TYPE_SCALAR : components == 3 ? TINYGLTF_TYPE_VEC3 : -1;
        if (a.type != expected) return fail(name() + " must be " + (components == 1 ? "SCALAR" : "VEC3"));
        out = {};
        out.size = componentSize(a.componentType);
        if (out.size == 0) return fail(name() + " has a componentType glTF 2.0 does not define");
        out.componentType = a.componentType;
        out.components = components;
        out.normalized = a.normalized;
        out.count = a.count;
        if (a.bufferView < 0) return true;  // all zeros (glTF 2.0, "Accessors")
        if (std::size_t(a.bufferView) >= model_.bufferViews.size()) return fail(name() + " names a bufferView that does not exist");
        const tinygltf::BufferView& view = model_.bufferViews[std::size_t(a.bufferView)];
        if (view.buffer < 0 || std::size_t(view.buffer) >= model_.buffers.size())
            return fail(name() + ": its bufferView names a buffer that does not exist");
        const std::vector<unsigned char>& data = model_.buffers[std::size_t(view.buffer)].data;
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
            return fail(name() + ": its bufferView runs past the end of its buffer");
        const std::size_t element = out.size * std::size_t(components);
        out.stride = view.byteStride != 0 ? view.byteStride : element;
        if (out.stride < element) return fail(name() + ": its bufferView's byteStride is smaller than an element");
        if (out.count > 0) {
            // byteOffset + (count − 1)·stride + element ≤ byteLength, without overflow.
            if (a.byteOffset > view.byteLength || element > view.byteLength - a.byteOffset ||
                out.count - 1 > (view.byteLength - a.byteOffset - element) / out.stride)
                return fail(name() + " runs past the end of its bufferView");
        }
        out.base = data.data() + view.byteOffset + a.byteOffset;
        return true;
    }

    // --- Primitives ----------------------------------------------------------

    bool addPrimitive(std::size_t meshIndex, std::size_t primitiveIndex, const glm::dmat4& world) {
        const tinygltf::Primitive& primitive = model_.meshes[meshIndex].primitives[primitiveIndex];
        const auto name = [&] { return Use{meshIndex, primitiveIndex, nullptr}.text(); };  // only for a message
        const int mode = primitive.mode;
        if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
            mode == TINYGLTF_MODE_LINE_STRIP)
            return true;  // nothing to shade
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return fail(name() + " has a mode glTF 2.0 does not define");
        const auto position = primitive.attributes.find("POSITION");
        if (position == primitive.attributes.end()) return true;  // glTF: skip a primitive without positions
        AccessorData positions, normals, indices;
        if (!accessor(position->second, 3, Use{meshIndex, primitiveIndex, "POSITION"}, positions)) return false;
        const auto normal = primitive.attributes.find("NORMAL");
        const bool haveNormals = normal != primitive.attributes.end();
        if (haveNormals) {
            if (!accessor(normal->second, 3, Use{meshIndex, primitiveIndex, "NORMAL"}, normals)) return false;
            if (normals.count != positions.count) return fail(name() + ": NORMAL and POSITION have different counts");
        }
        const bool indexed = primitive.indices >= 0;
        if (indexed) {
            if (!accessor(primitive.indices, 1, Use{meshIndex, primitiveIndex, "indices"}, indices)) return false;
            if (indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
                return fail(name() + " indices must be unsigned bytes, shorts or ints");
        }
        const std::size_t corners = indexed ? indices.count : positions.count;
        const std::size_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : corners >= 3 ? corners - 2 : 0;
        if (triangles == 0) return true;
        // Refused before anything is taken for it.
        if (!withinBudget(mesh_.triangleCount(), triangles, maxTriangles_)) return fail(tooManyTriangles(maxTriangles_));

        // Only the vertices the triangles use are taken (and checked), each
        // once: a primitive's cost is bounded by its triangles, however large
        // (or shared between primitives) its POSITION accessor is.
        constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
        const bool dense = positions.count <= 2 * corners + 1024;
        std::vector<std::uint32_t> denseMap(dense ? positions.count : 0, kUnseen);
        std::unordered_map<std::size_t, std::uint32_t> sparseMap;
        if (!dense) sparseMap.reserve(std::min(corners, std::size_t(1) << 24));

        const glm::dmat3 linear(world);
        const double determinant = glm::determinant(linear);
        const bool normalsTransform = haveNormals && std::isfinite(determinant) && determinant != 0;
        const glm::dmat3 normalMatrix = normalsTransform ? glm::transpose(glm::inverse(linear)) : glm::dmat3(1);
        // A mirroring transform turns counter-clockwise into clockwise (glTF 2.0, "Transformations").
        const bool flip = determinant < 0;

        const auto vertexFor = [&](std::size_t corner, std::uint32_t& out) {
            const std::size_t v = indexed ? indices.index(corner) : corner;
            if (v >= positions.count)
                return fail(name() + ": index " + std::to_string(corner) + " is past the " + std::to_string(positions.count) +
                            " vertices of POSITION");
            std::uint32_t* slot = dense ? &denseMap[v] : &sparseMap.try_emplace(v, kUnseen).first->second;
            if (*slot != kUnseen) {
                out = *slot;
                return true;
            }
            const glm::dvec3 local(positions.value(v, 0), positions.value(v, 1), positions.value(v, 2));
            if (!std::isfinite(local.x) || !std::isfinite(local.y) || !std::isfinite(local.z))
                return fail(name() + ": POSITION vertex " + std::to_string(v) + " is not finite");
            const glm::dvec3 placed = glm::dvec3(world * glm::dvec4(local, 1));
            Vertex vertex{glm::vec3(0), glm::vec3(0), glm::vec3(1)};
            for (int axis = 0; axis < 3; ++axis)
                if (!toFiniteFloat(placed[axis], vertex.position[axis]))
                    return fail(name() + ": POSITION vertex " + std::to_string(v) + " is not finite once its node's transform is applied");
            if (normalsTransform) {
                const glm::dvec3 n = normalMatrix * glm::dvec3(normals.value(v, 0), normals.value(v, 1), normals.value(v, 2));
                // Not finite, or out of a float's range: left zero, computed later.
                for (int axis = 0; axis < 3; ++axis)
                    if (!toFiniteFloat(n[axis], vertex.normal[axis])) vertex.normal = glm::vec3(0);
            }
            *slot = out = std::uint32_t(mesh_.vertices.size());
            mesh_.vertices.push_back(vertex);
            return true;
        };

        // No reserve() here: it allocates exactly what it is asked for, so
        // one per primitive would copy the whole mesh for each of many small
        // instances; insert() grows geometrically.
        for (std::size_t t = 0; t < triangles; ++t) {
            // The corners of triangle t (glTF 2.0, "Meshes", topology types).
            std::size_t c[3];
            if (mode == TINYGLTF_MODE_TRIANGLES) c[0] = 3 * t, c[1] = 3 * t + 1, c[2] = 3 * t + 2;
            else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) c[0] = t, c[1] = t + 1 + t % 2, c[2] = t + 2 - t % 2;
            else c[0] = t + 1, c[1] = t + 2, c[2] = 0;  // fan
            std::uint32_t v[3];
            for (int k = 0; k < 3; ++k)
                if (!vertexFor(c[k], v[k])) return false;
            if (flip) std::swap(v[1], v[2]);
            mesh_.indices.insert(mesh_.indices.end(), {v[0], v[1], v[2]});
        }
        return true;
    }

    const tinygltf::Model& model_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    Mesh& mesh_;
    std::string& error_;
    std::size_t primitiveInstances_ = 0;
};

}  // namespace

bool readGltf(std::string_view bytes, bool binary, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
              std::string& error) {
    if (bytes.size() > std::numeric_limits<unsigned>::max()) {  // tinygltf takes 32-bit lengths
        error = at(source, "too large for a glTF file");
        return false;
    }
    std::string_view json = bytes;
    std::size_t length = bytes.size();
    if (binary && !checkGlb(bytes, source, json, length, error)) return false;
    if (!checkJsonShape(json, source, error)) return false;
    if (json.size() < 4) {
        error = at(source, "too short to be glTF JSON");
        return false;
    }

    tinygltf::Model model;
    GltfFiles files;
    files.source = &source;
    files.folder = source.folder.empty() ? fs::path(".") : source.folder;
    files.base = source.policy ? files.folder.string() : std::string();
    files.model = &model;
    files.budget = kMaxAssetFileBytes > bytes.size() ? kMaxAssetFileBytes - bytes.size() : 0;

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&ignoreImage, nullptr);
    loader.SetFsCallbacks({.FileExists = &fileExists,
                           .ExpandFilePath = &expandFilePath,
                           .ReadWholeFile = &readFile,
                           .WriteWholeFile = &refuseWrite,
                           .user_data = &files});
    std::string err, warn;  // never shown: they may quote the file
    const bool loaded =
        binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytesOf(bytes), unsigned(length), files.base)
               : loader.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), files.base);

    // Which resource a file trouble belongs to: a buffer stops tinygltf at
    // once (before any image is parsed), an image does not.
    const auto resource = [&](const GltfFiles::Trouble& trouble) {
        const bool buffer = !loaded && model.images.empty() && trouble.buffers == model.buffers.size();
        return buffer ? "buffer " + std::to_string(trouble.buffers) : "image " + std::to_string(trouble.images);
    };
    if (files.refused) {
        error = at(source, resource(*files.refused) + ": " + files.refused->what);
        return false;
    }
    if (!loaded) {
        error = files.missing && resource(*files.missing).starts_with("buffer")
                    ? at(source, resource(*files.missing) + ": " + files.missing->what)
                    : describeFailure(err, model, source);
        return false;
    }
    return GltfGeometry(model, source, maxTriangles, mesh, error).build();
}

}  // namespace versor::scene::detail
