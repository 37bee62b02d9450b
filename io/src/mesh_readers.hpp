#pragma once
// What the mesh file readers share: one entry point per format, messages that
// name the file and line without quoting it, the triangle budget, a cursor
// over whitespace-separated text, and number parsing that refuses what it
// does not understand instead of reading it as zero.
//
// A reader fills a Mesh with positions, indices and whatever normals the file
// has (a zero normal means "none"); mesh_file.cpp then checks every index and
// position, makes every normal unit (computing the missing ones from the
// triangles) and computes the bounds, so no reader can skip those checks.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "versor/io/mesh_formats.hpp"
#include "versor/scene/mesh.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

// --- The readers (one file each) ---------------------------------------------

// Each returns false with `error` set (through `at()`) when the bytes are not
// a mesh it can read, or would exceed `maxTriangles`.
bool readObj(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error);
bool readStl(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error);
bool readPly(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error);
bool readOff(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error);
/// OFF's signature: the first token outside a comment is its keyword
/// ([ST][C][N][4][n]OFF), beside the reader that parses it the same way.
bool looksLikeOff(std::string_view bytes);
/// `binary`: the bytes are a GLB container, else glTF JSON.
bool readGltf(std::string_view bytes, bool binary, const MeshSource& source, std::size_t maxTriangles,
              Mesh& mesh, std::string& error);

/// The checks every reader's output passes (indices in range, positions
/// finite, normals unit, bounds), done once for all readers.
bool finishMesh(Mesh& mesh, const MeshSource& source, std::size_t maxTriangles, std::string& error);

// --- Messages ----------------------------------------------------------------

/// "cube.obj: what" or, with a line (counted from 1), "cube.obj:12: what".
std::string at(const MeshSource& source, std::string_view what);
std::string at(const MeshSource& source, std::size_t line, std::string_view what);

// --- Budgets -----------------------------------------------------------------

/// The error for a file that holds more than `maxTriangles` triangles.
std::string tooManyTriangles(std::size_t maxTriangles);
/// True when `have` + `adding` triangles stay within `maxTriangles`.
inline bool withinBudget(std::size_t have, std::size_t adding, std::size_t maxTriangles) {
    return have <= maxTriangles && adding <= maxTriangles - have;
}
/// A mesh may hold at most three vertices for each triangle it may hold (a
/// vertex beyond that cannot belong to a triangle), which bounds the memory a
/// file of tiny vertices can ask for.
inline std::size_t maxVertices(std::size_t maxTriangles) {
    constexpr std::size_t kIndexable = UINT32_MAX;
    return maxTriangles > kIndexable / 3 ? kIndexable : 3 * maxTriangles;
}
std::string tooManyVertices(std::size_t maxTriangles);

// --- Numbers -----------------------------------------------------------------

/// A decimal number as text formats write it ([+|-]digits[.digits][e[+|-]digits],
/// and the nan and inf that callers refuse). Empty when the token is not
/// wholly a number. A number too large for a double is infinite, one too
/// small is zero.
std::optional<double> parseReal(std::string_view token);
/// A whole decimal number ([+|-]digits). Empty when the token is not wholly
/// one or does not fit in 64 bits.
std::optional<std::int64_t> parseInteger(std::string_view token);
/// `value` as a finite float; false when it is not finite or is beyond the
/// range of a float (where the conversion would be undefined).
bool toFiniteFloat(double value, float& out);

// --- Text --------------------------------------------------------------------

/// Whitespace-separated tokens of a text, with the line each is on. Lines end
/// at "\n", "\r\n" or a lone "\r".
class TextCursor {
public:
    explicit TextCursor(std::string_view text, std::size_t firstLine = 1) : text_(text), line_(firstLine) {}

    /// The next token, or empty at the end of the text; line() is then its line.
    std::string_view next();
    /// Skips the rest of the current line (after the last token returned).
    void skipLine();
    /// The line of the last token returned (or of the end, after the last).
    std::size_t line() const { return tokenLine_; }
    /// Bytes not yet read.
    std::size_t remaining() const { return text_.size() - at_; }

private:
    static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
    std::string_view text_;
    std::size_t at_ = 0;
    std::size_t line_;           ///< line of text_[at_]
    std::size_t tokenLine_ = 0;  ///< line of the last token
};

/// True when the two words are equal ignoring ASCII case.
bool sameWord(std::string_view a, std::string_view b);

}  // namespace versor::io::detail
