// PLY, as Greg Turk's format describes it: a text header of elements and
// their properties, then the data in ascii, binary_little_endian or
// binary_big_endian. Read here: the `vertex` element (x, y, z of any scalar
// type; optional nx, ny, nz; optional red, green, blue as uchar or float) and
// the `face` element (the list `vertex_indices` or `vertex_index`, any
// integer count and index type, each polygon fanned into triangles). Every
// other element and property is skipped by its declared type.
//
// Hostile headers are the danger: before any data is read, the counts the
// header declares are checked against the bytes that follow it (each value
// takes at least its size in binary, or one character and a separator in
// ascii), and every list count against the bytes left, so no count can make
// the reader allocate or loop beyond what the file holds.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "src/mesh_readers.hpp"

namespace versor::io::detail {

// The readers fill the scene model: its types read best unqualified here.
using namespace versor::scene;

namespace {

constexpr std::size_t kMaxHeaderBytes = 64 * 1024;

enum class Encoding { Ascii, LittleEndian, BigEndian };
enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<Type> typeNamed(std::string_view name) {
    static constexpr std::pair<std::string_view, Type> kNames[] = {
        {"char", Type::Int8},     {"int8", Type::Int8},     {"uchar", Type::UInt8},   {"uint8", Type::UInt8},
        {"short", Type::Int16},   {"int16", Type::Int16},   {"ushort", Type::UInt16}, {"uint16", Type::UInt16},
        {"int", Type::Int32},     {"int32", Type::Int32},   {"uint", Type::UInt32},   {"uint32", Type::UInt32},
        {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64},
    };
    for (const auto& [text, type] : kNames)
        if (name == text) return type;
    return std::nullopt;
}

std::size_t sizeOf(Type t) {
    switch (t) {
        case Type::Int8: case Type::UInt8: return 1;
        case Type::Int16: case Type::UInt16: return 2;
        case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
        case Type::Float64: return 8;
    }
    return 1;
}

bool isInteger(Type t) { return t != Type::Float32 && t != Type::Float64; }

// The range of an integer type, for ascii values.
std::pair<double, double> rangeOf(Type t) {
    switch (t) {
        case Type::Int8: return {-128, 127};
        case Type::UInt8: return {0, 255};
        case Type::Int16: return {-32768, 32767};
        case Type::UInt16: return {0, 65535};
        case Type::Int32: return {-2147483648.0, 2147483647.0};
        case Type::UInt32: return {0, 4294967295.0};
        default: return {-HUGE_VAL, HUGE_VAL};
    }
}

struct Property {
    std::string name;
    bool list = false;
    Type countType = Type::UInt8;  ///< lists only
    Type type = Type::Float32;     ///< the value, or each item of a list
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t line = 0;  ///< of its header line
};

struct Header {
    Encoding encoding = Encoding::Ascii;
    std::vector<Element> elements;
    std::size_t dataOffset = 0;  ///< first byte after end_header's line
    std::size_t dataLine = 0;    ///< line of that byte (ascii)
};

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) out.push_back(line.substr(start, i - start));
    }
    return out;
}

// total += count · each, false on overflow.
bool addProduct(std::uint64_t& total, std::uint64_t count, std::uint64_t each) {
    std::uint64_t product = 0;
    if (__builtin_mul_overflow(count, each, &product)) return false;
    return !__builtin_add_overflow(total, product, &total);
}

class HeaderParser {
public:
    HeaderParser(std::string_view bytes, const MeshSource& source, std::string& error)
        : bytes_(bytes), source_(source), error_(error) {}

