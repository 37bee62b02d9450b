// Loading a glTF 2.0 document, JSON (.gltf) and binary (.glb), through tinygltf as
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
//   allowed folders is an error. Images are never decoded (their bytes are
//   kept for the renderer).
// - Its messages can quote the file (names, uris, the JSON around a syntax
//   error), so none is shown: each failure is described here instead.
// - Every accessor is checked here against its bufferView and buffer, every
//   index against the vertex count, whatever tinygltf checked.
#include "gltf/gltf_document.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <limits>
#include "versor/base/file_access.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

namespace fs = std::filesystem;

/// tinygltf's handling of `extras` recurses once per level of nesting.
constexpr std::size_t kMaxJsonDepth = 64;
/// Each JSON value costs tinygltf and its JSON library around a hundred bytes.
constexpr std::size_t kMaxJsonValues = 2'000'000;

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A; // "JSON"
constexpr std::uint32_t kChunkBin = 0x004E4942;  // "BIN\0"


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
        return base::printable(out.empty() ? "none" : out);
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
        // The policy's message quotes the uri; the notes below say it in the glTF's words.
        if (auto resolved = source->policy->resolve(folder, written)) return std::move(resolved).value();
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
    const base::Result<std::string> bytes = base::readWholeFile(*file, files.budget);
    if (!bytes) {
        std::string error = bytes.error().message;
        // readWholeFile names the file, whose path comes from the uri: say "its file" instead.
        const std::string shown = base::printable(file->string());
        for (std::size_t at = error.find(shown); at != std::string::npos; at = error.find(shown))
            error.replace(at, shown.size(), "its file");
        if (error.find("at most") != std::string::npos)
            error += " (a glTF and the files it names may hold at most " + std::to_string(base::kMaxAssetFileBytes) +
                     " bytes together)";
        files.note(files.refused, error);
        return false;
    }
    files.budget -= bytes->size();
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

// Images are never decoded here: their encoded bytes are kept as they are
// (in Image::image, width and height left unknown), for the renderer to
// decode when it draws (material.hpp, TextureImage). An image in a
// bufferView is not copied here: tinygltf hands over the view's range
// without checking it lies inside its buffer, so the scene reads those
// bytes itself, after checking (gltf_reader.cpp, imageBytes).
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
    if (image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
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

}  // namespace

std::vector<int> parentlessNodes(const tinygltf::Model& model) {
    const std::size_t nodeCount = model.nodes.size();
    std::vector<char> child(nodeCount, 0);
    for (const tinygltf::Node& n : model.nodes)
        for (const int c : n.children)
            if (c >= 0 && std::size_t(c) < nodeCount) child[std::size_t(c)] = 1;
    std::vector<int> roots;
    for (std::size_t i = 0; i < nodeCount; ++i)
        if (!child[i]) roots.push_back(int(i));
    return roots;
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

namespace {
// An extension's name for a message: extension names are identifiers, and
// anything else is not shown.
std::string extensionShown(const std::string& name) {
    const bool identifier = !name.empty() && name.size() <= 64 &&
                            std::all_of(name.begin(), name.end(), [](char c) {
                                return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
                            });
    return identifier ? "\"" + name + "\"" : "whose name is not an identifier";
}
}  // namespace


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
namespace {
// The bytes of bufferView `index`, checked to lie within its buffer; the
// message (to follow the accessor's name) otherwise.
std::optional<std::string> viewBytes(const tinygltf::Model& model, int index, const std::vector<unsigned char>*& data) {
    if (index < 0 || std::size_t(index) >= model.bufferViews.size()) return std::string(" names a bufferView that does not exist");
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(index)];
    if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size())
        return std::string(": its bufferView names a buffer that does not exist");
    data = &model.buffers[std::size_t(view.buffer)].data;
    if (view.byteOffset > data->size() || view.byteLength > data->size() - view.byteOffset)
        return std::string(": its bufferView runs past the end of its buffer");
    return std::nullopt;
}

// `bytes` bytes from `offset` into bufferView `index`, checked: their start.
std::optional<std::string> span(const tinygltf::Model& model, int index, std::size_t offset, std::size_t count,
                                std::size_t each, const unsigned char*& out) {
    const std::vector<unsigned char>* data = nullptr;
    if (auto problem = viewBytes(model, index, data)) return "its sparse part" + *problem;
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(index)];
    if (offset > view.byteLength || count > (view.byteLength - offset) / each)
        return std::string("its sparse part runs past the end of its bufferView");
    out = data->data() + view.byteOffset + offset;
    return std::nullopt;
}

