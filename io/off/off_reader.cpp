// OFF, the Object File Format of Geomview's manual ("OFF Files"), as the
// Princeton Shape Benchmark, CGAL, libigl and MeshLab write it:
//
//   [ST][C][N][4][n]OFF          the keyword; 4 and n (other dimensions) are refused
//   VERTICES FACES [EDGES]       on the keyword's line or the next; EDGES is not used
//   x y z [nx ny nz] [r g b [a]] [s t]   one vertex a line, in that order (N, C, ST)
//   n i0 i1 ... i(n-1) [colour]  one face a line, indices from 0
//
// '#' begins a comment to the end of its line; blank lines are skipped. The
// text is read a line at a time, so whatever follows the values versor uses
// on a line (alpha, texture coordinates, a face's colour) is ignored. A
// keyword with the vertex count glued to it ("OFF490 518 0", as ModelNet's
// files have) is read too. Binary OFF ("OFF BINARY") is refused.
//
// Before anything is allocated the counts are checked against the budget and
// against the bytes that follow them: each vertex line takes at least six
// bytes ("0 0 0" and its line end), each face at least eight ("3 0 1 2").
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "src/mesh_readers.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

// What the header keyword says: [ST][C][N][4][n]OFF, then perhaps digits
// glued on (the vertex count).
struct Keyword {
    bool colours = false;
    bool normals = false;
    bool otherDimension = false;  ///< 4 or n: not three coordinates a vertex
    std::string_view glued;       ///< digits right after "OFF"
};

