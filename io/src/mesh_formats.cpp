// Mesh files: choosing the reader by extension, checking that the content is
// what the extension says (sniffing its first bytes), and the checks every
// mesh passes whatever its format: indices in range, positions finite, normals
// unit (computed from the triangles where the file has none), bounds.
#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>
#include <cmath>
#include <limits>
#include <new>

#include <glm/geometric.hpp>

#include "src/mesh_readers.hpp"
#include "versor/base/file_access.hpp"

namespace versor::io {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {
using namespace detail;

bool startsWith(std::string_view bytes, std::string_view prefix) { return bytes.substr(0, prefix.size()) == prefix; }

// The first byte that is not JSON whitespace, after an optional UTF-8 byte order mark.
std::string_view skipJsonSpace(std::string_view bytes) {
    if (startsWith(bytes, "\xEF\xBB\xBF")) bytes.remove_prefix(3);
    while (!bytes.empty() && (bytes[0] == ' ' || bytes[0] == '\t' || bytes[0] == '\n' || bytes[0] == '\r'))
        bytes.remove_prefix(1);
    return bytes;
}

bool looksLikePly(std::string_view b) { return startsWith(b, "ply\n") || startsWith(b, "ply\r\n"); }
bool looksLikeGlb(std::string_view b) { return startsWith(b, "glTF"); }
bool looksLikeGltf(std::string_view b) { return startsWith(skipJsonSpace(b), "{"); }
bool looksLikeAsciiStl(std::string_view b) {
    while (!b.empty() && (b[0] == ' ' || b[0] == '\t' || b[0] == '\n' || b[0] == '\r')) b.remove_prefix(1);
    return sameWord(b.substr(0, 5), "solid");
}
bool looksLikeBinaryStl(std::string_view b) {
    if (b.size() < 84) return false;
    const auto byte = [&](std::size_t i) { return std::uint64_t(static_cast<unsigned char>(b[i])); };
    const std::uint64_t count = byte(80) | byte(81) << 8 | byte(82) << 16 | byte(83) << 24;
    return b.size() == 84 + 50 * count;
}

std::string stlExpected(std::string_view b) {
    return "expected an STL file: binary, of exactly 84 + 50 bytes per triangle (this file has " + std::to_string(b.size()) +
           " bytes, which " +
           (b.size() < 84 ? std::string("is too short for the header") : "does not match the triangle count in its header") +
           "), or ASCII, beginning with \"solid\"";
}
bool looksLikeStl(std::string_view b) { return looksLikeBinaryStl(b) || looksLikeAsciiStl(b); }
bool readGltfJson(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh, std::string& error) {
    return readGltf(bytes, false, source, maxTriangles, mesh, error);
}
bool readGlb(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh, std::string& error) {
    return readGltf(bytes, true, source, maxTriangles, mesh, error);
}

// One row a format: everything versor knows of it outside its reader. A new
// format is a reader in io/<format>/, an enumerator in mesh_formats.hpp and a
// row here (docs/architecture.md, "Adding a mesh format").
struct FormatRow {
    MeshFormat format;
    std::string_view name;                        ///< in messages: "PLY"
    std::array<std::string_view, 2> extensions;   ///< lower case, with the dot; "" when unused
    /// Whether bytes begin as this format's files do; null for a format with
    /// no signature (OBJ), which is never guessed and only refuses binary data.
    bool (*signature)(std::string_view bytes);
    /// A signature that only a file's size supports (binary STL): other
    /// formats' signatures are tried first when guessing what a file is.
    bool weakSignature;
    /// What a file of the format begins with, for the message when its signature fails.
    std::string (*expected)(std::string_view bytes);
    bool (*read)(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh, std::string& error);
    /// Files without normals are drawn flat (useFaceNormals) rather than smoothed.
    bool flatWithoutNormals;
};

const FormatRow kFormats[] = {
    {MeshFormat::Obj, "OBJ", {".obj", ""}, nullptr, false, nullptr, readObj, true},
    {MeshFormat::Stl, "STL", {".stl", ""}, looksLikeStl, true, stlExpected, readStl, false},
    {MeshFormat::Ply, "PLY", {".ply", ""}, looksLikePly, false,
     [](std::string_view) { return std::string("expected a PLY file, which begins with the line \"ply\""); }, readPly, true},
    {MeshFormat::Off, "OFF", {".off", ""}, looksLikeOff, false,
     [](std::string_view) { return std::string("expected an OFF file, which begins with the keyword OFF"); }, readOff, true},
    {MeshFormat::Gltf, "glTF", {".gltf", ""}, looksLikeGltf, false,
     [](std::string_view) { return std::string("expected glTF JSON, which begins with \"{\""); }, readGltfJson, false},
    {MeshFormat::Glb, "GLB", {".glb", ""}, looksLikeGlb, false,
     [](std::string_view) { return std::string("expected a binary glTF (GLB) file, which begins with the bytes \"glTF\""); },
     readGlb, false},
};

const FormatRow& rowOf(MeshFormat format) {
    for (const FormatRow& row : kFormats)
        if (row.format == format) return row;
    throw std::logic_error("a mesh format without a row in kFormats");  // a bug in versor, never the file
}

// What the content is, judged by its first bytes alone, for a hint when it is
// not what the extension says: strong signatures first, then weak ones.
std::optional<MeshFormat> guessFormat(std::string_view b) {
    for (const bool weak : {false, true})
        for (const FormatRow& row : kFormats)
            if (row.signature && row.weakSignature == weak && row.signature(b)) return row.format;
    return std::nullopt;
}

// Empty when the content can be `format`; else what that format begins with.
std::optional<std::string> contentMismatch(std::string_view b, MeshFormat format) {
    const FormatRow& row = rowOf(format);
    if (row.signature) {
        if (row.signature(b)) return std::nullopt;
        return row.expected(b);
    }
    // No signature (OBJ): text that no other format's signature claims.
    const std::optional<MeshFormat> guess = guessFormat(b);
    // An ASCII STL or glTF could never be OBJ either, but the hint says so.
    if (b.find('\0') == std::string_view::npos && !guess) return std::nullopt;
    return "expected " + std::string(row.name) + " text" + (guess ? "" : ", without NUL bytes (this file holds binary data)");
}

// "OBJ, STL and PLY" / "a, b or c": a list for messages, from the table.
std::string listed(const std::vector<std::string>& items, std::string_view last) {
    std::string out;
    for (std::size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? "" : i + 1 == items.size() ? " " + std::string(last) + " " : ", ") + items[i];
    return out;
}

// Vertices whose normal is missing (zero) or not finite get the normalized
// sum of the face normals around them, each weighted by its triangle's area
// (the length of the cross product); the rest are normalized.
void makeNormalsUnit(Mesh& mesh) {
    std::vector<char> missing(mesh.vertices.size(), 0);
    bool anyMissing = false;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const glm::dvec3 n(mesh.vertices[v].normal);
        const double length = glm::length(n);
        if (std::isfinite(length) && length > 0) {
            mesh.vertices[v].normal = glm::vec3(n / length);
        } else {
            missing[v] = 1;
            anyMissing = true;
        }
    }
    if (!anyMissing) return;
    std::vector<glm::dvec3> sum(mesh.vertices.size(), glm::dvec3(0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::dvec3 pa(mesh.vertices[a].position), pb(mesh.vertices[b].position), pc(mesh.vertices[c].position);
        const glm::dvec3 face = glm::cross(pb - pa, pc - pa);
        for (const std::uint32_t v : {a, b, c})
            if (missing[v]) sum[v] += face;
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        if (!missing[v]) continue;
        const double length = glm::length(sum[v]);
        // A vertex only on degenerate triangles has no normal; any unit vector will do.
        mesh.vertices[v].normal =
            std::isfinite(length) && length > 0 ? glm::vec3(sum[v] / length) : glm::vec3(0, 1, 0);
    }
}

// A file without normals is drawn flat, as STL is (which has face normals
// only): each triangle gets three vertices of its own with its face's unit
// normal. Averaging across the faces instead would round every edge (a
// six-triangle pyramid would look like a cone). A degenerate triangle keeps
// the normals its vertices were given.
void useFaceNormals(Mesh& mesh) {
    std::vector<Vertex> flat;
    flat.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::dvec3 face = glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
        const double length = glm::length(face);
        for (std::size_t k = 0; k < 3; ++k) {
            Vertex v = mesh.vertices[mesh.indices[t + k]];
            if (std::isfinite(length) && length > 0) v.normal = glm::vec3(face / length);
            mesh.indices[t + k] = std::uint32_t(flat.size());
            flat.push_back(v);
        }
    }
    mesh.vertices = std::move(flat);
    mesh.flatNormalsDerived = true;
}

}  // namespace

