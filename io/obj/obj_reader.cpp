// OBJ through tinyobjloader's callback interface, from the bytes versor read
// (never from a path). No material reader is given, so tinyobjloader skips
// every `mtllib` line and opens no file at all; versor draws no OBJ materials.
//
// tinyobjloader reads any token it cannot parse as 0 (`v nan 1 2` is the
// origin's x) and face indices through atoi (which wraps on overflow), so each
// `v` and `f` line it reports is checked here too: the line is found from how
// far the parser has read (the stream is a buffer over the bytes), and its
// tokens must be numbers and indices as written, or the file is refused at
// that line.
#include <tiny_obj_loader.h>

#include <cmath>
#include <istream>
#include <limits>
#include <streambuf>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "src/mesh_readers.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

// scene/CMakeLists.txt links tinyobjloader_double, whose callbacks pass
// doubles; with the float library the header would declare different
// callback types than the library calls.
static_assert(std::is_same_v<tinyobj::real_t, double>, "link tinyobjloader::tinyobjloader_double");

namespace {

// The bytes as a stream, read in place; consumed() says how far the parser is.
class MemoryBuffer : public std::streambuf {
public:
    explicit MemoryBuffer(std::string_view bytes) {
        // A get area only: the buffer is never written through.
        char* begin = const_cast<char*>(bytes.data());
        setg(begin, begin, begin + bytes.size());
    }
    std::size_t consumed() const { return std::size_t(gptr() - eback()); }
};

constexpr std::uint32_t kNoNormal = std::numeric_limits<std::uint32_t>::max();

struct Corner {
    std::uint32_t position;
    std::uint32_t normal;  ///< kNoNormal when the corner names none
};

// A forward reference (an index past the vertices read so far) is checked at
// the end, against every vertex of the file; the largest one is kept.
struct LatestReference {
    std::size_t index = 0;
    std::size_t line = 0;
    bool any = false;
    void note(std::size_t i, std::size_t atLine) {
        if (!any || i > index) *this = {i, atLine, true};
    }
};

// The first `limit` words of a line (space or tab separated).
std::vector<std::string_view> splitWords(std::string_view line, std::size_t limit) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size() && out.size() < limit) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// Before tinyobjloader runs: the triangles of every `f` line (corners − 2),
// counted lexically, must fit the budget. tinyobjloader holds a face's
// corners in memory before it calls back, so a file with one face of a
// billion corners is refused here, at that line, instead of there.
bool checkFaceBudget(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, std::string& error) {
    std::size_t triangles = 0, line = 1;
    for (std::size_t start = 0; start < bytes.size(); ++line) {
        std::size_t end = start;
        while (end < bytes.size() && bytes[end] != '\n' && bytes[end] != '\r') ++end;
        std::size_t i = start;
        while (i < end && (bytes[i] == ' ' || bytes[i] == '\t')) ++i;
        if (i + 1 < end && bytes[i] == 'f' && (bytes[i + 1] == ' ' || bytes[i + 1] == '\t')) {
            std::size_t corners = 0;
            for (std::size_t k = i + 1; k < end; ++k)
                if (bytes[k] != ' ' && bytes[k] != '\t' && (bytes[k - 1] == ' ' || bytes[k - 1] == '\t')) ++corners;
            if (corners >= 3 && !withinBudget(triangles, corners - 2, maxTriangles)) {
                error = at(source, line, tooManyTriangles(maxTriangles));
                return false;
            }
            if (corners >= 3) triangles += corners - 2;
        }
        // One line end: "\r\n", or a lone "\n" or "\r" (as tinyobjloader reads them).
        start = end < bytes.size() && bytes[end] == '\r' && end + 1 < bytes.size() && bytes[end + 1] == '\n' ? end + 2 : end + 1;
    }
    return true;
}

class ObjReader {
public:
    ObjReader(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles)
        : bytes_(bytes), source_(source), maxTriangles_(maxTriangles), buffer_(bytes) {}