    bool parse(Header& header) {
        // The whole header must lie within kMaxHeaderBytes: a file without
        // end_header is refused after reading that much, never more.
        const std::string_view window = bytes_.substr(0, kMaxHeaderBytes);
        bool haveFormat = false;
        std::size_t at = 0;
        for (std::size_t line = 1;; ++line) {
            const std::size_t end = window.find('\n', at);
            if (end == std::string_view::npos)
                return fail(line, bytes_.size() > kMaxHeaderBytes
                                      ? "no end_header line within the first " + std::to_string(kMaxHeaderBytes) +
                                            " bytes; a PLY header may be at most that long"
                                      : std::string("the header ends without an end_header line"));
            std::string_view text = window.substr(at, end - at);
            if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
            at = end + 1;
            const std::vector<std::string_view> w = words(text);
            if (line == 1) continue;  // "ply", checked before the reader runs
            if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
            if (w[0] == "end_header") {
                if (w.size() != 1) return fail(line, "expected end_header alone on its line");
                if (!haveFormat) return fail(line, "the header has no format line before end_header");
                header.dataOffset = at;
                header.dataLine = line + 1;
                return true;
            }
            if (w[0] == "format") {
                if (haveFormat) return fail(line, "a second format line");
                if (w.size() != 3 || w[2] != "1.0")
                    return fail(line, "expected \"format ascii 1.0\", \"format binary_little_endian 1.0\" or "
                                      "\"format binary_big_endian 1.0\"");
                if (w[1] == "ascii") header.encoding = Encoding::Ascii;
                else if (w[1] == "binary_little_endian") header.encoding = Encoding::LittleEndian;
                else if (w[1] == "binary_big_endian") header.encoding = Encoding::BigEndian;
                else return fail(line, "expected the format ascii, binary_little_endian or binary_big_endian");
                haveFormat = true;
                continue;
            }
            if (w[0] == "element") {
                const std::optional<std::int64_t> count = w.size() == 3 ? parseInteger(w[2]) : std::nullopt;
                if (!count || *count < 0) return fail(line, "expected \"element NAME COUNT\" with a whole COUNT of at least 0");
                for (const Element& e : header.elements)
                    if (e.name == w[1]) return fail(line, "an element declared twice");
                header.elements.push_back({std::string(w[1]), std::uint64_t(*count), {}, line});
                continue;
            }
            if (w[0] == "property") {
                if (header.elements.empty()) return fail(line, "a property before any element");
                Property property;
                if (w.size() == 5 && w[1] == "list") {
                    const auto countType = typeNamed(w[2]), itemType = typeNamed(w[3]);
                    if (!countType || !itemType)
                        return fail(line, "expected \"property list COUNT_TYPE ITEM_TYPE NAME\" with PLY types "
                                          "(char, uchar, short, ushort, int, uint, float, double)");
                    if (!isInteger(*countType)) return fail(line, "a list's count must be of an integer type");
                    property = {std::string(w[4]), true, *countType, *itemType};
                } else if (w.size() == 3 && w[1] != "list") {
                    const auto type = typeNamed(w[1]);
                    if (!type)
                        return fail(line, "expected \"property TYPE NAME\" with a PLY type "
                                          "(char, uchar, short, ushort, int, uint, float, double)");
                    property = {std::string(w[2]), false, Type::UInt8, *type};
                } else {
                    return fail(line, "expected \"property TYPE NAME\" or \"property list COUNT_TYPE ITEM_TYPE NAME\"");
                }
                std::vector<Property>& properties = header.elements.back().properties;
                for (const Property& p : properties)
                    if (p.name == property.name) return fail(line, "a property declared twice in one element");
                properties.push_back(std::move(property));
                continue;
            }
            return fail(line, "expected a header line: format, element, property, comment or end_header");
        }
    }

private:
    bool fail(std::size_t line, const std::string& what) {
        error_ = at(source_, line, what);
        return false;
    }

    std::string_view bytes_;
    const MeshSource& source_;
    std::string& error_;
};

// The data after the header: one value at a time, as its declared type.
class DataInput {
public:
    enum class Status { Ok, End, NotANumber };

    DataInput(std::string_view data, Encoding encoding, std::size_t firstLine)
        : data_(data), encoding_(encoding), text_(data, firstLine) {}

    bool ascii() const { return encoding_ == Encoding::Ascii; }
    std::size_t remaining() const { return ascii() ? text_.remaining() : data_.size() - at_; }
    std::size_t line() const { return text_.line(); }

    Status read(Type type, double& value) { return ascii() ? readText(type, value) : readBinary(type, value); }

private:
    Status readText(Type type, double& value) {
        const std::string_view token = text_.next();
        if (token.empty()) return Status::End;
        if (isInteger(type)) {
            const std::optional<std::int64_t> whole = parseInteger(token);
            const auto [lo, hi] = rangeOf(type);
            if (!whole || double(*whole) < lo || double(*whole) > hi) return Status::NotANumber;
            value = double(*whole);
            return Status::Ok;
        }
        const std::optional<double> real = parseReal(token);
        if (!real) return Status::NotANumber;
        // A float32 beyond a float's range is infinite, as its binary form would be.
        const bool beyondFloat = std::isfinite(*real) && std::abs(*real) > double(std::numeric_limits<float>::max());
        value = type == Type::Float64 ? *real : beyondFloat ? std::copysign(HUGE_VAL, *real) : double(float(*real));
        return Status::Ok;
    }