// The checks every reader's output passes; `error` names the vertex or triangle.
bool detail::finishMesh(Mesh& mesh, const MeshSource& source, std::size_t maxTriangles, std::string& error) {
    if (mesh.indices.size() % 3 != 0) {
        error = at(source, "the reader left a partial triangle");  // a broken reader, never the file
        return false;
    }
    if (mesh.indices.empty()) {
        error = at(source, "the file has no triangles");
        return false;
    }
    if (mesh.triangleCount() > maxTriangles) {
        error = at(source, tooManyTriangles(maxTriangles));
        return false;
    }
    if (mesh.vertices.size() > maxVertices(maxTriangles)) {
        error = at(source, tooManyVertices(maxTriangles));
        return false;
    }
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        if (mesh.indices[i] >= mesh.vertices.size()) {
            error = at(source, "triangle " + std::to_string(i / 3) + " uses a vertex past the " +
                                   std::to_string(mesh.vertices.size()) + " vertices");
            return false;
        }
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const glm::vec3& p = mesh.vertices[v].position;
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            error = at(source, "vertex " + std::to_string(v) + " is not finite");
            return false;
        }
    }
    makeNormalsUnit(mesh);
    mesh.computeBounds();
    return true;
}

namespace {

std::string lowercase(std::string text) {
    for (char& c : text)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return text;
}
}  // namespace