    bool read(Mesh& mesh, std::string& error) {
        if (!checkFaceBudget(bytes_, source_, maxTriangles_, error)) return false;
        tinyobj::callback_t callbacks;
        callbacks.vertex_cb = [](void* self, double x, double y, double z, double) {
            static_cast<ObjReader*>(self)->vertex(x, y, z);
        };
        callbacks.normal_cb = [](void* self, double x, double y, double z) {
            static_cast<ObjReader*>(self)->normal(x, y, z);
        };
        callbacks.index_cb = [](void* self, tinyobj::index_t* indices, int count) {
            static_cast<ObjReader*>(self)->face(indices, count);
        };
        std::istream stream(&buffer_);
        // Its warnings name materials from the file; they are not kept.
        tinyobj::LoadObjWithCallback(stream, callbacks, this, /*readMatFn=*/nullptr, nullptr, nullptr);
        if (error_.empty()) checkReferences();
        if (!error_.empty()) {
            error = error_;
            return false;
        }
        build(mesh);
        return true;
    }

private:
    // --- The line the parser has just read ---------------------------------

    // tinyobjloader has consumed the line and its terminator ("\n", "\r\n" or
    // a lone "\r") when it calls back; returns that line's text and sets line_.
    std::string_view currentLine() {
        std::size_t end = buffer_.consumed();
        if (end > 0 && bytes_[end - 1] == '\n') {
            --end;
            if (end > 0 && bytes_[end - 1] == '\r') --end;
        } else if (end > 0 && bytes_[end - 1] == '\r') {
            --end;
        }
        std::size_t start = end;
        while (start > 0 && bytes_[start - 1] != '\n' && bytes_[start - 1] != '\r') --start;
        for (; counted_ < start; ++counted_) {
            const char c = bytes_[counted_];
            if (c == '\n' || (c == '\r' && (counted_ + 1 >= bytes_.size() || bytes_[counted_ + 1] != '\n'))) ++linesBefore_;
        }
        line_ = linesBefore_ + 1;
        return bytes_.substr(start, end - start);
    }

    // The words after the keyword (`v`, `f`) that starts the line, at most `limit`.
    std::vector<std::string_view> arguments(std::size_t limit) {
        std::vector<std::string_view> words = splitWords(currentLine(), limit == SIZE_MAX ? limit : limit + 1);
        if (!words.empty()) words.erase(words.begin());
        return words;
    }

    void fail(const std::string& what) {
        if (error_.empty()) error_ = at(source_, line_, what);
    }

    // --- Callbacks -----------------------------------------------------------

    void vertex(double x, double y, double z) {
        if (!error_.empty()) return;
        const std::vector<std::string_view> words = arguments(3);  // x y z; a w or colours after them are not read
        const std::size_t index = positions_.size();
        if (words.size() < 3) return fail("vertex " + std::to_string(index) + ": expected three coordinates x y z");
        glm::vec3 p;
        const double parsed[3] = {x, y, z};
        for (int axis = 0; axis < 3; ++axis) {
            // The token must be a number as written (tinyobjloader reads
            // "nan" or "abc" as 0), and finite (as tinyobjloader read it and
            // as a float).
            const std::optional<double> written = parseReal(words[std::size_t(axis)]);
            if (!written) return fail("vertex " + std::to_string(index) + ": expected three numbers x y z");
            if (!std::isfinite(*written) || !toFiniteFloat(parsed[axis], p[axis]))
                return fail("vertex " + std::to_string(index) + " is not finite");
        }
        if (positions_.size() >= maxVertices(maxTriangles_)) return fail(tooManyVertices(maxTriangles_));
        positions_.push_back(p);
    }

    void normal(double x, double y, double z) {
        if (!error_.empty()) return;
        glm::vec3 n(0);
        // An unusable normal stays zero and is computed from the triangles.
        if (!toFiniteFloat(x, n.x) || !toFiniteFloat(y, n.y) || !toFiniteFloat(z, n.z)) n = glm::vec3(0);
        normals_.push_back(n);
    }

