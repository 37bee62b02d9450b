# versor::render — OpenGL frames on an offscreen context, written by OpenImageIO.
find_package(Threads REQUIRED)
# libOSMesa alone provides both the context and the gl* entry points; linking
# glvnd's libGL as well would route GL calls elsewhere and draw black frames.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(nlohmann_json REQUIRED)  # writing and reading manifests
# xxHash for render stamps and manifests (content_hash.hpp says why this hash).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)

versor_add_library(render
  SOURCES
    src/camera_rig.cpp
    src/content_hash.cpp
    src/frame_inspection.cpp
    src/frame_files.cpp
    src/frame_renderer.cpp
    src/image_file.cpp
    src/png_structure.cpp
    src/render_stamp.cpp
    src/manifest.cpp
    src/osmesa_context.cpp
    src/render_job.cpp
    src/safe_files.cpp
    src/stderr_capture.cpp
  PUBLIC versor::scene
  PRIVATE PkgConfig::OSMESA PkgConfig::OIIO PkgConfig::XXHASH nlohmann_json::nlohmann_json Threads::Threads)
