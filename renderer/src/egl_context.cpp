// The EGL backend: a GL 4.5 core context with no surface, on a GPU through
// EGL's device platform or on Mesa's surfaceless platform (llvmpipe when
// there is no GPU). versor draws into its own framebuffer objects, so the
// context never needs a surface (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "gl.hpp"
#include "gl_backends.hpp"
#include "gl_library.hpp"
#include "versor/base/errors.hpp"

namespace versor::render::backends {

namespace {
constexpr const char* kInstall =
    "install Mesa's EGL driver (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri; a GPU vendor's EGL works too)"
#if VERSOR_HAVE_OSMESA
    ", or choose --backend osmesa"
#endif
    ;

constexpr const char* kLibrary = "libEGL.so.1";

// The EGL calls versor makes, from libEGL opened on first use (gl_library.hpp).
struct EglApi {
    decltype(&eglQueryString) QueryString = nullptr;
    decltype(&eglGetError) GetError = nullptr;
    decltype(&eglInitialize) Initialize = nullptr;
    decltype(&eglBindAPI) BindAPI = nullptr;
    decltype(&eglChooseConfig) ChooseConfig = nullptr;
    decltype(&eglCreateContext) CreateContext = nullptr;
    decltype(&eglMakeCurrent) MakeCurrent = nullptr;
    decltype(&eglGetCurrentContext) GetCurrentContext = nullptr;
    decltype(&eglDestroyContext) DestroyContext = nullptr;
    decltype(&eglReleaseThread) ReleaseThread = nullptr;
    decltype(&eglGetProcAddress) GetProcAddress = nullptr;
    decltype(&eglGetPlatformDisplay) GetPlatformDisplay = nullptr;
};

const EglApi& egl() {
    static const EglApi loaded = [] {
        void* library = detail::openGlLibrary(kLibrary, "libegl1 (with libegl-mesa0 and libgl1-mesa-dri for llvmpipe)");
        EglApi api;
        api.QueryString = detail::librarySymbol<decltype(&eglQueryString)>(library, kLibrary, "eglQueryString");
        api.GetError = detail::librarySymbol<decltype(&eglGetError)>(library, kLibrary, "eglGetError");
        api.Initialize = detail::librarySymbol<decltype(&eglInitialize)>(library, kLibrary, "eglInitialize");
        api.BindAPI = detail::librarySymbol<decltype(&eglBindAPI)>(library, kLibrary, "eglBindAPI");
        api.ChooseConfig = detail::librarySymbol<decltype(&eglChooseConfig)>(library, kLibrary, "eglChooseConfig");
        api.CreateContext = detail::librarySymbol<decltype(&eglCreateContext)>(library, kLibrary, "eglCreateContext");
        api.MakeCurrent = detail::librarySymbol<decltype(&eglMakeCurrent)>(library, kLibrary, "eglMakeCurrent");
        api.GetCurrentContext = detail::librarySymbol<decltype(&eglGetCurrentContext)>(library, kLibrary, "eglGetCurrentContext");
        api.DestroyContext = detail::librarySymbol<decltype(&eglDestroyContext)>(library, kLibrary, "eglDestroyContext");
        api.ReleaseThread = detail::librarySymbol<decltype(&eglReleaseThread)>(library, kLibrary, "eglReleaseThread");
        api.GetProcAddress = detail::librarySymbol<decltype(&eglGetProcAddress)>(library, kLibrary, "eglGetProcAddress");
        api.GetPlatformDisplay = detail::librarySymbol<decltype(&eglGetPlatformDisplay)>(library, kLibrary, "eglGetPlatformDisplay");
        return api;
    }();
    return loaded;
}

std::string errorName(EGLint error) {
    switch (error) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
        case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
        case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
        default: return "EGL error " + std::to_string(error);
    }
}

/// Whether the space-separated `list` (null: empty) names `extension`.
bool hasExtension(const char* list, std::string_view extension) {
    if (!list) return false;
    for (std::string_view rest(list); !rest.empty();) {
        const auto space = rest.find(' ');
        if (rest.substr(0, space) == extension) return true;
        if (space == std::string_view::npos) break;
        rest.remove_prefix(space + 1);
    }
    return false;
}

const char* clientExtensions() {
    const char* list = egl().QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    egl().GetError();  // EGL_BAD_DISPLAY before EGL 1.5 client extensions: nothing to report
    return list;
}

// "<what> failed with EGL_BAD_...", with the reason libEGL found no driver
// at all when that is why.
std::string failure(const std::string& platform, const char* call) {
    std::string message = platform + ": " + call + " failed with " + errorName(egl().GetError());
    if (!hasExtension(clientExtensions(), "EGL_EXT_platform_base"))
        message += " (libEGL found no EGL driver: glvnd lists them in /usr/share/glvnd/egl_vendor.d)";
    return message + "; " + kInstall;
}

// A display stays initialized for the rest of the process: eglInitialize
// of an initialized display does nothing, so every context may call it,
// while eglTerminate would end the display for any other context on it and
// unload Mesa's driver, whose allocations would then leak (LeakSanitizer
// reports them) and whose next load costs the driver's start-up again.
void initializeDisplay(EGLDisplay display, const std::string& platform) {
    EGLint major = 0, minor = 0;
    if (!egl().Initialize(display, &major, &minor)) throw base::SystemFailure(failure(platform, "eglInitialize"));
}

class EglContext final : public GlContext {
public:
    /// `platform` names the display in messages ("EGL surfaceless").
    EglContext(EGLDisplay display, const std::string& platform, std::string backend, std::string device)
        : display_(display) {
        // Mesa loads its driver (llvmpipe with LLVM) in eglInitialize of a
        // display's first context, and makes the context's own state in
        // eglCreateContext: the two steps --timings shows apart.
        auto t0 = std::chrono::steady_clock::now();
        const auto step = [&](const char* name) {
            const auto now = std::chrono::steady_clock::now();
            info_.startup.push_back({name, t0, now});
            t0 = now;
        };
        initializeDisplay(display_, platform);
        step("EGL display initialized (Mesa's driver and LLVM loaded)");
        try {
            create(platform);
            makeCurrent();
            step("EGL context created and made current");
            functions_ = loadGlFunctions(egl().GetProcAddress, "eglGetProcAddress");
            describe(functions_, std::move(backend), std::move(device));
            step("GL entry points loaded, GL_RENDERER asked");
        } catch (...) {
            release();
            throw;
        }
    }
    ~EglContext() override { release(); }

