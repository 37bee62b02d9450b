#include "overlay_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <glm/geometric.hpp>

namespace versor::overlays::detail {

// Overlays are objects of the scene model: its types read best unqualified here.
using namespace versor::scene;

void perpendiculars(const Vec3& axis, Vec3& u, Vec3& v) {
    const Vec3 helper = std::abs(axis.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    u = glm::normalize(glm::cross(axis, helper));
    v = glm::cross(axis, u);
}

std::uint32_t OverlayMeshBuilder::vertex(const Vec3& position, const Vec3& normal) {
    mesh_.vertices.push_back({glm::vec3(position), glm::vec3(normal), glm::vec3(color_)});
    return std::uint32_t(mesh_.vertices.size() - 1);
}

void OverlayMeshBuilder::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
}

void OverlayMeshBuilder::tube(const std::vector<Vec3>& points, double radius, int sides) {
    if (points.size() < 2) return;
    // One ring of vertices a point, each ring at right angles to the path;
    // the frame is carried along (parallel transport) so the tube never twists.
    Vec3 previousU{0};
    std::uint32_t previousRing = 0;
    bool havePrevious = false;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 ahead = points[std::min(i + 1, points.size() - 1)] - points[i == 0 ? 0 : i - 1];
        const double length = glm::length(ahead);
        if (!(length > 1e-12)) continue;  // a repeated point: the tube goes on from the last ring
        const Vec3 t = ahead / length;
        Vec3 u, v;
        if (havePrevious && glm::length(previousU - t * glm::dot(previousU, t)) > 1e-6) {
            u = glm::normalize(previousU - t * glm::dot(previousU, t));
            v = glm::cross(t, u);
        } else {
            perpendiculars(t, u, v);
        }
        const std::uint32_t ring = std::uint32_t(mesh_.vertices.size());
        for (int s = 0; s < sides; ++s) {
            const double a = 2 * std::numbers::pi * s / sides;
            const Vec3 n = std::cos(a) * u + std::sin(a) * v;
            vertex(points[i] + radius * n, n);
        }
        if (havePrevious)
            for (int s = 0; s < sides; ++s) {
                const auto s1 = std::uint32_t((s + 1) % sides);
                triangle(previousRing + std::uint32_t(s), ring + std::uint32_t(s), ring + s1);
                triangle(previousRing + std::uint32_t(s), ring + s1, previousRing + s1);
            }
        previousRing = ring;
        previousU = u;
        havePrevious = true;
    }
}

void OverlayMeshBuilder::cone(const Vec3& base, const Vec3& tip, double radius, int sides) {
    const Vec3 axis = tip - base;
    const double height = glm::length(axis);
    if (!(height > 0)) return;
    const Vec3 t = axis / height;
    Vec3 u, v;
    perpendiculars(t, u, v);
    const std::uint32_t centre = vertex(base, -t);
    std::vector<std::uint32_t> rim, side, apex;
    for (int s = 0; s < sides; ++s) {
        const double a = 2 * std::numbers::pi * s / sides;
        const Vec3 r = std::cos(a) * u + std::sin(a) * v;
        rim.push_back(vertex(base + radius * r, -t));
        const Vec3 n = glm::normalize(r * height + t * radius);
        side.push_back(vertex(base + radius * r, n));
        apex.push_back(vertex(tip, n));
    }
    for (int s = 0; s < sides; ++s) {
        const auto s1 = std::size_t((s + 1) % sides);
        triangle(centre, rim[s1], rim[std::size_t(s)]);
        triangle(side[std::size_t(s)], side[s1], apex[std::size_t(s)]);
    }
}

void OverlayMeshBuilder::sphere(const Vec3& center, double radius, int rings, int segments) {
    const std::uint32_t first = std::uint32_t(mesh_.vertices.size());
    for (int r = 0; r <= rings; ++r) {
        const double polar = std::numbers::pi * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const double a = 2 * std::numbers::pi * s / segments;
            const Vec3 n(std::sin(polar) * std::cos(a), std::cos(polar), std::sin(polar) * std::sin(a));
            vertex(center + radius * n, n);
        }
    }
    const auto at = [&](int r, int s) { return first + std::uint32_t(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            triangle(at(r, s), at(r, s + 1), at(r + 1, s + 1));
            triangle(at(r, s), at(r + 1, s + 1), at(r + 1, s));
        }
}

Mesh OverlayMeshBuilder::finish() {
    mesh_.hasVertexColors = true;
    mesh_.closed = false;
    mesh_.computeBounds();
    return std::move(mesh_);
}

std::vector<std::pair<Vec3, Vec3>> featureEdges(const Mesh& mesh, std::size_t maxEdges) {
    // Vertices are welded by position: a flat-shaded mesh repeats each corner per face.
    std::map<std::array<float, 3>, std::uint32_t> welded;
    std::vector<std::uint32_t> id(mesh.vertices.size());
    std::vector<Vec3> positions;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const glm::vec3& p = mesh.vertices[i].position;
        const auto [it, added] = welded.emplace(std::array<float, 3>{p.x, p.y, p.z}, std::uint32_t(positions.size()));
        if (added) positions.emplace_back(p);
        id[i] = it->second;
    }
    struct EdgeFaces {
        Vec3 firstNormal{0};
        int faces = 0;
        bool sharp = false;
    };
    std::map<std::pair<std::uint32_t, std::uint32_t>, EdgeFaces> edges;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t c[3] = {id[mesh.indices[t]], id[mesh.indices[t + 1]], id[mesh.indices[t + 2]]};
        const Vec3 n = glm::cross(positions[c[1]] - positions[c[0]], positions[c[2]] - positions[c[0]]);
        const double area = glm::length(n);
        if (!(area > 0)) continue;
        for (int e = 0; e < 3; ++e) {
            const auto key = std::minmax(c[e], c[(e + 1) % 3]);
            EdgeFaces& f = edges[{key.first, key.second}];
            if (f.faces == 0) f.firstNormal = n / area;
            else if (glm::dot(f.firstNormal, n / area) < std::cos(30.0 * std::numbers::pi / 180)) f.sharp = true;
            ++f.faces;
        }
    }
    std::vector<std::pair<Vec3, Vec3>> out;
    for (const auto& [key, f] : edges)
        if (f.sharp || f.faces == 1) out.emplace_back(positions[key.first], positions[key.second]);
    // A smooth closed mesh (a sphere, a torus) has no such edge: its wireframe is every edge.
    if (out.size() < 12) {
        out.clear();
        for (const auto& [key, f] : edges) out.emplace_back(positions[key.first], positions[key.second]);
    }
    if (out.size() > maxEdges) {
        std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
            return glm::length(a.second - a.first) > glm::length(b.second - b.first);
        });
        out.resize(maxEdges);
    }
    return out;
}

}  // namespace versor::overlays::detail
