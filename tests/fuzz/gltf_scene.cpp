// Fuzz target: a glTF asset's bytes given as the scene itself (`versor render
// anim.gltf`): the node tree, the meshes and an animation's channels. A scene
// it returns must keep the loader's promises: every object's world matrix
// finite at any time (before, between and after the keys), its parents
// before it, a skin's joints objects of the scene with a matrix each, every
// skinned vertex's weights summing to 1 over joints the skin has, and every
// part's triangles and texcoords within the mesh. A broken promise traps.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "gltf/gltf_scene.hpp"
#include "versor/scene/animation.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace versor::scene;
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const bool binary = bytes.starts_with("glTF");
    // No folder to read from: a buffer may only be a data: URI or the GLB's own.
    const io::LoadResult r = io::detail::loadGltfScene(bytes, binary, "fuzz.gltf", "/nonexistent", {});
    if (!r.scene) {
        if (!r.diagnostics.hasErrors()) __builtin_trap();  // a failure always says why
        return 0;
    }
    const Scene& s = *r.scene;
    for (std::size_t i = 0; i < s.objects.size(); ++i)
        if (s.objects[i].parent && *s.objects[i].parent >= i) __builtin_trap();
    for (const Object& o : s.objects) {
        if (!o.mesh) continue;
        const Mesh& m = *o.mesh;
        if (!m.texcoords.empty() && m.texcoords.size() != m.vertices.size()) __builtin_trap();
        for (const MeshPart& part : m.parts) {
            if (part.firstIndex % 3 || part.indexCount % 3 || part.firstIndex + part.indexCount > m.indices.size()) __builtin_trap();
            if (part.texture && (part.texture->bytes.empty() || m.texcoords.empty())) __builtin_trap();
        }
        if (!o.skin) continue;
        if (m.skin.size() != m.vertices.size() || o.skin->inverseBind.size() != o.skin->joints.size()) __builtin_trap();
        if (o.skin->joints.empty() || o.skin->joints.size() > base::Limits::maxJoints || m.maxJoint >= o.skin->joints.size()) __builtin_trap();
        for (const std::size_t j : o.skin->joints)
            if (j >= s.objects.size()) __builtin_trap();
        for (const VertexSkin& v : m.skin) {
            float sum = 0;
            for (std::size_t c = 0; c < 4; ++c) {
                if (!(v.weights[c] >= 0) || (v.weights[c] > 0 && v.joints[c] >= o.skin->joints.size())) __builtin_trap();
                sum += v.weights[c];
            }
            if (!(std::abs(sum - 1) < 1e-4f)) __builtin_trap();
        }
    }
    std::vector<ObjectState> states;
    const double last = s.output.timeOfFrame(s.output.frameCount - 1);
    for (const double t : {-1.0, 0.0, last / 3, last / 2, last, last + 1}) {
        evaluateScene(s, t, states);
        for (const ObjectState& state : states)
            for (int c = 0; c < 4; ++c)
                for (int row = 0; row < 4; ++row)
                    if (!std::isfinite(state.world[c][row])) __builtin_trap();
    }
    return 0;
}