    Status readBinary(Type type, double& value) {
        const std::size_t size = sizeOf(type);
        if (data_.size() - at_ < size) return Status::End;
        std::uint64_t bits = 0;
        for (std::size_t i = 0; i < size; ++i) {
            const std::size_t k = encoding_ == Encoding::LittleEndian ? size - 1 - i : i;
            bits = bits << 8 | std::uint64_t(static_cast<unsigned char>(data_[at_ + k]));
        }
        at_ += size;
        switch (type) {
            case Type::Int8: value = double(std::int8_t(std::uint8_t(bits))); break;
            case Type::UInt8: value = double(std::uint8_t(bits)); break;
            case Type::Int16: value = double(std::int16_t(std::uint16_t(bits))); break;
            case Type::UInt16: value = double(std::uint16_t(bits)); break;
            case Type::Int32: value = double(std::int32_t(std::uint32_t(bits))); break;
            case Type::UInt32: value = double(std::uint32_t(bits)); break;
            case Type::Float32: value = double(std::bit_cast<float>(std::uint32_t(bits))); break;
            case Type::Float64: value = std::bit_cast<double>(bits); break;
        }
        return Status::Ok;
    }

    std::string_view data_;
    Encoding encoding_;
    std::size_t at_ = 0;  ///< binary
    TextCursor text_;     ///< ascii
};

// What each property of the vertex element means to versor.
enum class Role { Skip, X, Y, Z, NormalX, NormalY, NormalZ, Red, Green, Blue };
constexpr int kRoleCount = int(Role::Blue) + 1;

Role roleOf(std::string_view name) {
    static constexpr std::pair<std::string_view, Role> kRoles[] = {
        {"x", Role::X},         {"y", Role::Y},         {"z", Role::Z},          {"nx", Role::NormalX},
        {"ny", Role::NormalY},  {"nz", Role::NormalZ},  {"red", Role::Red},      {"green", Role::Green},
        {"blue", Role::Blue},
    };
    for (const auto& [text, role] : kRoles)
        if (name == text) return role;
    return Role::Skip;
}

class PlyReader {
public:
    PlyReader(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh, std::string& error)
        : bytes_(bytes), source_(source), maxTriangles_(maxTriangles), mesh_(mesh), error_(error) {}

