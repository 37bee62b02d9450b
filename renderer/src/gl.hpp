#pragma once
// OpenGL declarations for versor's drawing code: the core-profile prototypes,
// resolved at link time against the library that provides GL (libOSMesa now).
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace versor::render::gl {

/// Throws RenderError naming `what` if the GL has recorded an error.
void check(const char* what);

}  // namespace versor::render::gl