    void makeCurrent() override {
        if (!egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw base::SystemFailure("EGL could not make its context current: eglMakeCurrent failed with " +
                              errorName(egl().GetError()));
    }

private:
    void create(const std::string& platform) {
        const char* extensions = egl().QueryString(display_, EGL_EXTENSIONS);
        if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
            throw base::SystemFailure(platform + ": the display lacks EGL_KHR_surfaceless_context, which versor's "
                              "framebuffer-only drawing needs; " + kInstall);
        if (!egl().BindAPI(EGL_OPENGL_API)) throw base::SystemFailure(failure(platform, "egl().BindAPI(EGL_OPENGL_API)"));
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLint count = 0;
            if (!egl().ChooseConfig(display_, wanted, &config, 1, &count)) throw base::SystemFailure(failure(platform, "eglChooseConfig"));
            if (count == 0)
                throw base::SystemFailure(platform + ": no EGL config renders desktop OpenGL (eglChooseConfig found none); " + kInstall);
        }
        // With reset notification where the driver offers it, so a GPU that
        // is reset or removed mid-render is reported by
        // glGetGraphicsResetStatus (GlFunctions::check); without, where not.
        const EGLint robust[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY, EGL_LOSE_CONTEXT_ON_RESET, EGL_NONE};
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = egl().CreateContext(display_, config, EGL_NO_CONTEXT, robust);
        if (context_ == EGL_NO_CONTEXT) {
            egl().GetError();  // EGL_BAD_ATTRIBUTE or EGL_BAD_MATCH: no reset notification here
            context_ = egl().CreateContext(display_, config, EGL_NO_CONTEXT, attributes);
        }
        if (context_ == EGL_NO_CONTEXT)
            throw base::SystemFailure(failure(platform, "eglCreateContext (OpenGL 4.5 core profile)"));
    }

    void release() {
        if (context_ != EGL_NO_CONTEXT) {
            if (egl().GetCurrentContext() == context_) egl().MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            egl().DestroyContext(display_, context_);
            context_ = EGL_NO_CONTEXT;
        }
        // The thread's EGL state goes with its last context.
        if (egl().GetCurrentContext() == EGL_NO_CONTEXT) egl().ReleaseThread();
    }