    bool read() {
        if (!HeaderParser(bytes_, source_, error_).parse(header_)) return false;
        if (!findLayout() || !checkSizes()) return false;
        DataInput input(bytes_.substr(header_.dataOffset), header_.encoding, header_.dataLine);
        mesh_.vertices.assign(std::size_t(vertexElement_->count), Vertex{glm::vec3(0), glm::vec3(0), glm::vec3(1)});
        if (faceElement_) mesh_.indices.reserve(3 * std::size_t(std::min<std::uint64_t>(faceElement_->count, maxTriangles_)));
        for (const Element& element : header_.elements) {
            if (element.properties.empty()) continue;  // holds nothing, however many it declares
            const bool ok = &element == vertexElement_ ? readVertices(input, element)
                            : &element == faceElement_ ? readFaces(input, element)
                                                       : skipElement(input, element);
            if (!ok) return false;
        }
        return true;
    }

private:
    bool findLayout() {
        for (const Element& e : header_.elements) {
            if (e.name == "vertex") vertexElement_ = &e;
            if (e.name == "face") faceElement_ = &e;
        }
        if (!vertexElement_) return fail(header_.dataLine - 1, "the header declares no vertex element");
        const Element& v = *vertexElement_;
        roles_.assign(v.properties.size(), Role::Skip);
        int count[kRoleCount] = {};
        for (std::size_t i = 0; i < v.properties.size(); ++i) {
            const Role role = roleOf(v.properties[i].name);
            if (role == Role::Skip) continue;
            if (v.properties[i].list) return fail(v.line, "the vertex properties x, y, z, nx, ny, nz, red, green and blue must not be lists");
            roles_[i] = role;
            ++count[int(role)];
        }
        const auto has = [&](Role r) { return count[int(r)] > 0; };
        if (!has(Role::X) || !has(Role::Y) || !has(Role::Z)) return fail(v.line, "the vertex element needs the properties x, y and z");
        // Normals only when all three are there; else they are computed.
        if (!has(Role::NormalX) || !has(Role::NormalY) || !has(Role::NormalZ))
            for (Role& r : roles_)
                if (r == Role::NormalX || r == Role::NormalY || r == Role::NormalZ) r = Role::Skip;
        const int colours = int(has(Role::Red)) + int(has(Role::Green)) + int(has(Role::Blue));
        if (colours != 0 && colours != 3) return fail(v.line, "vertex colours need all of red, green and blue");
        for (std::size_t i = 0; i < v.properties.size(); ++i) {
            const Type t = v.properties[i].type;
            const bool colour = roles_[i] == Role::Red || roles_[i] == Role::Green || roles_[i] == Role::Blue;
            if (colour && t != Type::UInt8 && t != Type::Float32 && t != Type::Float64)
                return fail(v.line, "vertex colours must be uchar (0 to 255) or float (0 to 1)");
        }
        mesh_.hasVertexColors = colours == 3;
        if (v.count > maxVertices(maxTriangles_)) return fail(v.line, tooManyVertices(maxTriangles_));
        if (faceElement_) {
            for (const char* name : {"vertex_indices", "vertex_index"}) {
                for (std::size_t i = 0; i < faceElement_->properties.size() && !faceList_; ++i)
                    if (faceElement_->properties[i].name == name) faceList_ = i;
            }
            if (!faceList_) return fail(faceElement_->line, "the face element has no vertex_indices list");
            const Property& list = faceElement_->properties[*faceList_];
            if (!list.list) return fail(faceElement_->line, "the face property vertex_indices must be a list");
            if (!isInteger(list.type)) return fail(faceElement_->line, "face indices must be of an integer type");
        }
        return true;
    }

    // Every declared value takes at least its size (binary) or a character
    // and a separator (ascii): more than the data can hold is refused here,
    // before anything is allocated for it.
    bool checkSizes() {
        const std::uint64_t available = bytes_.size() - header_.dataOffset;
        std::uint64_t needed = 0;
        for (const Element& e : header_.elements) {
            std::uint64_t each = 0;
            for (const Property& p : e.properties)
                each += header_.encoding == Encoding::Ascii ? 2 : sizeOf(p.list ? p.countType : p.type);
            // The last value of an ascii file needs no separator after it.
            if (!addProduct(needed, e.count, each) ||
                needed > available + (header_.encoding == Encoding::Ascii ? 1 : 0))
                return fail(e.line, "the element declared here has more entries than the rest of the file can hold");
        }
        return true;
    }