namespace detail {

std::string at(const MeshSource& source, std::string_view what) { return base::printable(source.name) + ": " + std::string(what); }

std::string at(const MeshSource& source, std::size_t line, std::string_view what) {
    return base::printable(source.name) + ":" + std::to_string(line) + ": " + std::string(what);
}

std::string tooManyTriangles(std::size_t maxTriangles) {
    return "the file has more than " + std::to_string(maxTriangles) + " triangles, the most this mesh may have";
}

std::string tooManyVertices(std::size_t maxTriangles) {
    return "the file has more than " + std::to_string(maxVertices(maxTriangles)) +
           " vertices, three for each triangle this mesh may have";
}

}  // namespace detail

std::string_view meshFormatName(MeshFormat format) { return rowOf(format).name; }

std::optional<MeshFormat> meshFormatForExtension(const std::filesystem::path& path) {
    const std::string extension = lowercase(path.extension().string());
    for (const FormatRow& row : kFormats)
        for (const std::string_view e : row.extensions)
            if (!e.empty() && extension == e) return row.format;
    return std::nullopt;
}

std::optional<Mesh> parseMesh(std::string_view bytes, MeshFormat format, const MeshSource& source,
                              std::size_t maxTriangles, std::string& error) {
    try {
        if (const auto mismatch = contentMismatch(bytes, format)) {
            std::string message = *mismatch;
            if (const auto guess = guessFormat(bytes); guess && *guess != format)
                message += "; it looks like " + std::string(meshFormatName(*guess)) + " instead";
            error = at(source, message);
            return std::nullopt;
        }
        Mesh mesh;
        const FormatRow& row = rowOf(format);
        const bool read = row.read(bytes, source, maxTriangles, mesh, error);
        const bool anyNormal = std::any_of(mesh.vertices.begin(), mesh.vertices.end(), [](const Vertex& v) {
            const float length = glm::length(v.normal);
            return std::isfinite(length) && length > 0;
        });
        if (!read || !finishMesh(mesh, source, maxTriangles, error)) return std::nullopt;
        if (row.flatWithoutNormals && !anyNormal) useFaceNormals(mesh);
        return mesh;
    } catch (const std::bad_alloc&) {
        error = at(source, "not enough memory to read it");
    } catch (const std::exception&) {
        // A library's exception text may quote the file; it is not shown.
        error = at(source, "the " + std::string(meshFormatName(format)) + " reader failed on it");
    }
    return std::nullopt;
}

