# versor::render — OpenGL frames on an offscreen context, written by OpenImageIO.
find_package(Threads REQUIRED)
# libOSMesa alone provides both the context and the gl* entry points; linking
# glvnd's libGL as well would route GL calls elsewhere and draw black frames.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

versor_add_library(render
  SOURCES
    src/camera_rig.cpp
    src/frame_files.cpp
    src/frame_renderer.cpp
    src/image_file.cpp
    src/png_structure.cpp
    src/osmesa_context.cpp
    src/render_job.cpp
    src/safe_files.cpp
    src/stderr_capture.cpp
  PUBLIC versor::scene
  PRIVATE PkgConfig::OSMESA PkgConfig::OIIO Threads::Threads)
