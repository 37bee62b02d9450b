#include "gl.hpp"

#include <string>

#include "versor/render/render_error.hpp"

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
        throw RenderError(std::string(backend) + " gives no address for " + missing +
                          ", which versor needs (an OpenGL 4.5 core implementation has all of them)");
    return gl;
}

void GlFunctions::check(const char* what) const {
    const GLenum error = GetError();
    if (error != GL_NO_ERROR) throw RenderError(std::string("OpenGL error ") + std::to_string(error) + " in " + what);
}

}  // namespace versor::render
