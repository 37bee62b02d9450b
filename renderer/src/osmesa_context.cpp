// The OSMesa backend: a GL 4.5 core context rendered by llvmpipe in this
// process. versor draws into its own framebuffer objects, so the buffer
// OSMesa is given is only there to make the context current.
#include <GL/osmesa.h>

#include <array>
#include <vector>

#include "gl.hpp"
#include "versor/render/gl_context.hpp"
#include "versor/render/render_error.hpp"

namespace versor::render {

namespace {
class OsmesaContext final : public GlContext {
public:
    OsmesaContext() {
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                                  OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (!context_)
            throw RenderError("OSMesa could not create an OpenGL 4.5 core context (OSMesaCreateContextAttribs failed); "
                              "is Mesa's libOSMesa (llvmpipe) installed?");
        try {
            makeCurrent();
        } catch (...) {
            OSMesaDestroyContext(context_);
            throw;
        }
        const auto text = [](GLenum name) {
            const auto* s = reinterpret_cast<const char*>(glGetString(name));
            return std::string(s ? s : "");
        };
        info_.backend = "osmesa";
        info_.renderer = text(GL_RENDERER);
        info_.version = text(GL_VERSION);
        glGetIntegerv(GL_MAX_SAMPLES, &info_.maxSamples);
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.maxRenderbufferSize);
        if (info_.renderer.empty())
            throw RenderError("the OSMesa context answers no GL_RENDERER: versor is linked against a GL library "
                              "that is not OSMesa's");
    }
    ~OsmesaContext() override {
        // Release the context from the thread before destroying it; Mesa
        // frees a current context's drawable only when it is unbound.
        if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }

    void makeCurrent() override {
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
            throw RenderError("OSMesa could not make its context current (OSMesaMakeCurrent failed)");
    }

private:
    static constexpr int kSide = 16;
    OSMesaContext context_ = nullptr;
    std::array<unsigned char, kSide * kSide * 4> buffer_{};
};
}  // namespace

std::unique_ptr<GlContext> createOffscreenContext() { return std::make_unique<OsmesaContext>(); }

}  // namespace versor::render
