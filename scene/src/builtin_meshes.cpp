// The built-in meshes, generated in code. Every triangle is emitted through
// MeshBuilder::triangle, which orders it counter-clockwise seen from outside
// (the side its vertex normals point to), so no generator can get the
// winding wrong.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "versor/scene/mesh.hpp"

namespace versor::scene {

namespace {
constexpr float kTau = 2 * std::numbers::pi_v<float>;

class MeshBuilder {
public:
    explicit MeshBuilder(glm::vec3 color = glm::vec3(1)) : color_(color) {}
    std::uint32_t vertex(glm::vec3 position, glm::vec3 normal) {
        mesh_.vertices.push_back({position, glm::normalize(normal), color_});
        return std::uint32_t(mesh_.vertices.size() - 1);
    }
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        const auto& v = mesh_.vertices;
        const glm::vec3 face = glm::cross(v[b].position - v[a].position, v[c].position - v[a].position);
        if (glm::dot(face, v[a].normal + v[b].normal + v[c].normal) < 0) std::swap(b, c);
        mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
    }
    void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        triangle(a, b, c);
        triangle(a, c, d);
    }
    void setColor(glm::vec3 color) { color_ = color; }
    /// Appends another mesh, each vertex transformed by `f`.
    template <class Transform>
    void append(const Mesh& other, Transform f) {
        const auto base = std::uint32_t(mesh_.vertices.size());
        for (const Vertex& v : other.vertices) mesh_.vertices.push_back({f(v.position), f(v.normal), color_});
        for (std::uint32_t i : other.indices) mesh_.indices.push_back(base + i);
    }
    Mesh finish(bool vertexColors = false) {
        mesh_.hasVertexColors = vertexColors;
        mesh_.computeBounds();
        return std::move(mesh_);
    }

private:
    Mesh mesh_;
    glm::vec3 color_;
};

Mesh cube() {
    MeshBuilder b;
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0), u(0), v(0);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1;
            v[(axis + 2) % 3] = 1;
            const auto corner = [&](float su, float sv) { return b.vertex(n + su * u + sv * v, n); };
            b.quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1));
        }
    return b.finish();
}

Mesh uvSphere(int segments, int rings) {
    MeshBuilder b;
    std::vector<std::uint32_t> index;
    for (int r = 0; r <= rings; ++r) {
        const float polar = std::numbers::pi_v<float> * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            const float azimuth = kTau * float(s) / float(segments);
            const glm::vec3 p(std::sin(polar) * std::cos(azimuth), std::cos(polar), std::sin(polar) * std::sin(azimuth));
            index.push_back(b.vertex(p, p));
        }
    }
    const auto at = [&](int r, int s) { return index[std::size_t(r * (segments + 1) + s)]; };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            if (r != 0) b.triangle(at(r, s), at(r, s + 1), at(r + 1, s));
            if (r != rings - 1) b.triangle(at(r, s + 1), at(r + 1, s + 1), at(r + 1, s));
        }
    return b.finish();
}

Mesh icosphere(int subdivisions) {
    const float t = (1 + std::sqrt(5.0f)) / 2;
    std::vector<glm::vec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                     {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (auto& p : points) p = glm::normalize(p);
    std::vector<std::array<std::uint32_t, 3>> faces = {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
        {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(points.size()));
            if (inserted) points.push_back(glm::normalize(points[a] + points[b]));
            return it->second;
        };
        std::vector<std::array<std::uint32_t, 3>> finer;
        finer.reserve(faces.size() * 4);
        for (const auto& f : faces) {
            const std::uint32_t ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
            finer.push_back({f[0], ab, ca});
            finer.push_back({f[1], bc, ab});
            finer.push_back({f[2], ca, bc});
            finer.push_back({ab, bc, ca});
        }
        faces = std::move(finer);
    }
    MeshBuilder b;
    for (const auto& p : points) b.vertex(p, p);
    for (const auto& f : faces) b.triangle(f[0], f[1], f[2]);
    return b.finish();
}