    void face(const tinyobj::index_t* indices, int count) {
        if (!error_.empty()) return;
        // As many words as tinyobjloader found corners (checkFaceBudget bounded them), and one more if there is one.
        const std::vector<std::string_view> words = arguments(count < 0 ? 0 : std::size_t(count) + 1);
        const std::size_t number = faces_++;
        if (count < 0 || words.size() != std::size_t(count))
            return fail("face " + std::to_string(number) + ": expected corners v, v/vt, v//vn or v/vt/vn");
        polygon_.clear();
        for (std::size_t k = 0; k < words.size(); ++k) {
            // v[/vt[/vn]]: v and vn must be whole numbers as written.
            std::string_view parts[3];
            std::size_t part = 0, start = 0;
            const std::string_view word = words[k];
            for (std::size_t i = 0; i <= word.size(); ++i) {
                if (i < word.size() && word[i] != '/') continue;
                if (part == 3) return fail("face " + std::to_string(number) + ": a corner has more than v/vt/vn");
                parts[part++] = word.substr(start, i - start);
                start = i + 1;
            }
            Corner corner{};
            if (!reference(parts[0], indices[k].vertex_index, positions_.size(), number, "vertex", latestPosition_,
                           corner.position))
                return;
            corner.normal = kNoNormal;
            if (part == 3 && !parts[2].empty() &&
                !reference(parts[2], indices[k].normal_index, normals_.size(), number, "normal", latestNormal_,
                           corner.normal))
                return;
            polygon_.push_back(corner);
        }
        if (polygon_.size() < 3) return;  // a point or an edge: nothing to draw
        const std::size_t triangles = polygon_.size() - 2;
        if (!withinBudget(corners_.size() / 3, triangles, maxTriangles_)) return fail(tooManyTriangles(maxTriangles_));
        for (std::size_t k = 1; k + 1 < polygon_.size(); ++k)
            corners_.insert(corners_.end(), {polygon_[0], polygon_[k], polygon_[k + 1]});
    }

    // One index of a corner: `written` is its token, `parsed` what
    // tinyobjloader made of it, `known` how many of its kind are read so far.
    // OBJ counts from 1, and negative indices count back from the latest.
    bool reference(std::string_view written, int parsed, std::size_t known, std::size_t faceNumber, const char* kind,
                   LatestReference& latest, std::uint32_t& out) {
        const std::string where = "face " + std::to_string(faceNumber) + ": ";
        const std::optional<std::int64_t> value = parseInteger(written);
        if (!value || *value != parsed) {
            fail(where + "expected a whole number as each corner's " + kind + " index");
            return false;
        }
        if (parsed == 0) {
            fail(where + "a " + kind + " index of 0; OBJ indices count from 1");
            return false;
        }
        std::int64_t index = parsed > 0 ? std::int64_t(parsed) - 1 : std::int64_t(known) + parsed;
        if (index < 0) {
            fail(where + "a relative " + kind + " index reaches before the first " + kind);
            return false;
        }
        latest.note(std::size_t(index), line_);
        out = std::uint32_t(index);
        return true;
    }

    // --- After the file ------------------------------------------------------

    void checkReferences() {
        if (latestPosition_.any && latestPosition_.index >= positions_.size()) {
            line_ = latestPosition_.line;
            fail("a face uses a vertex past the " + std::to_string(positions_.size()) + " vertices of the file");
        } else if (latestNormal_.any && latestNormal_.index >= normals_.size()) {
            line_ = latestNormal_.line;
            fail("a face uses a normal past the " + std::to_string(normals_.size()) + " normals of the file");
        }
    }

    // One vertex per distinct (position, normal) pair the corners use.
    void build(Mesh& mesh) {
        std::vector<std::uint32_t> plain(positions_.size(), kNoNormal);  // corners without a normal
        std::unordered_map<std::uint64_t, std::uint32_t> paired;
        mesh.indices.reserve(corners_.size());
        for (const Corner& c : corners_) {
            std::uint32_t* slot = nullptr;
            if (c.normal == kNoNormal) {
                slot = &plain[c.position];
            } else {
                const auto [it, added] = paired.try_emplace(std::uint64_t(c.position) << 32 | c.normal, kNoNormal);
                slot = &it->second;
            }
            if (*slot == kNoNormal) {
                *slot = std::uint32_t(mesh.vertices.size());
                const glm::vec3 n = c.normal == kNoNormal ? glm::vec3(0) : normals_[c.normal];
                mesh.vertices.push_back({positions_[c.position], n, glm::vec3(1)});
            }
            mesh.indices.push_back(*slot);
        }
    }

    std::string_view bytes_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    MemoryBuffer buffer_;
    std::size_t counted_ = 0;      ///< bytes whose line ends are counted
    std::size_t linesBefore_ = 0;  ///< line ends before counted_
    std::size_t line_ = 0;         ///< the line being checked
    std::string error_;            ///< the first error; the rest of the file is ignored
    std::vector<glm::vec3> positions_, normals_;
    std::vector<Corner> corners_;  ///< three per triangle
    std::vector<Corner> polygon_;
    std::size_t faces_ = 0;
    LatestReference latestPosition_, latestNormal_;
};

}  // namespace

bool readObj(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error) {
    return ObjReader(bytes, source, maxTriangles).read(mesh, error);
}

}  // namespace versor::io::detail
