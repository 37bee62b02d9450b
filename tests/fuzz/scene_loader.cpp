// Fuzz target: the text of a scene file, as `versor validate`, `render` and
// `check` read one from a pull request, then what they do with a scene that
// loads before any GL call: print its diagnostics, evaluate its animation at
// its first, middle and last frames, and frame and light it (the camera rig
// bounds the animation over up to 512 frames), and its label's text at those frames. The scene's folder does not
// exist, so a mesh path is refused and never read (mesh files have targets of
// their own).
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "versor/render/camera_rig.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/frame_label.hpp"
#include "versor/io/scene_loader.hpp"

using namespace versor;  // the libraries by their own names: io::, sequence::, image::, base::

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const io::LoadResult result = io::loadSceneText(text, "fuzz.toml", "/nonexistent");
    for (const base::Diagnostic& d : result.diagnostics.all()) (void)base::format(d);
    // A scene loads exactly when there is no error.
    if (result.scene.has_value() == result.diagnostics.hasErrors()) __builtin_trap();
    if (!result.scene) return 0;

    const scene::Scene& s = *result.scene;
    std::vector<scene::ObjectState> states;
    for (const std::int64_t frame : {std::int64_t(0), s.output.frameCount / 2, s.output.frameCount - 1}) {
        scene::evaluateScene(s, s.output.timeOfFrame(frame), states);
        // The label's text, as the renderer draws it: bounded whatever the fields and formats.
        if (s.output.label &&
            scene::labelText(*s.output.label, s, frame, s.output.timeOfFrame(frame), states).size() > scene::kMaxLabelTextBytes)
            __builtin_trap();
    }
    const double aspect = double(s.output.width) / double(s.output.height);
    const render::View view = render::makeView(s, render::animationBounds(s), aspect);
    (void)render::makeLighting(s, view);
    return 0;
}
