// Fuzz target: the text of a scene file, as `versor validate`, `render` and
// `check` read one from a pull request, then what they do with a scene that
// loads: print its diagnostics and evaluate its animation. The scene's folder
// does not exist, so a mesh path is refused and never read (mesh files have
// their own targets).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "versor/scene/animation.hpp"
#include "versor/scene/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    namespace scene = versor::scene;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const scene::LoadResult result = scene::loadSceneText(text, "fuzz.toml", "/nonexistent");
    for (const scene::Diagnostic& d : result.diagnostics.all()) (void)scene::format(d);
    // A scene loads exactly when there is no error.
    if (result.scene.has_value() == result.diagnostics.hasErrors()) __builtin_trap();
    if (!result.scene) return 0;

    const scene::Output& output = result.scene->output;
    std::vector<scene::ObjectState> states;
    for (const std::int64_t frame : {std::int64_t(0), output.frameCount / 2, output.frameCount - 1})
        scene::evaluateScene(*result.scene, output.timeOfFrame(frame), states);
    return 0;
}
