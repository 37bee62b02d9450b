// The OSMesa backend: a GL 4.5 core context rendered by llvmpipe in this
// process. versor draws into its own framebuffer objects, so the buffer
// OSMesa is given is only there to make the context current.
// gl.hpp first: <GL/osmesa.h> brings <GL/gl.h>, whose GL 1.1 block would
// otherwise hide the pointer typedefs <GL/glcorearb.h> has for it.
#include "gl.hpp"

#include <GL/osmesa.h>

#include <array>
#include <chrono>

#include "gl_backends.hpp"
#include "gl_library.hpp"
#include "versor/base/errors.hpp"

namespace versor::render::backends {

namespace {
constexpr const char* kLibrary = "libOSMesa.so.8";

// The OSMesa calls versor makes, from libOSMesa opened on first use (gl_library.hpp).
struct OsmesaApi {
    decltype(&OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) GetProcAddress = nullptr;
    decltype(&OSMesaGetCurrentContext) GetCurrentContext = nullptr;
    decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
};

const OsmesaApi& osmesa() {
    static const OsmesaApi loaded = [] {
        void* library = detail::openGlLibrary(kLibrary, "libosmesa6");
        OsmesaApi api;
        api.CreateContextAttribs = detail::librarySymbol<decltype(&OSMesaCreateContextAttribs)>(library, kLibrary, "OSMesaCreateContextAttribs");
        api.MakeCurrent = detail::librarySymbol<decltype(&OSMesaMakeCurrent)>(library, kLibrary, "OSMesaMakeCurrent");
        api.GetProcAddress = detail::librarySymbol<decltype(&OSMesaGetProcAddress)>(library, kLibrary, "OSMesaGetProcAddress");
        api.GetCurrentContext = detail::librarySymbol<decltype(&OSMesaGetCurrentContext)>(library, kLibrary, "OSMesaGetCurrentContext");
        api.DestroyContext = detail::librarySymbol<decltype(&OSMesaDestroyContext)>(library, kLibrary, "OSMesaDestroyContext");
        return api;
    }();
    return loaded;
}

class OsmesaContext final : public GlContext {
public:
    OsmesaContext() {
        const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                                  OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        auto t0 = std::chrono::steady_clock::now();
        const auto step = [&](const char* name) {
            const auto now = std::chrono::steady_clock::now();
            info_.startup.push_back({name, t0, now});
            t0 = now;
        };
        const OsmesaApi& api = osmesa();
        step("libOSMesa opened (with LLVM inside it)");
        context_ = api.CreateContextAttribs(attributes, nullptr);
        if (!context_)
            throw base::SystemFailure("OSMesa could not create an OpenGL 4.5 core context (OSMesaCreateContextAttribs failed); "
                              "is Mesa's libOSMesa (Debian: libosmesa6) installed?");
        step("OSMesa context created (llvmpipe and LLVM started)");
        try {
            makeCurrent();
            functions_ = loadGlFunctions(osmesa().GetProcAddress, "OSMesaGetProcAddress");
            describe(functions_, "osmesa");
            step("OSMesa context made current, GL entry points loaded");
        } catch (...) {
            release();
            throw;
        }
    }
    ~OsmesaContext() override { release(); }

    void makeCurrent() override {
        if (!osmesa().MakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
            throw base::SystemFailure("OSMesa could not make its context current (OSMesaMakeCurrent failed)");
    }

private:
    void release() {
        // Release the context from the thread before destroying it; Mesa
        // frees a current context's drawable only when it is unbound.
        if (osmesa().GetCurrentContext() == context_) osmesa().MakeCurrent(nullptr, nullptr, 0, 0, 0);
        osmesa().DestroyContext(context_);
    }

    static constexpr int kSide = 16;
    OSMesaContext context_ = nullptr;
    std::array<unsigned char, kSide * kSide * 4> buffer_{};
    GlFunctions functions_;
};
}  // namespace

std::unique_ptr<GlContext> openOsmesa() { return std::make_unique<OsmesaContext>(); }

}  // namespace versor::render::backends
