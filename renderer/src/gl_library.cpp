#include "gl_library.hpp"

#include <dlfcn.h>

#include "versor/base/errors.hpp"

namespace versor::render::detail {

void* openGlLibrary(const char* file, const char* package) {
    // RTLD_GLOBAL: Mesa's drivers, loaded by these libraries in turn, look
    // up the loader's symbols globally (glvnd's libGLdispatch, for one).
    void* library = dlopen(file, RTLD_NOW | RTLD_GLOBAL);
    if (!library) {
        const char* why = dlerror();
        throw base::SystemFailure(std::string("cannot load ") + file + ": " + (why ? why : "dlopen failed") +
                          "; install the Debian package " + package);
    }
    return library;
}

void* glLibrarySymbol(void* library, const char* file, const char* name) {
    dlerror();
    void* symbol = dlsym(library, name);
    if (!symbol)
        throw base::SystemFailure(std::string(file) + " has no " + name + "; it is not the library versor was built for");
    return symbol;
}

}  // namespace versor::render::detail