Mesh torus(int segments, int sides, float minor) {
    MeshBuilder b;
    std::vector<std::uint32_t> index;
    for (int s = 0; s <= segments; ++s) {
        const float u = kTau * float(s) / float(segments);
        const glm::vec3 ring(std::cos(u), 0, std::sin(u));
        for (int k = 0; k <= sides; ++k) {
            const float v = kTau * float(k) / float(sides);
            const glm::vec3 n = std::cos(v) * ring + glm::vec3(0, std::sin(v), 0);
            index.push_back(b.vertex(ring + minor * n, n));
        }
    }
    const auto at = [&](int s, int k) { return index[std::size_t(s * (sides + 1) + k)]; };
    for (int s = 0; s < segments; ++s)
        for (int k = 0; k < sides; ++k) b.quad(at(s, k), at(s + 1, k), at(s + 1, k + 1), at(s, k + 1));
    return b.finish();
}

// A solid of revolution about +Y between y0 and y1, radius r0 at y0 and r1
// at y1, with flat caps where the radius is non-zero.
void frustum(MeshBuilder& b, int segments, float y0, float r0, float y1, float r1) {
    const float slope = (r0 - r1) / (y1 - y0);  // normal's Y per unit of radial normal
    for (int s = 0; s < segments; ++s) {
        const float a0 = kTau * float(s) / float(segments), a1 = kTau * float(s + 1) / float(segments);
        const glm::vec3 d0(std::cos(a0), 0, std::sin(a0)), d1(std::cos(a1), 0, std::sin(a1));
        const glm::vec3 n0 = d0 + glm::vec3(0, slope, 0), n1 = d1 + glm::vec3(0, slope, 0);
        const glm::vec3 nMid = glm::normalize(n0 + n1);
        const auto lower0 = b.vertex(r0 * d0 + glm::vec3(0, y0, 0), n0);
        const auto lower1 = b.vertex(r0 * d1 + glm::vec3(0, y0, 0), n1);
        // At an apex every segment gets its own vertex, normal half-way, so
        // the shading does not pinch.
        const auto upper0 = b.vertex(r1 * d0 + glm::vec3(0, y1, 0), r1 > 0 ? n0 : nMid);
        const auto upper1 = b.vertex(r1 * d1 + glm::vec3(0, y1, 0), r1 > 0 ? n1 : nMid);
        b.triangle(lower0, lower1, upper1);
        if (r1 > 0) b.triangle(lower0, upper1, upper0);
        for (const auto& [y, r, ny] : {std::tuple{y0, r0, -1.0f}, std::tuple{y1, r1, 1.0f}}) {
            if (r <= 0) continue;
            const glm::vec3 n(0, ny, 0);
            b.triangle(b.vertex({0, y, 0}, n), b.vertex(r * d0 + glm::vec3(0, y, 0), n),
                       b.vertex(r * d1 + glm::vec3(0, y, 0), n));
        }
    }
}

Mesh cylinder(int segments) {
    MeshBuilder b;
    frustum(b, segments, -1, 1, 1, 1);
    return b.finish();
}

Mesh cone(int segments) {
    MeshBuilder b;
    frustum(b, segments, -1, 1, 1, 0);
    return b.finish();
}

Mesh plane() {
    MeshBuilder b;
    const glm::vec3 n(0, 1, 0);
    b.quad(b.vertex({-1, 0, -1}, n), b.vertex({1, 0, -1}, n), b.vertex({1, 0, 1}, n), b.vertex({-1, 0, 1}, n));
    return b.finish();
}

// An arrow along +Y from 0 to 1: shaft to 0.72, head to the tip.
Mesh arrowAlongY(int segments) {
    MeshBuilder b;
    frustum(b, segments, 0, 0.05f, 0.72f, 0.05f);
    frustum(b, segments, 0.72f, 0.13f, 1, 0);
    return b.finish();
}

// Rotations taking +Y to each axis, applied to positions and normals alike.
glm::vec3 yToX(glm::vec3 p) { return {p.y, -p.x, p.z}; }
glm::vec3 yToZ(glm::vec3 p) { return {p.x, -p.z, p.y}; }
glm::vec3 identity(glm::vec3 p) { return p; }

