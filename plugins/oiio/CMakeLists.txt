# versor::oiio — the image library table of versor::image, filled by
# OpenImageIO. A source file that includes an OpenImageIO header belongs here
# and nowhere else: the versor command does not link OpenImageIO, so anything
# outside this folder that calls it fails to link. It depends on versor::image
# and versor::base alone.
#
# The functions are built once and used twice:
# - versor::oiio, a static library, links them into any program that links
#   versor::image (image/CMakeLists.txt says when);
# - versor-imaging.so, the plugin the versor command opens with dlopen, in
#   <build or prefix>/${CMAKE_INSTALL_LIBDIR}/versor/.
find_package(Threads REQUIRED)
set(oiio_functions
  src/gif_writing.cpp
  src/image_decoding.cpp
  src/image_encoding.cpp
  src/linked_functions.cpp
  src/png_structure.cpp
  src/raster_drawing.cpp
  src/stderr_capture.cpp
  src/text_drawing.cpp)

add_library(versor_oiio_functions OBJECT ${oiio_functions})
target_link_libraries(versor_oiio_functions PUBLIC versor::image PkgConfig::OIIO PRIVATE versor::compile_options)
# Hidden, so the plugin exports its entry point and nothing else.
set_target_properties(versor_oiio_functions PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# These are the image library: versor::image must not pull them in again
# (image/CMakeLists.txt), here or in the plugin.
set_target_properties(versor_oiio_functions PROPERTIES VERSOR_IMAGE_PLUGIN ON)

versor_add_library(oiio
  SOURCES src/linked_image_library.cpp $<TARGET_OBJECTS:versor_oiio_functions>
  PUBLIC versor::image
  PRIVATE PkgConfig::OIIO Threads::Threads)
# OpenImageIO is a link dependency of the static library's users.
target_link_libraries(versor_oiio PUBLIC $<LINK_ONLY:PkgConfig::OIIO>)
set_target_properties(versor_oiio PROPERTIES VERSOR_IMAGE_PLUGIN ON)

if(NOT VERSOR_FUZZ)
  add_library(versor_imaging_plugin MODULE src/plugin_entry.cpp $<TARGET_OBJECTS:versor_oiio_functions>)
  # --exclude-libs: the static libraries inside (versor::base's helpers) stay
  # private to the plugin; -z defs: a missing symbol fails the build, not dlopen.
  target_link_libraries(versor_imaging_plugin PRIVATE versor::image PkgConfig::OIIO versor::compile_options)
  # The plugin is the image library: versor::image must not pull in the
  # linked copy of the same functions.
  set_target_properties(versor_imaging_plugin PROPERTIES VERSOR_IMAGE_PLUGIN ON)
  target_link_options(versor_imaging_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs)
  target_compile_definitions(versor_imaging_plugin PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
  set_target_properties(versor_imaging_plugin PROPERTIES PREFIX "" OUTPUT_NAME versor-imaging
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${VERSOR_IMAGE_PLUGIN_DIR})
endif()
