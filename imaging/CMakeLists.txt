# versor::imaging — everything versor asks of OpenImageIO, behind one table of
# functions (include/versor/imaging/image_library.hpp says why). A source file
# that includes an OpenImageIO header belongs here and nowhere else: the
# versor command does not link OpenImageIO, so anything outside this folder
# that calls it fails to link.
#
# The functions are built once and used twice:
# - versor::imaging, a static library, links them into any program that
#   links versor::render (the tests, projects using the installed libraries);
# - versor-imaging.so, the plugin the versor command opens with dlopen, in
#   <build or prefix>/${CMAKE_INSTALL_LIBDIR}/versor/.
find_package(Threads REQUIRED)
set(image_functions
  src/gif_writing.cpp
  src/image_decoding.cpp
  src/image_encoding.cpp
  src/linked_functions.cpp
  src/png_structure.cpp
  src/raster_drawing.cpp
  src/stderr_capture.cpp
  src/text_drawing.cpp)
set(imaging_includes
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/renderer/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/pictures/include>)

add_library(versor_image_functions OBJECT ${image_functions})
target_include_directories(versor_image_functions PUBLIC ${imaging_includes})
target_link_libraries(versor_image_functions PUBLIC versor::scene PkgConfig::OIIO PRIVATE versor::compile_options)
# Hidden, so the plugin exports its entry point and nothing else.
set_target_properties(versor_image_functions PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

versor_add_library(imaging
  SOURCES src/linked_image_library.cpp $<TARGET_OBJECTS:versor_image_functions>
  PUBLIC versor::scene
  PRIVATE PkgConfig::OIIO Threads::Threads)
target_include_directories(versor_imaging PUBLIC ${imaging_includes})
# OpenImageIO is a link dependency of the static library's users.
target_link_libraries(versor_imaging PUBLIC $<LINK_ONLY:PkgConfig::OIIO>)

# What the plugin's messages name, from the OpenImageIO found here (2.4.7 ->
# Debian's libopenimageio2.4), and where the command finds the plugin.
string(REGEX MATCH "^[0-9]+\\.[0-9]+" oiio_series "${OIIO_VERSION}")
set(VERSOR_IMAGE_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/versor CACHE INTERNAL "")
file(RELATIVE_PATH plugin_from_bindir /${CMAKE_INSTALL_BINDIR} /${VERSOR_IMAGE_PLUGIN_DIR}/versor-imaging.so)

if(NOT VERSOR_FUZZ)
  add_library(versor_imaging_plugin MODULE src/plugin_entry.cpp $<TARGET_OBJECTS:versor_image_functions>)
  target_include_directories(versor_imaging_plugin PRIVATE ${imaging_includes})
  # --exclude-libs: the static libraries inside (versor::scene's helpers) stay
  # private to the plugin; -z defs: a missing symbol fails the build, not dlopen.
  target_link_libraries(versor_imaging_plugin PRIVATE versor::scene PkgConfig::OIIO versor::compile_options)
  target_link_options(versor_imaging_plugin PRIVATE -Wl,--exclude-libs,ALL -Wl,-z,defs)
  target_compile_definitions(versor_imaging_plugin PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
  set_target_properties(versor_imaging_plugin PROPERTIES PREFIX "" OUTPUT_NAME versor-imaging
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${VERSOR_IMAGE_PLUGIN_DIR})

  # The command's side: imageLibrary() from the plugin. Linked by the versor
  # executable only, which sets VERSOR_IMAGE_PLUGIN so versor::render leaves
  # versor::imaging out of its link (renderer/CMakeLists.txt).
  add_library(versor_imaging_loader STATIC src/plugin_image_library.cpp)
  target_include_directories(versor_imaging_loader PUBLIC ${imaging_includes})
  target_link_libraries(versor_imaging_loader PUBLIC versor::scene Threads::Threads ${CMAKE_DL_LIBS} PRIVATE versor::compile_options)
  target_compile_definitions(versor_imaging_loader PRIVATE VERSOR_VERSION="${PROJECT_VERSION}"
    VERSOR_IMAGE_PLUGIN_FROM_BINDIR="${plugin_from_bindir}" VERSOR_OIIO_PACKAGE="libopenimageio${oiio_series}")
endif()