    bool readVertices(DataInput& input, const Element& element) {
        for (std::size_t v = 0; v < element.count; ++v) {
            Vertex& vertex = mesh_.vertices[v];
            double position[3] = {0, 0, 0};
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (property.list) {
                    if (!skipList(input, property, "vertex", v)) return false;
                    continue;
                }
                double value = 0;
                if (!value_(input, property.type, value, "vertex", v)) return false;
                const double colour = property.type == Type::UInt8 ? value / 255 : value;
                switch (roles_[p]) {
                    case Role::Skip: break;
                    case Role::X: position[0] = value; break;
                    case Role::Y: position[1] = value; break;
                    case Role::Z: position[2] = value; break;
                    // A normal that is not finite is left zero: computed later.
                    case Role::NormalX: vertex.normal.x = finiteOrZero(value); break;
                    case Role::NormalY: vertex.normal.y = finiteOrZero(value); break;
                    case Role::NormalZ: vertex.normal.z = finiteOrZero(value); break;
                    case Role::Red: case Role::Green: case Role::Blue:
                        if (!std::isfinite(colour))
                            return failAt(input, "vertex " + std::to_string(v) + " has a colour that is not finite");
                        vertex.color[int(roles_[p]) - int(Role::Red)] = float(std::clamp(colour, 0.0, 1.0));
                        break;
                }
            }
            for (int axis = 0; axis < 3; ++axis)
                if (!toFiniteFloat(position[axis], vertex.position[axis]))
                    return failAt(input, "vertex " + std::to_string(v) + " is not finite");
        }
        return true;
    }

    static float finiteOrZero(double value) {
        float out = 0;
        return toFiniteFloat(value, out) ? out : 0.0f;
    }

    bool readFaces(DataInput& input, const Element& element) {
        std::vector<std::uint32_t> polygon;
        const std::uint64_t vertexCount = vertexElement_->count;
        for (std::size_t f = 0; f < element.count; ++f) {
            for (std::size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (p != *faceList_) {
                    if (!(property.list ? skipList(input, property, "face", f) : skipValue(input, property.type, "face", f)))
                        return false;
                    continue;
                }
                std::size_t count = 0;
                if (!listCount(input, property, "face", f, count)) return false;
                // Before the list is read, so a huge polygon takes no memory.
                if (count >= 3 && !withinBudget(mesh_.triangleCount(), count - 2, maxTriangles_))
                    return failAt(input, tooManyTriangles(maxTriangles_));
                polygon.resize(count);
                for (std::size_t k = 0; k < count; ++k) {
                    double index = 0;
                    if (!value_(input, property.type, index, "face", f)) return false;
                    if (index < 0 || index >= double(vertexCount))
                        return failAt(input, "face " + std::to_string(f) + " uses a vertex " +
                                                 (index < 0 ? std::string("index below 0") :
                                                  "past the " + std::to_string(vertexCount) + " vertices the header declares"));
                    polygon[k] = std::uint32_t(index);
                }
                if (count < 3) continue;  // a point or an edge: nothing to draw
                for (std::size_t k = 1; k + 1 < count; ++k)
                    mesh_.indices.insert(mesh_.indices.end(), {polygon[0], polygon[k], polygon[k + 1]});
            }
        }
        return true;
    }

    bool skipElement(DataInput& input, const Element& element) {
        for (std::size_t i = 0; i < element.count; ++i)
            for (const Property& property : element.properties)
                if (!(property.list ? skipList(input, property, "entry", i) : skipValue(input, property.type, "entry", i)))
                    return false;
        return true;
    }

    bool skipValue(DataInput& input, Type type, const char* what, std::size_t i) {
        double ignored = 0;
        return value_(input, type, ignored, what, i);
    }

    bool skipList(DataInput& input, const Property& property, const char* what, std::size_t i) {
        std::size_t count = 0;
        if (!listCount(input, property, what, i, count)) return false;
        for (std::size_t k = 0; k < count; ++k)
            if (!skipValue(input, property.type, what, i)) return false;
        return true;
    }

    // A list's count, refused when its items cannot fit in the bytes left.
    bool listCount(DataInput& input, const Property& property, const char* what, std::size_t i, std::size_t& count) {
        double value = 0;
        if (!value_(input, property.countType, value, what, i)) return false;
        const std::size_t fits = input.ascii() ? (input.remaining() + 1) / 2 : input.remaining() / sizeOf(property.type);
        if (value < 0 || value > double(fits))
            return failAt(input, std::string(what) + " " + std::to_string(i) + " has a list " +
                                     (value < 0 ? "count below 0" : "longer than the rest of the file can hold"));
        count = std::size_t(value);
        return true;
    }

    bool value_(DataInput& input, Type type, double& value, const char* what, std::size_t i) {
        switch (input.read(type, value)) {
            case DataInput::Status::Ok: return true;
            case DataInput::Status::End:
                return failAt(input, "the file ends inside " + std::string(what) + " " + std::to_string(i));
            case DataInput::Status::NotANumber:
                return failAt(input, std::string(what) + " " + std::to_string(i) + ": expected a number of the declared type");
        }
        return false;
    }

    bool failAt(const DataInput& input, const std::string& what) {
        error_ = input.ascii() ? at(source_, input.line(), what) : at(source_, what);
        return false;
    }

    bool fail(std::size_t line, const std::string& what) {
        error_ = at(source_, line, what);
        return false;
    }

    std::string_view bytes_;
    const MeshSource& source_;
    std::size_t maxTriangles_;
    Mesh& mesh_;
    std::string& error_;
    Header header_;
    const Element* vertexElement_ = nullptr;
    const Element* faceElement_ = nullptr;
    std::vector<Role> roles_;  ///< of each vertex property
    std::optional<std::size_t> faceList_;
};

}  // namespace

bool readPly(std::string_view bytes, const MeshSource& source, std::size_t maxTriangles, Mesh& mesh,
             std::string& error) {
    return PlyReader(bytes, source, maxTriangles, mesh, error).read();
}

}  // namespace versor::io::detail
