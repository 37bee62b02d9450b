#include "gl.hpp"

#include <string>

#include "versor/base/errors.hpp"

namespace versor::render {

GlFunctions loadGlFunctions(GlProcLoader load, const char* backend) {
    GlFunctions gl;
    std::string missing;
    // A conversion between function pointer types is the contract of every
    // GetProcAddress: the pointer is called only through its real type.
#define VERSOR_GL_LOAD(type, name)                                  \
    if (const GlProc proc = load("gl" #name))                      \
        gl.name = reinterpret_cast<type>(proc);                    \
    else                                                           \
        missing += std::string(missing.empty() ? "" : ", ") + "gl" #name;
    VERSOR_GL_FUNCTIONS(VERSOR_GL_LOAD)
#undef VERSOR_GL_LOAD
    if (!missing.empty())
        throw base::SystemFailure(std::string(backend) + " gives no address for " + missing +
                          ", which versor needs (an OpenGL 4.5 core implementation has all of them)");
    return gl;
}

namespace {
const char* resetName(GLenum status) {
    switch (status) {
        case GL_GUILTY_CONTEXT_RESET: return "GL_GUILTY_CONTEXT_RESET";
        case GL_INNOCENT_CONTEXT_RESET: return "GL_INNOCENT_CONTEXT_RESET";
        case GL_UNKNOWN_CONTEXT_RESET: return "GL_UNKNOWN_CONTEXT_RESET";
        default: return nullptr;
    }
}
}  // namespace

// A context whose GPU was reset or went away answers GL_CONTEXT_LOST to
// every call, and, when it was made with reset notification (EGL does that
// where the driver offers it, egl_context.cpp), glGetGraphicsResetStatus says
// so: either way the render stops here, and the caller names the frame.
void GlFunctions::check(const char* what) const {
    const GLenum reset = GetGraphicsResetStatus();
    if (const char* name = resetName(reset))
        throw base::SystemFailure(std::string("the GL context was lost in ") + what + " (glGetGraphicsResetStatus: " + name +
                          "): the GPU was reset or removed");
    const GLenum error = GetError();
    if (error == GL_CONTEXT_LOST)
        throw base::SystemFailure(std::string("the GL context was lost in ") + what + " (GL_CONTEXT_LOST): the GPU was reset or removed");
    if (error != GL_NO_ERROR) throw base::SystemFailure(std::string("OpenGL error ") + std::to_string(error) + " in " + what);
}

}  // namespace versor::render
