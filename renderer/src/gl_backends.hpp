#pragma once
// The backends behind createOffscreenContext, each in its own file and each
// built only when its library was found (VERSOR_HAVE_EGL, VERSOR_HAVE_OSMESA).
#include <memory>
#include <string>

#include "versor/render/gl_context.hpp"

namespace versor::render::backends {

#if VERSOR_HAVE_EGL
/// A context on the first hardware EGL device that starts, or null with
/// `why` saying why there is none: no device, only software ones, or each
/// hardware one's failure (with EGL's error code). With
/// kSoftwareDeviceVariable set to 1, Mesa's software device instead, alone.
std::unique_ptr<GlContext> openEglDevice(std::string& why);
/// A context on EGL's surfaceless platform. Throws SystemFailure.
std::unique_ptr<GlContext> openEglSurfaceless();
#endif

#if VERSOR_HAVE_OSMESA
/// A context on OSMesa. Throws SystemFailure.
std::unique_ptr<GlContext> openOsmesa();
#endif

}  // namespace versor::render::backends
