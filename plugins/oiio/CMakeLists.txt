# versor::oiio — the image library table of versor::image, filled by
# OpenImageIO. A source file that includes an OpenImageIO header belongs here
# and nowhere else: the versor command does not link OpenImageIO, so anything
# outside this folder that calls it fails to link. It depends on versor::image
# and versor::base alone.
#
# The functions are built once and used twice:
# - versor::oiio, an object library, puts them into a program that asks
#   for it (image/CMakeLists.txt says which do);
# - versor-imaging.so, the plugin the versor command opens with dlopen, in
#   <build or prefix>/${CMAKE_INSTALL_LIBDIR}/versor/.
find_package(Threads REQUIRED)
set(oiio_functions
  src/gif_writing.cpp
  src/image_decoding.cpp
  src/image_encoding.cpp
  src/linked_functions.cpp
  src/raster_drawing.cpp
  src/stderr_capture.cpp
  src/text_drawing.cpp)

# An object library: a program that links versor::oiio gets these objects
# themselves, so imageLibrary() is defined wherever versor::image's archive
# falls on the link line (image calls it; nothing in image names oiio).
add_library(versor_oiio OBJECT src/linked_image_library.cpp ${oiio_functions})
add_library(versor::oiio ALIAS versor_oiio)
target_link_libraries(versor_oiio PUBLIC versor::image PkgConfig::OIIO Threads::Threads PRIVATE $<BUILD_INTERFACE:versor::compile_options>)
target_compile_features(versor_oiio PUBLIC cxx_std_20)
# Hidden, so the plugin exports its entry point and nothing else.
set_target_properties(versor_oiio PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME oiio
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

if(NOT VERSOR_FUZZ)
  add_library(versor_imaging_plugin MODULE src/plugin_entry.cpp $<TARGET_OBJECTS:versor_oiio>)
  # --exclude-libs: the static libraries inside (versor::base's helpers) stay
  # private to the plugin; -z defs: a missing symbol fails the build, not dlopen.
  target_link_libraries(versor_imaging_plugin PRIVATE versor::image PkgConfig::OIIO versor::compile_options)
  target_link_options(versor_imaging_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs)
  target_compile_definitions(versor_imaging_plugin PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
  set_target_properties(versor_imaging_plugin PROPERTIES PREFIX "" OUTPUT_NAME versor-imaging
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${VERSOR_IMAGE_PLUGIN_DIR})
endif()