// A sparse accessor's indices and values (glTF 2.0, "Sparse Accessors"):
// at most `count` of them, indices of an unsigned type, strictly increasing
// and below the accessor's count, each range within its bufferView.
std::optional<std::string> checkSparse(const tinygltf::Model& model, const tinygltf::Accessor& a, std::size_t element,
                                       AccessorData& out) {
    const auto& sparse = a.sparse;
    if (sparse.count < 1 || std::size_t(sparse.count) > a.count)
        return "its sparse count must be 1 to the accessor's count, " + std::to_string(a.count);
    const int type = sparse.indices.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return std::string("its sparse indices must be unsigned bytes, shorts or ints");
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) return std::string("its sparse byteOffset is negative");
    out.sparseCount = std::size_t(sparse.count);
    out.sparseIndexSize = componentSize(type);
    if (auto problem = span(model, sparse.indices.bufferView, std::size_t(sparse.indices.byteOffset), out.sparseCount,
                            out.sparseIndexSize, out.sparseIndices))
        return problem;
    if (auto problem = span(model, sparse.values.bufferView, std::size_t(sparse.values.byteOffset), out.sparseCount, element,
                            out.sparseValues))
        return problem;
    for (std::size_t i = 0; i < out.sparseCount; ++i) {
        const std::uint32_t index = out.sparseIndex(i);
        if (index >= a.count) return "its sparse index " + std::to_string(i) + " is past the accessor's " + std::to_string(a.count) + " elements";
        if (i > 0 && index <= out.sparseIndex(i - 1)) return "its sparse indices must increase strictly; index " + std::to_string(i) + " does not";
    }
    return std::nullopt;
}
}  // namespace

std::optional<std::string> checkAccessor(const tinygltf::Model& model, int index, int components,
                                        const std::function<std::string()>& use, AccessorData& out) {
    if (index < 0 || std::size_t(index) >= model.accessors.size()) return use() + " names an accessor that does not exist";
    const tinygltf::Accessor& a = model.accessors[std::size_t(index)];
    const auto name = [&] { return use() + " (accessor " + std::to_string(index) + ")"; };  // only for a message
    const int expected = components == 1    ? TINYGLTF_TYPE_SCALAR
                         : components == 2  ? TINYGLTF_TYPE_VEC2
                         : components == 3  ? TINYGLTF_TYPE_VEC3
                         : components == 4  ? TINYGLTF_TYPE_VEC4
                         : components == 16 ? TINYGLTF_TYPE_MAT4
                                            : -1;
    if (a.type != expected)
        return name() + " must be " +
               (components == 1 ? "SCALAR" : components == 2 ? "VEC2" : components == 3 ? "VEC3" : components == 4 ? "VEC4" : "MAT4");
    out = {};
    out.size = componentSize(a.componentType);
    if (out.size == 0) return name() + " has a componentType glTF 2.0 does not define";
    out.componentType = a.componentType;
    out.components = components;
    out.normalized = a.normalized;
    out.count = a.count;
    const std::size_t element = out.size * std::size_t(components);
    if (a.sparse.isSparse)
        if (auto problem = checkSparse(model, a, element, out)) return name() + ": " + *problem;
    if (a.bufferView < 0) return std::nullopt;  // all zeros (glTF 2.0, "Accessors"), but for sparse values
    const std::vector<unsigned char>* data = nullptr;
    if (auto problem = viewBytes(model, a.bufferView, data)) return name() + *problem;
    const tinygltf::BufferView& view = model.bufferViews[std::size_t(a.bufferView)];
    out.stride = view.byteStride != 0 ? view.byteStride : element;
    if (out.stride < element) return name() + ": its bufferView's byteStride is smaller than an element";
    if (out.count > 0) {
        // byteOffset + (count − 1)·stride + element ≤ byteLength, without overflow.
        if (a.byteOffset > view.byteLength || element > view.byteLength - a.byteOffset ||
            out.count - 1 > (view.byteLength - a.byteOffset - element) / out.stride)
            return name() + " runs past the end of its bufferView";
    }
    out.base = data->data() + view.byteOffset + a.byteOffset;
    return std::nullopt;
}


bool loadGltfDocument(std::string_view bytes, bool binary, const MeshSource& source, tinygltf::Model& model,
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

    GltfFiles files;
    files.source = &source;
    files.folder = source.folder.empty() ? fs::path(".") : source.folder;
    files.base = source.policy ? files.folder.string() : std::string();
    files.model = &model;
    files.budget = base::kMaxAssetFileBytes > bytes.size() ? base::kMaxAssetFileBytes - bytes.size() : 0;

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keepEncodedImage, nullptr);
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
    if (!model.asset.version.starts_with("2.")) {
        error = at(source, "asset.version is not 2.x; versor reads glTF 2.0");
        return false;
    }
    for (const std::string& name : model.extensionsRequired)
        if (!extensionSupported(name)) {
            error = at(source, "the file requires the extension " + extensionShown(name) + ", which versor does not support");
            return false;
        }
    return true;
}

}  // namespace versor::io::detail
