#pragma once
// The GL backend's own library, opened with dlopen when the first context is
// made rather than linked: commands that draw nothing never load it (libEGL
// brings Mesa's driver and LLVM, libOSMesa has LLVM inside), and a machine
// without one of them still runs the other. Only the few calls that make a
// context are looked up here; GL itself comes from the backend's
// GetProcAddress (gl.hpp).
#include <string>

namespace versor::render::detail {

/// The library, opened once for the process and never closed. Throws
/// SystemFailure naming `file` (libEGL.so.1), the loader's reason and the
/// Debian `package` to install.
void* openGlLibrary(const char* file, const char* package);

/// `name` in `library`; throws SystemFailure naming both when it is not there.
void* glLibrarySymbol(void* library, const char* file, const char* name);

/// A function of `library`, typed like the header's declaration of it:
/// `librarySymbol<decltype(&eglInitialize)>(...)`.
template <typename Function>
Function librarySymbol(void* library, const char* file, const char* name) {
    return reinterpret_cast<Function>(glLibrarySymbol(library, file, name));
}

}  // namespace versor::render::detail
