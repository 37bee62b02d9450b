#pragma once
// Rendering small frames in the test process and reading their pixels.
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include <doctest/doctest.h>

#include "versor/render/frame_renderer.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/scene/animation.hpp"
#include "versor/io/scene_loader.hpp"

namespace versor::test {

/// The backend these tests draw with: VERSOR_BACKEND, which CTest sets to
/// each backend the build has in turn (tests/render/CMakeLists.txt).
inline render::Backend backend() {
    const char* name = std::getenv("VERSOR_BACKEND");
    if (!name || !*name) return render::Backend::Auto;
    const auto b = render::parseBackend(name);
    if (!b) throw std::invalid_argument(std::string("VERSOR_BACKEND=") + name + ": expected " + render::kBackendNames);
    return *b;
}

/// One context for the whole test process, as versor itself uses one per
/// run; made current on each use, since renderSequence makes its own.
inline render::GlContext& context() {
    static const std::unique_ptr<render::GlContext> c = render::createOffscreenContext(backend());
    c->makeCurrent();
    return *c;
}

inline scene::Scene parseScene(const std::string& text) {
    auto r = io::loadSceneText(text, "test.toml", ".");
    std::string messages;
    for (const auto& d : r.diagnostics.all()) messages += base::format(d) + "\n";
    INFO(messages);
    REQUIRE(r.scene);
    return std::move(*r.scene);
}

inline image::Image renderImage(const scene::Scene& s, double time = 0, int samplesOverride = 0) {
    render::FrameSize size{s.output.width, s.output.height, samplesOverride ? samplesOverride : s.output.samples};
    render::FrameRenderer renderer(s, size, context());
    std::vector<scene::ObjectState> states;
    scene::evaluateScene(s, time, states);
    renderer.draw(states);
    image::Image image;
    renderer.read(image);
    return image;
}

inline image::Image renderText(const std::string& text, double time = 0) { return renderImage(parseScene(text), time); }

struct Rgba {
    int r = 0, g = 0, b = 0, a = 255;
    bool operator==(const Rgba&) const = default;
};

inline Rgba pixel(const image::Image& image, int x, int yFromTop) {
    const std::uint8_t* p = image.pixelFromTop(x, yFromTop);
    return {p[0], p[1], p[2], image.channels == 4 ? p[3] : 255};
}

/// Differs from `background` by more than 8 levels in some channel.
inline bool isObject(const image::Image& image, int x, int y, Rgba background) {
    const Rgba p = pixel(image, x, y);
    return std::abs(p.r - background.r) > 8 || std::abs(p.g - background.g) > 8 || std::abs(p.b - background.b) > 8;
}

/// A 64x64 orthographic view down −Z onto the XY plane, 4 units tall: pixel
/// centre (x, y from the top) sees world (x + 0.5 − 32, 32 − y − 0.5) / 16.
inline const char* kOrthographicFront =
    "[output]\nsize = [64, 64]\nsamples = 1\nbackground = [0.2, 0.4, 0.6]\n"
    "[camera]\nprojection = \"orthographic\"\nheight = 4\nposition = [0, 0, 10]\ntarget = [0, 0, 0]\nup = [0, 1, 0]\n";
inline const Rgba kBackground{51, 102, 153, 255};

}  // namespace versor::test
