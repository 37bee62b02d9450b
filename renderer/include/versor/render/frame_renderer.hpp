#pragma once
// Draws frames of one scene with OpenGL. Shaders are compiled and meshes
// uploaded once, when it is made; a frame only sets transforms and draws,
// then reads the picture back.
#include <memory>
#include <vector>

#include "versor/render/camera_rig.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/image/image.hpp"
#include "versor/scene/animation.hpp"
#include "versor/scene/scene.hpp"

namespace versor::render {

struct FrameSize {
    int width = 0, height = 0, samples = 1;
};

class FrameRenderer {
public:
    /// Draws with `context`'s GL, which must be current on the calling thread
    /// and outlive the renderer. Throws UnsupportedRequest when the GL cannot
    /// give `size` (too many samples, too large) and SystemFailure on GL failure.
    FrameRenderer(const scene::Scene& scene, const FrameSize& size, const GlContext& context);
    ~FrameRenderer();
    FrameRenderer(const FrameRenderer&) = delete;
    FrameRenderer& operator=(const FrameRenderer&) = delete;

    /// Frames that may be drawn before the oldest is read.
    static constexpr int kFramesInFlight = 2;

    /// Draws the objects in the given states (scene::evaluateScene's output)
    /// and starts copying the frame into a pixel buffer object, so the GL
    /// can finish it while the next frame is drawn. Contract: fewer than
    /// kFramesInFlight frames are waiting to be read.
    void draw(const std::vector<scene::ObjectState>& states);
    /// Reads the oldest drawn frame into `image` (resized as needed): RGBA
    /// when the frames carry alpha, RGB (3 bytes a pixel) when they do not.
    /// Contract: a frame is waiting.
    void read(image::Image& image);

    /// Whether frames carry alpha (the background is transparent).
    bool alpha() const;
    /// How long each step of making it took (the shaders, the uploads), in order.
    const std::vector<TimedStep>& setupSteps() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace versor::render
