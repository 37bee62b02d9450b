#pragma once
// An OpenGL 4.5 core context with no window: the one seam between versor's
// drawing code and the platform. The drawing code calls gl* functions
// directly and renders into its own framebuffer objects, so it needs nothing
// from a backend but a current context.
//
// Backends: OSMesa (Mesa's llvmpipe, in process, no display) now. Mesa 25.1
// removed OSMesa; EGL with EGL_MESA_platform_surfaceless is its successor and
// also reaches GPUs. An EGL backend is one more implementation of GlContext
// (eglGetPlatformDisplay, eglCreateContext with EGL_NO_SURFACE) linked with
// libEGL and libOpenGL, which export the same gl* symbols libOSMesa does.
#include <memory>
#include <string>

namespace versor::render {

struct GlContextInfo {
    std::string backend;   ///< "osmesa"
    std::string renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    int maxSamples = 1;    ///< GL_MAX_SAMPLES
    int maxRenderbufferSize = 0;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;
    const GlContextInfo& info() const { return info_; }
    /// Makes this the calling thread's current context (creation already does).
    virtual void makeCurrent() = 0;

protected:
    GlContext() = default;
    GlContextInfo info_;
};

/// Creates and makes current a GL 4.5 core context on the best available
/// backend. Throws RenderError with the backend's message when none works.
std::unique_ptr<GlContext> createOffscreenContext();

}  // namespace versor::render
