# versor::render — OpenGL frames on an offscreen context: the GL backends,
# drawing, reading back, and the render job that writes a sequence through
# versor::sequence and versor::image.
find_package(Threads REQUIRED)

# GL backends. Each is built when its library is found, so a system with
# only one of them builds (Mesa 25.1 and later have no OSMesa). versor links
# neither: the backend's library is opened with dlopen when a context is made
# (src/gl_library.hpp), so commands that draw nothing never load it, and GL
# entry points come from the backend's GetProcAddress (src/gl.hpp). Only the
# headers are needed to build.
option(VERSOR_WITH_EGL "Build the EGL backend (device and surfaceless platforms) if libEGL is found" ON)
option(VERSOR_WITH_OSMESA "Build the OSMesa backend if libOSMesa is found" ON)
set(gl_backends "")
set(gl_backend_includes "")
if(VERSOR_WITH_EGL)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  if(EGL_FOUND)
    list(APPEND gl_backends egl)
    list(APPEND gl_backend_includes ${EGL_INCLUDE_DIRS})
  endif()
endif()
if(VERSOR_WITH_OSMESA)
  pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
  if(OSMESA_FOUND)
    list(APPEND gl_backends osmesa)
    list(APPEND gl_backend_includes ${OSMESA_INCLUDE_DIRS})
  endif()
endif()
if(NOT gl_backends)
  message(FATAL_ERROR "versor needs an OpenGL backend and found none: install libEGL (Debian: libegl-dev "
                      "libegl-mesa0) or libOSMesa (Debian: libosmesa6-dev), or turn VERSOR_WITH_EGL / "
                      "VERSOR_WITH_OSMESA back on")
endif()
find_path(VERSOR_GLCOREARB_DIR GL/glcorearb.h)
if(NOT VERSOR_GLCOREARB_DIR)
  message(FATAL_ERROR "versor needs <GL/glcorearb.h> (Debian: libgl-dev)")
endif()
list(JOIN gl_backends ", " gl_backends_text)
message(STATUS "versor GL backends: ${gl_backends_text}")
# For the tests, which run the render tests once on each backend.
set(VERSOR_GL_BACKENDS ${gl_backends} PARENT_SCOPE)

set(backend_sources "")
set(have_egl 0)
set(have_osmesa 0)
if("egl" IN_LIST gl_backends)
  list(APPEND backend_sources src/egl_context.cpp)
  set(have_egl 1)
endif()
if("osmesa" IN_LIST gl_backends)
  list(APPEND backend_sources src/osmesa_context.cpp)
  set(have_osmesa 1)
endif()

versor_add_library(render
  SOURCES
    src/camera_rig.cpp
    src/frame_file_sink.cpp
    src/frame_labels.cpp
    src/frame_pipeline.cpp
    src/frame_renderer.cpp
    src/gl_context.cpp
    src/gl_functions.cpp
    src/gl_library.cpp
    src/gl_objects.cpp
    src/texture_images.cpp
    src/readback_ring.cpp
    src/render_job.cpp
    src/render_manifest.cpp
    ${backend_sources}
  PUBLIC versor::sequence versor::image versor::scene versor::base
  PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_include_directories(versor_render PRIVATE ${VERSOR_GLCOREARB_DIR} ${gl_backend_includes})
target_compile_definitions(versor_render PRIVATE
  VERSOR_HAVE_EGL=${have_egl} VERSOR_HAVE_OSMESA=${have_osmesa})
