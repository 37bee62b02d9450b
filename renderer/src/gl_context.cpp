// Choosing a backend, and what every context says about itself.
#include "versor/render/gl_context.hpp"

#include <chrono>
#include <cstdlib>

#include "gl.hpp"
#include "gl_backends.hpp"
#include "versor/base/errors.hpp"
#include "versor/base/file_access.hpp"

namespace versor::render {

base::Result<Backend> chooseBackend(const std::string& option) {
    const char* environment = std::getenv("VERSOR_BACKEND");
    const bool fromOption = !option.empty();
    const std::string name = fromOption ? option : environment && *environment ? environment : std::string(nameOf(Backend::Auto));
    if (const auto backend = parseBackend(name)) return *backend;
    return base::Error::badInput(std::string(fromOption ? "--backend" : "VERSOR_BACKEND") + ": unknown backend \"" +
                                 base::printable(name, 40) + "\"; expected " + kBackendNames);
}

std::string builtBackends() {
    std::string names;
#if VERSOR_HAVE_EGL
    names += nameOf(Backend::Egl);
#endif
#if VERSOR_HAVE_OSMESA
    names += std::string(names.empty() ? "" : ", ").append(nameOf(Backend::Osmesa));
#endif
    return names;
}

std::string GlContextInfo::summary() const {
    return backend + (device.empty() ? "" : " " + device) + " (" + renderer + ")";
}

void GlContext::describe(const GlFunctions& gl, std::string backend, std::string device) {
    gl_ = &gl;
    const auto text = [&](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(gl.GetString(name));
        return std::string(s ? s : "");
    };
    info_.backend = std::move(backend);
    info_.device = std::move(device);
    info_.renderer = text(GL_RENDERER);
    info_.version = text(GL_VERSION);
    gl.GetIntegerv(GL_MAX_SAMPLES, &info_.maxSamples);
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &info_.maxRenderbufferSize);
    if (info_.renderer.empty())
        throw base::SystemFailure("the " + info_.backend + " context is current but answers no GL_RENDERER");
}

namespace {
[[maybe_unused]] std::string notBuilt(const char* backend, const char* library) {
    return std::string("this versor was built without the ") + backend + " backend (" + library +
           " was not found when it was configured; it has: " + builtBackends() + ")";
}
}  // namespace

// Auto prefers a GPU, then Mesa's EGL, then OSMesa: EGL is the path Mesa
// keeps (OSMesa is gone from 25.1), and on llvmpipe both draw the same
// pixels (tests/cli/backends_agree_test.cpp). A software EGL device (Mesa
// lists llvmpipe as one, with EGL_MESA_device_software) is not taken for a
// GPU: the surfaceless platform reaches the same driver more directly (unless
// kSoftwareDeviceVariable asks for that device alone, for the tests).
std::unique_ptr<GlContext> createOffscreenContext(Backend backend) {
    if (backend == Backend::EglDevice) {
#if VERSOR_HAVE_EGL
        std::string noDevice;
        if (auto device = backends::openEglDevice(noDevice)) return device;
        const char* variable = std::getenv(kSoftwareDeviceVariable);
        if (variable && std::string_view(variable) == "1") throw base::SystemFailure("EGL device: " + noDevice);
        throw base::SystemFailure("EGL device: " + noDevice + "; --backend egl-device needs a GPU with its EGL driver (" +
                          "--backend egl or auto fall back to software)");
#else
        throw base::SystemFailure(notBuilt("EGL", "libEGL (Debian: libegl-dev)"));
#endif
    }
    std::string tried;  // each backend tried, and why it did not start
    [[maybe_unused]] const auto note = [&](const std::string& why) { tried += (tried.empty() ? "" : "; ") + why; };
    if (backend == Backend::Auto || backend == Backend::Egl) {
#if VERSOR_HAVE_EGL
        std::string noDevice;
        // The search for a device opens libEGL first: on a machine with no
        // GPU it is most of this step.
        const auto searchBegin = std::chrono::steady_clock::now();
        try {
            if (auto device = backends::openEglDevice(noDevice)) return device;
            note("EGL device: " + noDevice);
        } catch (const base::SystemFailure& e) {
            note(e.what());
        }
        const auto searchEnd = std::chrono::steady_clock::now();
        try {
            auto context = backends::openEglSurfaceless();
            context->noteStartup({"libEGL opened, EGL devices searched", searchBegin, searchEnd});
            return context;
        } catch (const base::SystemFailure& e) {
            if (backend == Backend::Egl) throw base::SystemFailure(tried + "; " + e.what());
            note(e.what());
        }
#else
        if (backend == Backend::Egl) throw base::SystemFailure(notBuilt("EGL", "libEGL (Debian: libegl-dev)"));
#endif
    }
#if VERSOR_HAVE_OSMESA
    try {
        return backends::openOsmesa();
    } catch (const base::SystemFailure& e) {
        if (tried.empty()) throw;
        throw base::SystemFailure(tried + "; " + e.what());
    }
#else
    if (backend == Backend::Osmesa) throw base::SystemFailure(notBuilt("OSMesa", "libOSMesa (Debian: libosmesa6-dev)"));
    throw base::SystemFailure(tried);
#endif
}

}  // namespace versor::render