std::optional<Mesh> readMeshFile(const std::filesystem::path& path, const base::ReadPolicy& policy,
                                 std::size_t maxTriangles, std::string& error) {
    const std::optional<MeshFormat> format = meshFormatForExtension(path);
    if (!format) {
        std::vector<std::string> names, extensions;
        for (const FormatRow& row : kFormats) {
            names.emplace_back(row.name);
            for (const std::string_view e : row.extensions)
                if (!e.empty()) extensions.emplace_back(e);
        }
        error = "versor reads " + listed(names, "and") + " mesh files, named " + listed(extensions, "or");
        return std::nullopt;
    }
    const base::Result<std::string> bytes = base::readWholeFile(path, base::kMaxAssetFileBytes);
    if (!bytes) {
        error = bytes.error().message;
        return std::nullopt;
    }
    const MeshSource source{.name = path.filename().string(), .folder = path.parent_path(), .policy = &policy};
    return parseMesh(*bytes, *format, source, maxTriangles, error);
}

std::optional<Mesh> meshFromArrays(const std::vector<double>& positions, const std::vector<std::int64_t>& triangles,
                                   const std::string& name, std::size_t maxTriangles, std::string& error) {
    MeshSource source;
    source.name = name;
    if (positions.size() % 3 != 0 || triangles.size() % 3 != 0) {
        error = detail::at(source, "expected three numbers a vertex and three indices a triangle");
        return std::nullopt;
    }
    // The counts first, before memory is taken for the vertices.
    if (triangles.size() / 3 > maxTriangles) {
        error = detail::at(source, detail::tooManyTriangles(maxTriangles));
        return std::nullopt;
    }
    if (positions.size() / 3 > detail::maxVertices(maxTriangles)) {
        error = detail::at(source, detail::tooManyVertices(maxTriangles));
        return std::nullopt;
    }
    Mesh mesh;
    mesh.vertices.resize(positions.size() / 3);
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        glm::vec3& p = mesh.vertices[v].position;
        // A double beyond a float's range is not finite as one: finishMesh says so.
        for (int k = 0; k < 3; ++k)
            if (!detail::toFiniteFloat(positions[3 * v + std::size_t(k)], p[k])) p[k] = std::numeric_limits<float>::infinity();
        mesh.vertices[v].normal = glm::vec3(0);
    }
    mesh.indices.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        if (triangles[i] < 0) {
            error = detail::at(source, "triangle " + std::to_string(i / 3) + " uses the vertex " + std::to_string(triangles[i]) +
                                           "; vertices count from 0");
            return std::nullopt;
        }
        // One past the vertices stands for every index beyond them, which finishMesh reports.
        mesh.indices.push_back(std::uint32_t(std::min<std::uint64_t>(std::uint64_t(triangles[i]), mesh.vertices.size())));
    }
    if (!detail::finishMesh(mesh, source, maxTriangles, error)) return std::nullopt;
    useFaceNormals(mesh);  // no normals given: flat, as a mesh file without normals is drawn
    return mesh;
}

}  // namespace versor::io
