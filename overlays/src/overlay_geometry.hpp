#pragma once
// Triangle meshes for the overlays: tubes along polylines (trails, axes,
// arcs), cones (arrow heads), spheres (markers) and the feature edges of a
// mesh as thin tubes (ghosts). Drawn as ordinary triangles, they are
// depth-tested and anti-aliased with the scene's own samples.
#include <cstddef>
#include <vector>

#include "versor/scene/mesh.hpp"
#include "versor/scene/scene.hpp"

namespace versor::overlays::detail {

// Overlays are objects of the scene model: its types read best unqualified here.
using namespace versor::scene;

class OverlayMeshBuilder {
public:
    explicit OverlayMeshBuilder(Vec3 color) : color_(color) {}
    /// A tube of `radius` through `points` (open ends).
    void tube(const std::vector<Vec3>& points, double radius, int sides = 6);
    /// A cone from a base disc of `radius` at `base` to `tip`.
    void cone(const Vec3& base, const Vec3& tip, double radius, int sides = 12);
    void sphere(const Vec3& center, double radius, int rings = 8, int segments = 12);
    /// The mesh, with per-vertex colour; empty when nothing was added.
    Mesh finish();

private:
    std::uint32_t vertex(const Vec3& position, const Vec3& normal);
    void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    Vec3 color_;
    Mesh mesh_;
};

/// The edges of `mesh` where its faces meet at more than 30 degrees, or
/// that belong to one face only: what a wireframe needs to show its shape;
/// every edge for a smooth mesh with fewer than 12 of them (a sphere, a
/// torus). At most `maxEdges`, the longest kept.
std::vector<std::pair<Vec3, Vec3>> featureEdges(const Mesh& mesh, std::size_t maxEdges);

/// Two unit vectors that make a right-handed frame with the unit `axis`.
void perpendiculars(const Vec3& axis, Vec3& u, Vec3& v);

}  // namespace versor::overlays::detail