Mesh arrow(int segments) {
    MeshBuilder b;
    b.append(arrowAlongY(segments), yToX);
    return b.finish();
}

Mesh axes(int segments) {
    const Mesh unit = arrowAlongY(segments);
    MeshBuilder b;
    b.setColor({0.9f, 0.15f, 0.12f});
    b.append(unit, yToX);
    b.setColor({0.2f, 0.8f, 0.2f});
    b.append(unit, identity);
    b.setColor({0.15f, 0.35f, 0.95f});
    b.append(unit, yToZ);
    return b.finish(true);
}

Mesh makeShape(const std::string& name, const BuiltinParameters& p) {
    if (name == "cube") return cube();
    if (name == "sphere") return uvSphere(p.segments, p.rings);
    if (name == "icosphere") return icosphere(p.subdivisions);
    if (name == "torus") return torus(p.segments, p.rings, float(p.minorRadius));
    if (name == "cylinder") return cylinder(p.segments);
    if (name == "cone") return cone(p.segments);
    if (name == "plane") return plane();
    if (name == "arrow") return arrow(std::max(8, p.segments / 2));
    if (name == "axes") return axes(std::max(8, p.segments / 2));
    throw std::invalid_argument("makeBuiltinMesh(): no built-in mesh named \"" + name + "\"");
}
}  // namespace

double Bounds::radius() const { return glm::length(max - min) * 0.5; }

void Mesh::computeBounds() {
    if (vertices.empty()) {
        bounds = {};
        return;
    }
    bounds.min = bounds.max = glm::dvec3(vertices.front().position);
    for (const Vertex& v : vertices) {
        bounds.min = glm::min(bounds.min, glm::dvec3(v.position));
        bounds.max = glm::max(bounds.max, glm::dvec3(v.position));
    }
}

const std::vector<std::string>& builtinMeshNames() {
    static const std::vector<std::string> names = {"cube", "sphere", "icosphere", "torus", "cylinder",
                                                   "cone", "plane", "arrow", "axes"};
    return names;
}

bool isBuiltinMesh(const std::string& name) {
    const auto& names = builtinMeshNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::size_t builtinTriangleCount(const std::string& name, const BuiltinParameters& p) {
    const auto segments = std::size_t(p.segments), rings = std::size_t(p.rings);
    const std::size_t arrowSegments = std::size_t(std::max(8, p.segments / 2));
    if (name == "cube") return 12;
    if (name == "sphere") return segments * (2 * rings - 2);  // one triangle a segment at each pole
    if (name == "icosphere") return std::size_t(20) << (2 * p.subdivisions);
    if (name == "torus") return 2 * segments * rings;
    if (name == "cylinder") return 4 * segments;  // side quad and two caps
    if (name == "cone") return 2 * segments;      // side and base
    if (name == "plane") return 2;
    if (name == "arrow") return 6 * arrowSegments;  // shaft (cylinder) and head (cone)
    if (name == "axes") return 18 * arrowSegments;
    throw std::invalid_argument("builtinTriangleCount(): no built-in mesh named \"" + name + "\"");
}

BuiltinParameters relevantParameters(const std::string& name, const BuiltinParameters& p) {
    BuiltinParameters out;
    if (name == "icosphere") out.subdivisions = p.subdivisions;
    if (name == "sphere" || name == "torus") out.segments = p.segments, out.rings = p.rings;
    if (name == "torus") out.minorRadius = p.minorRadius;
    if (name == "cylinder" || name == "cone") out.segments = p.segments;
    if (name == "arrow" || name == "axes") out.segments = std::max(8, p.segments / 2) * 2;  // what arrow() uses
    return out;
}

Mesh makeBuiltinMesh(const std::string& name, const BuiltinParameters& p) {
    Mesh mesh = makeShape(name, p);
    mesh.closed = name != "plane";
    return mesh;
}

}  // namespace versor::scene