bool allDigits(std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The prefixes in the order the manual gives them; case matters (N is
// normals, n a dimension).
std::optional<Keyword> parseKeyword(std::string_view word) {
    const std::size_t off = word.find("OFF");
    if (off == std::string_view::npos || !allDigits(word.substr(off + 3))) return std::nullopt;
    Keyword k;
    k.glued = word.substr(off + 3);
    std::string_view prefix = word.substr(0, off);
    const auto take = [&](std::string_view p) {
        if (prefix.substr(0, p.size()) != p) return false;
        prefix.remove_prefix(p.size());
        return true;
    };
    take("ST");
    k.colours = take("C");
    k.normals = take("N");
    k.otherDimension = take("4");
    k.otherDimension = take("n") || k.otherDimension;
    if (!prefix.empty()) return std::nullopt;
    return k;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// The non-blank lines of the text, comments removed, each with its number.
// Lines end at "\n", "\r\n" or a lone "\r", as TextCursor counts them.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}

    /// The next line that holds a token, or false at the end of the text.
    bool next(std::string_view& line) {
        while (at_ < text_.size()) {
            std::size_t end = at_;
            while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') ++end;
            std::string_view content = text_.substr(at_, end - at_);
            at_ = end < text_.size() && text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n' ? end + 2
                                                                                                              : end + 1;
            ++number_;
            content = content.substr(0, content.find('#'));
            if (std::any_of(content.begin(), content.end(), [](char c) { return !isSpace(c); })) {
                line = content;
                return true;
            }
        }
        return false;
    }
    /// The number of the last line read (from 1), or of the last line of the text at its end.
    std::size_t number() const { return number_; }
    /// Bytes after the last line read.
    std::size_t remaining() const { return text_.size() - std::min(at_, text_.size()); }

private:
    std::string_view text_;
    std::size_t at_ = 0;
    std::size_t number_ = 0;
};

class OffReader {
public:
    OffReader(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh, std::string& error)
        : lines_(bytes), source_(source), maxTriangles_(maxTriangles), mesh_(mesh), error_(error) {}

    bool read() { return readHeader() && readVertices() && readFaces(); }

private:
    bool readHeader() {
        std::string_view line;
        if (!lines_.next(line)) return fail("expected the keyword OFF");
        TextCursor words(line);
        const std::optional<Keyword> keyword = parseKeyword(words.next());
        // The signature let only such a keyword through; this is its reader's own check.
        if (!keyword) return fail("expected the keyword OFF, COFF, NOFF or CNOFF (ST may come first)");
        if (keyword->otherDimension)
            return fail("4OFF and nOFF (vertices of other than three coordinates) are not read; "
                        "expected OFF, COFF, NOFF or CNOFF");
        keyword_ = *keyword;
        // The counts: after the keyword on its line, else on the next line.
        // A fourth word is enough to refuse them, so no more are kept.
        std::vector<std::string_view> counts;
        if (!keyword_.glued.empty()) counts.push_back(keyword_.glued);
        for (std::string_view w = words.next(); !w.empty() && counts.size() < 4; w = words.next()) {
            if (counts.empty() && w == "BINARY") return fail("binary OFF is not read; expected OFF text");
            counts.push_back(w);
        }
        if (counts.empty()) {
            if (!lines_.next(line)) return fail("the file ends before the counts: vertices, faces and edges");
            TextCursor next(line);
            for (std::string_view w = next.next(); !w.empty() && counts.size() < 4; w = next.next()) counts.push_back(w);
        }
        std::int64_t value[3] = {0, 0, 0};
        bool wellFormed = counts.size() == 2 || counts.size() == 3;
        for (std::size_t i = 0; wellFormed && i < counts.size(); ++i) {
            const std::optional<std::int64_t> n = parseInteger(counts[i]);
            wellFormed = n && *n >= 0;
            if (wellFormed) value[i] = *n;
        }
        if (!wellFormed)
            return fail("expected the counts \"VERTICES FACES EDGES\", whole numbers of at least 0 (EDGES may be left out)");
        vertexCount_ = std::uint64_t(value[0]);
        faceCount_ = std::uint64_t(value[1]);
        // Every face is at least one triangle, every vertex could be used.
        if (vertexCount_ > maxVertices(maxTriangles_)) return fail(tooManyVertices(maxTriangles_));
        if (faceCount_ > maxTriangles_) return fail(tooManyTriangles(maxTriangles_));
        // The vertex count is now below 2^32, but a budget of SIZE_MAX lets
        // the face count reach 2^63: the arithmetic is checked.
        std::uint64_t needed = 0, faceBytes = 0;
        if (__builtin_mul_overflow(faceCount_, std::uint64_t(8), &faceBytes) ||
            __builtin_add_overflow(vertexCount_ * 6, faceBytes, &needed) || needed > lines_.remaining() + 1)
            return fail("the counts declare more vertices and faces than the rest of the file can hold");
        return true;
    }

    bool readVertices() {
        mesh_.vertices.reserve(std::size_t(vertexCount_));
        mesh_.hasVertexColors = keyword_.colours;
        const std::size_t values = 3 + (keyword_.normals ? 3 : 0) + (keyword_.colours ? 3 : 0);
        const char* expected = keyword_.normals && keyword_.colours ? "x y z nx ny nz r g b"
                               : keyword_.normals                   ? "x y z nx ny nz"
                               : keyword_.colours                   ? "x y z r g b"
                                                                    : "x y z";
        double brightest = 0;  // of any colour component
        for (std::uint64_t v = 0; v < vertexCount_; ++v) {
            const auto what = [v] { return "vertex " + std::to_string(v); };
            std::string_view line;
            if (!lines_.next(line))
                return fail("the file ends after " + std::to_string(v) + " of the " + std::to_string(vertexCount_) +
                            " vertices the counts declare");
            TextCursor words(line);
            double value[9] = {};
            for (std::size_t i = 0; i < values; ++i) {
                const std::optional<double> number = parseReal(words.next());
                if (!number) return fail(what() + ": expected the numbers " + expected);
                value[i] = *number;
            }
            Vertex vertex{glm::vec3(0), glm::vec3(0), glm::vec3(1)};
            for (int axis = 0; axis < 3; ++axis)
                if (!toFiniteFloat(value[axis], vertex.position[axis])) return fail(what() + " is not finite");
            if (keyword_.normals) {
                // A normal that is not finite is left zero: computed from the triangles.
                glm::vec3 n(0);
                for (int axis = 0; axis < 3; ++axis)
                    if (!toFiniteFloat(value[3 + axis], n[axis])) n = glm::vec3(0);
                vertex.normal = n;
            }
            if (keyword_.colours) {
                const double* rgb = value + (keyword_.normals ? 6 : 3);
                for (int c = 0; c < 3; ++c) {
                    if (!std::isfinite(rgb[c])) return fail(what() + " has a colour that is not finite");
                    brightest = std::max(brightest, rgb[c]);
                    vertex.color[c] = float(std::clamp(rgb[c], 0.0, 255.0));
                }
            }
            mesh_.vertices.push_back(vertex);
        }
        // Geomview writes colours from 0 to 1, MeshLab and CGAL from 0 to
        // 255; a file with any component above 1 is taken to be the latter.
        if (keyword_.colours)
            for (Vertex& vertex : mesh_.vertices)
                vertex.color = glm::clamp(brightest > 1 ? vertex.color / 255.0f : vertex.color, 0.0f, 1.0f);
        return true;
    }

    bool readFaces() {
        mesh_.indices.reserve(3 * std::size_t(faceCount_));
        std::vector<std::uint32_t> polygon;
        for (std::uint64_t f = 0; f < faceCount_; ++f) {
            const auto what = [f] { return "face " + std::to_string(f); };
            std::string_view line;
            if (!lines_.next(line))
                return fail("the file ends after " + std::to_string(f) + " of the " + std::to_string(faceCount_) +
                            " faces the counts declare");
            TextCursor words(line);
            const std::optional<std::int64_t> count = parseInteger(words.next());
            if (!count || *count < 0) return fail(what() + ": expected its number of vertices, then their indices");
            if (*count < 3)
                return fail(what() + " has " + std::to_string(*count) + " vertices; a face needs at least 3");
            // Before its indices are read, so a huge count takes no memory.
            if (!withinBudget(mesh_.triangleCount(), std::size_t(*count) - 2, maxTriangles_))
                return fail(tooManyTriangles(maxTriangles_));
            polygon.clear();
            for (std::int64_t k = 0; k < *count; ++k) {
                const std::string_view word = words.next();
                if (word.empty())
                    return fail(what() + ": expected " + std::to_string(*count) + " vertex indices, found " + std::to_string(k));
                const std::optional<std::int64_t> index = parseInteger(word);
                if (!index) return fail(what() + ": expected whole numbers as its vertex indices");
                if (*index < 0 || std::uint64_t(*index) >= vertexCount_)
                    return fail(what() + " uses vertex " + std::to_string(*index) + ", outside the " +
                                std::to_string(vertexCount_) + " vertices (OFF indices count from 0)");
                polygon.push_back(std::uint32_t(*index));
            }
            // What follows the indices is the face's colour, which versor does not use.
            for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
                mesh_.indices.insert(mesh_.indices.end(), {polygon[0], polygon[k], polygon[k + 1]});
        }
        return true;
    }

    bool fail(const std::string& what) {
        error_ = at(source_, std::max<std::size_t>(lines_.number(), 1), what);
        return false;
    }

    Lines lines_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    Mesh& mesh_;
    std::string& error_;
    Keyword keyword_;
    std::uint64_t vertexCount_ = 0, faceCount_ = 0;
};

}  // namespace

bool looksLikeOff(std::string_view bytes) {
    // The first token that is not in a comment.
    std::size_t i = 0;
    while (i < bytes.size()) {
        if (isSpace(bytes[i])) {
            ++i;
        } else if (bytes[i] == '#') {
            while (i < bytes.size() && bytes[i] != '\n' && bytes[i] != '\r') ++i;
        } else {
            std::size_t end = i;
            while (end < bytes.size() && !isSpace(bytes[end]) && bytes[end] != '#') ++end;
            return parseKeyword(bytes.substr(i, end - i)).has_value();
        }
    }
    return false;
}

bool readOff(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error) {
    return OffReader(bytes, source, maxTriangles, mesh, error).read();
}

}  // namespace versor::io::detail
