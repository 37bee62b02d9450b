// STL, binary and ASCII. A file is binary when its size is exactly 84 + 50·n
// bytes for the n triangles its header declares (the 80-byte header of a
// binary file may itself begin with "solid", so the size decides first);
// otherwise ASCII when it begins with "solid". Normals are computed from each
// triangle's winding: the normals files store are often zero or stale.
#include <bit>
#include <cmath>

#include "src/mesh_readers.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

constexpr std::size_t kHeaderBytes = 84;  // 80-byte comment + uint32 triangle count
constexpr std::size_t kFacetBytes = 50;   // normal, three vertices (12 float32), uint16 attribute

std::uint32_t loadLittleU32(const char* p) {
    const auto byte = [&](int i) { return std::uint32_t(static_cast<unsigned char>(p[i])); };
    return byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;
}

float loadLittleFloat(const char* p) { return std::bit_cast<float>(loadLittleU32(p)); }

// Appends one triangle of three vertices of its own (flat shading: the
// normals, left zero, are computed from the triangle).
void addTriangle(Mesh& mesh, const glm::vec3 (&corners)[3]) {
    const auto first = std::uint32_t(mesh.vertices.size());
    for (const glm::vec3& p : corners) mesh.vertices.push_back({p, glm::vec3(0), glm::vec3(1)});
    for (std::uint32_t k = 0; k < 3; ++k) mesh.indices.push_back(first + k);
}

bool readBinary(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
                std::string& error) {
    const std::size_t count = loadLittleU32(bytes.data() + 80);
    if (count > maxTriangles) {
        error = at(source, tooManyTriangles(maxTriangles));
        return false;
    }
    mesh.vertices.reserve(3 * count);
    mesh.indices.reserve(3 * count);
    for (std::size_t t = 0; t < count; ++t) {
        const char* facet = bytes.data() + kHeaderBytes + kFacetBytes * t;
        glm::vec3 corners[3];
        for (int k = 0; k < 3; ++k) {
            const char* p = facet + 12 * (k + 1);  // after the stored normal
            corners[k] = glm::vec3(loadLittleFloat(p), loadLittleFloat(p + 4), loadLittleFloat(p + 8));
            if (!std::isfinite(corners[k].x) || !std::isfinite(corners[k].y) || !std::isfinite(corners[k].z)) {
                error = at(source, "vertex " + std::to_string(3 * t + std::size_t(k)) + " (corner " + std::to_string(k) +
                                       " of triangle " + std::to_string(t) + ") is not finite");
                return false;
            }
        }
        addTriangle(mesh, corners);
    }
    return true;
}

// ASCII STL: solid [name] { facet normal n n n / outer loop / vertex x y z (3×)
// / endloop / endfacet } endsolid [name], keywords in any case; several solids
// may follow each other.
class AsciiReader {
public:
    AsciiReader(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
                std::string& error)
        : text_(bytes), source_(source), maxTriangles_(maxTriangles), mesh_(mesh), error_(error) {}

    bool read() {
        if (!sameWord(text_.next(), "solid")) return fail("expected \"solid\"");
        text_.skipLine();  // the solid's name
        for (;;) {
            const std::string_view word = text_.next();
            if (word.empty()) return fail("expected \"endsolid\" before the end of the file");
            if (sameWord(word, "endsolid")) {
                text_.skipLine();
                const std::string_view after = text_.next();
                if (after.empty()) return true;
                if (!sameWord(after, "solid")) return fail("expected \"solid\" or the end of the file after \"endsolid\"");
                text_.skipLine();
                continue;
            }
            if (!sameWord(word, "facet")) return fail("expected \"facet\" or \"endsolid\"");
            if (!facet()) return false;
        }
    }

private:
    bool facet() {
        if (!keyword("normal")) return false;
        for (int i = 0; i < 3; ++i)  // read to keep the grammar; the normal is computed instead
            if (!parseReal(text_.next())) return fail("expected the three numbers of the facet normal");
        if (!keyword("outer") || !keyword("loop")) return false;
        if (!withinBudget(mesh_.triangleCount(), 1, maxTriangles_)) return fail(tooManyTriangles(maxTriangles_));
        glm::vec3 corners[3];
        for (int k = 0; k < 3; ++k) {
            if (!keyword("vertex")) return false;
            const std::size_t vertex = mesh_.vertices.size() + std::size_t(k);
            for (int axis = 0; axis < 3; ++axis) {
                const std::string_view token = text_.next();
                const std::optional<double> value = parseReal(token);
                if (!value)
                    return fail(token.empty() ? "expected the coordinates of vertex " + std::to_string(vertex) +
                                                    " before the end of the file"
                                              : "vertex " + std::to_string(vertex) + ": expected three numbers x y z");
                if (!toFiniteFloat(*value, corners[k][axis]))
                    return fail("vertex " + std::to_string(vertex) + " is not finite");
            }
        }
        if (!keyword("endloop") || !keyword("endfacet")) return false;
        addTriangle(mesh_, corners);
        return true;
    }

    // The next word must be `word` (any case).
    bool keyword(std::string_view word) {
        const std::string_view token = text_.next();
        if (sameWord(token, word)) return true;
        return fail("expected \"" + std::string(word) + "\"" + (token.empty() ? " before the end of the file" : ""));
    }

    bool fail(const std::string& what) {
        error_ = at(source_, text_.line(), what);
        return false;
    }

    TextCursor text_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    Mesh& mesh_;
    std::string& error_;
};

}  // namespace

bool readStl(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error) {
    if (bytes.size() >= kHeaderBytes) {
        const std::uint64_t count = loadLittleU32(bytes.data() + 80);
        if (bytes.size() == kHeaderBytes + kFacetBytes * count) return readBinary(bytes, source, maxTriangles, mesh, error);
    }
    if (AsciiReader(bytes, source, maxTriangles, mesh, error).read()) return true;
    // A binary file whose header begins with "solid" and whose size is wrong
    // (truncated, or padded) lands here: say so beside the ASCII error.
    if (bytes.size() >= kHeaderBytes && bytes.find('\0') != std::string_view::npos)
        error += " (as ASCII; as binary STL, its size is not 84 + 50 bytes per triangle its header declares)";
    return false;
}

}  // namespace versor::io::detail
