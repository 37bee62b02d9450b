#pragma once
// An OpenGL 4.5 core context with no window: the one seam between versor's
// drawing code and the platform. The drawing code calls GL through the
// context's own table of entry points (loaded with the backend's
// GetProcAddress) and renders into its own framebuffer objects, so it needs
// nothing else from a backend.
//
// Backends, each built when its library is found (renderer/CMakeLists.txt):
// - EGL on a device (EGL_EXT_platform_device): a GPU with no display.
// - EGL surfaceless (EGL_MESA_platform_surfaceless): Mesa's llvmpipe here.
// - OSMesa: llvmpipe in process; Mesa 25.1 and later no longer ship it.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "versor/base/name_table.hpp"
#include "versor/base/result.hpp"
#include "versor/sequence/render_stamp.hpp"

namespace versor::render {

struct GlFunctions;  // renderer/src/gl.hpp

/// Which backend to start. Auto: a hardware EGL device, else EGL
/// surfaceless, else OSMesa. Egl: the EGL ones only, in that order.
/// EglDevice: a hardware EGL device or a failure, never software in its
/// place (but see kSoftwareDeviceVariable).
enum class Backend { Auto, Egl, EglDevice, Osmesa };

/// The names `--backend` and VERSOR_BACKEND take; a description where the
/// name alone does not say what the backend does (for --help).
inline constexpr base::NameTable<Backend, 4> kBackends{{
    {Backend::Auto, "auto", "a GPU through EGL, else EGL surfaceless, else OSMesa"},
    {Backend::Egl, "egl", ""},
    {Backend::EglDevice, "egl-device", "a GPU or a failure"},
    {Backend::Osmesa, "osmesa", ""},
}};
constexpr std::string_view nameOf(Backend backend) { return base::nameIn(kBackends, backend); }
/// One of kBackends' names; nothing for any other text.
constexpr std::optional<Backend> parseBackend(std::string_view name) { return base::parseIn(kBackends, name); }
/// "auto, egl, egl-device or osmesa": for messages about a bad name.
inline const std::string kBackendNames = base::listIn(kBackends);
/// Set to 1, EGL's device platform takes Mesa's software rasterizer, which
/// EGL lists as a device (EGL_MESA_device_software), and no other device:
/// so the device platform's code runs, and is tested, with llvmpipe's
/// pixels on any machine, with a GPU or without. For every backend that
/// tries the device platform (auto, egl, egl-device). Otherwise versor
/// passes the software device over and leaves software to the surfaceless
/// platform.
inline constexpr const char* kSoftwareDeviceVariable = "VERSOR_EGL_SOFTWARE_DEVICE";
/// Which backends this build of versor has, e.g. "egl, osmesa".
std::string builtBackends();
/// The backend `option` names (`--backend`, the Python module's `backend=`),
/// else VERSOR_BACKEND, else auto. Fails (bad input) with a message naming
/// the accepted values for an unknown name.
base::Result<Backend> chooseBackend(const std::string& option);

/// One step of a render's start-up, on the steady clock: what `--timings`
/// lays out from the command's start to the first frame on disk.
struct TimedStep {
    std::string name;
    std::chrono::steady_clock::time_point begin, end;
};

struct GlContextInfo {
    std::string backend;   ///< "egl-device", "egl-surfaceless" or "osmesa"
    std::string device;    ///< the EGL device's DRM file, e.g. "/dev/dri/renderD128"; empty otherwise
    std::string renderer;  ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;   ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    int maxSamples = 1;    ///< GL_MAX_SAMPLES
    int maxRenderbufferSize = 0;
    /// How the context started, step by step (the library opened, the
    /// display with Mesa's driver and LLVM, the context made current).
    std::vector<TimedStep> startup;
    /// What a render stamp records of this GL.
    sequence::GlIdentity identity() const { return {backend, renderer, version}; }
    /// "egl-surfaceless (llvmpipe (LLVM 15.0.6, 256 bits))": what ran, for people.
    std::string summary() const;
};

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;
    const GlContextInfo& info() const { return info_; }
    /// This context's GL entry points; valid while the context lives.
    const GlFunctions& gl() const { return *gl_; }
    /// Makes this the calling thread's current context (creation already does).
    virtual void makeCurrent() = 0;
    /// Adds a step of starting this context that happened outside it
    /// (createOffscreenContext's search for a backend).
    void noteStartup(TimedStep step) { info_.startup.push_back(std::move(step)); }

protected:
    GlContext() = default;
    /// Fills info_ from the current context, whose entry points are `gl`
    /// (owned by the derived class). Throws SystemFailure if it answers nothing.
    void describe(const GlFunctions& gl, std::string backend, std::string device = {});
    GlContextInfo info_;
    const GlFunctions* gl_ = nullptr;
};

/// Creates and makes current a GL 4.5 core context on `backend`. Throws
/// SystemFailure naming each backend tried, why it failed (EGL's error code)
/// and what to install.
std::unique_ptr<GlContext> createOffscreenContext(Backend backend = Backend::Auto);

}  // namespace versor::render
