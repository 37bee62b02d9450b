# versor::render — OpenGL frames on an offscreen context, written by OpenImageIO.
find_package(PkgConfig REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake package for it names
# OpenCV include paths and tool binaries that its -dev package does not bring.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(Threads REQUIRED)
# libOSMesa alone provides both the context and the gl* entry points; linking
# glvnd's libGL as well would route GL calls elsewhere and draw black frames.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(versor_render STATIC
  src/camera_rig.cpp
  src/frame_files.cpp
  src/frame_renderer.cpp
  src/osmesa_context.cpp
  src/render_job.cpp)
add_library(versor::render ALIAS versor_render)
target_include_directories(versor_render PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(versor_render
  PUBLIC versor::scene
  PRIVATE PkgConfig::OSMESA PkgConfig::OIIO Threads::Threads versor::compile_options)