    EGLDisplay display_;
    EGLContext context_ = EGL_NO_CONTEXT;
    GlFunctions functions_;
};

bool isSoftwareRenderer(const std::string& renderer) {
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "lavapipe"})
        if (renderer.find(name) != std::string::npos) return true;
    return false;
}
}  // namespace

// A device is taken for a GPU unless Mesa marks it as its software device
// (EGL_MESA_device_software: llvmpipe, listed even on machines with no GPU)
// or its context turns out to be a software renderer; software is left to
// the surfaceless platform, which reaches the same llvmpipe. With
// VERSOR_EGL_SOFTWARE_DEVICE=1 it is the other way round: the software
// device is the only one taken (gl_context.hpp, kSoftwareDeviceVariable).
std::unique_ptr<GlContext> openEglDevice(std::string& why) {
    const char* client = clientExtensions();
    if (!hasExtension(client, "EGL_EXT_device_enumeration") || !hasExtension(client, "EGL_EXT_platform_device")) {
        why = "libEGL cannot list devices (no EGL_EXT_device_enumeration and EGL_EXT_platform_device)";
        return nullptr;
    }
    const auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(egl().GetProcAddress("eglQueryDevicesEXT"));
    const auto queryString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(egl().GetProcAddress("eglQueryDeviceStringEXT"));
    if (!queryDevices || !queryString) {
        why = "libEGL gives no eglQueryDevicesEXT or eglQueryDeviceStringEXT";
        return nullptr;
    }
    EGLint count = 0;
    if (!queryDevices(0, nullptr, &count)) {
        why = "eglQueryDevicesEXT failed with " + errorName(egl().GetError());
        return nullptr;
    }
    std::vector<EGLDeviceEXT> devices(std::size_t(std::max(count, 0)));
    if (count > 0 && !queryDevices(count, devices.data(), &count)) {
        why = "eglQueryDevicesEXT failed with " + errorName(egl().GetError());
        return nullptr;
    }
    devices.resize(std::size_t(std::max(count, 0)));
    const char* variable = std::getenv(kSoftwareDeviceVariable);
    const bool softwareOnly = variable && std::string_view(variable) == "1";
    std::string skipped;
    const auto skip = [&](const std::string& reason) { skipped += (skipped.empty() ? "" : ", ") + reason; };
    for (std::size_t i = 0; i < devices.size(); ++i) {
        const std::string index = "device " + std::to_string(i);
        const char* extensions = queryString(devices[i], EGL_EXTENSIONS);
        const bool software = hasExtension(extensions, "EGL_MESA_device_software");
        if (software != softwareOnly) {
            skip(index + (software ? " is Mesa's software renderer"
                                   : " is not Mesa's software renderer, the only device " + std::string(kSoftwareDeviceVariable) +
                                         "=1 takes"));
            continue;
        }
        const char* file = hasExtension(extensions, "EGL_EXT_device_drm") ? queryString(devices[i], EGL_DRM_DEVICE_FILE_EXT) : nullptr;
        const std::string drm = file ? file : "";
        const std::string platform = "EGL device " + (drm.empty() ? std::to_string(i) : drm);
        const EGLDisplay display = egl().GetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display == EGL_NO_DISPLAY) {
            skip(failure(platform, "eglGetPlatformDisplay"));
            continue;
        }
        try {
            auto context = std::make_unique<EglContext>(display, platform, "egl-device", drm);
            if (software || !isSoftwareRenderer(context->info().renderer)) return context;
            skip(index + " renders in software (" + context->info().renderer + ")");
        } catch (const base::SystemFailure& e) {
            skip(e.what());
        }
    }
    if (devices.empty()) why = "EGL lists no device";
    else why = std::string(softwareOnly ? "Mesa's software device did not start" : "no hardware device") + " (" + skipped + ")";
    return nullptr;
}

std::unique_ptr<GlContext> openEglSurfaceless() {
    const std::string platform = "EGL surfaceless";
    // Asked for even when the client extensions do not list it, so that a
    // missing platform is reported with EGL's own error code.
    const EGLDisplay display = egl().GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) throw base::SystemFailure(failure(platform, "egl().GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)"));
    return std::make_unique<EglContext>(display, platform, "egl-surfaceless", "");
}

}  // namespace versor::render::backends
