# versor::image — images in versor's words: the pixel type, reading and
# writing image files, the vector drawing a plot is made of, and the table of
# image functions (image_library.hpp) that an image library provides.
# PNG is read (libspng) and written (libdeflate) here, without that table
# (png_codec.hpp); every other format goes through it.
#
# A program that uses images links one library that fills the table:
# - versor::oiio (plugins/oiio/), the OpenImageIO functions linked in: the
#   tests, the benchmarks, projects using the installed libraries;
# - versor_image_plugin_loader (below), which opens versor-imaging.so with
#   dlopen when a command first needs an image: the versor command, so that
#   it loads OpenImageIO's 270 libraries only then.
# A program that links neither fails to link, naming imageLibrary().
find_package(Threads REQUIRED)
versor_add_library(image
  SOURCES
    src/image_file.cpp
    src/font.cpp
    src/image_writing.cpp
    src/png_codec.cpp
    src/png_structure.cpp
  PUBLIC versor::base
  PRIVATE PkgConfig::SPNG PkgConfig::DEFLATE)

# What the plugin's messages name, from the OpenImageIO found here (2.4.7 ->
# Debian's libopenimageio2.4), and where the command finds the plugin.
string(REGEX MATCH "^[0-9]+\\.[0-9]+" oiio_series "${OIIO_VERSION}")
set(VERSOR_IMAGE_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/versor CACHE INTERNAL "")
file(RELATIVE_PATH plugin_from_bindir /${CMAKE_INSTALL_BINDIR} /${VERSOR_IMAGE_PLUGIN_DIR}/versor-imaging.so)
# The command's side: imageLibrary() from the plugin, or, built without it
# (VERSOR_WITH_OIIO=OFF), a message saying so. Linked by the versor executable;
# the tests link the second kind too, to check that message.
function(versor_add_plugin_loader name with_plugin)
  add_library(${name} STATIC src/plugin_image_library.cpp)
  target_link_libraries(${name} PUBLIC versor::image Threads::Threads ${CMAKE_DL_LIBS} PRIVATE versor::compile_options)
  target_compile_definitions(${name} PRIVATE VERSOR_VERSION="${PROJECT_VERSION}"
    VERSOR_IMAGE_PLUGIN_FROM_BINDIR="${plugin_from_bindir}" VERSOR_OIIO_PACKAGE="libopenimageio${oiio_series}"
    VERSOR_IMAGE_PLUGIN_BUILT=${with_plugin})
endfunction()
if(NOT VERSOR_FUZZ)
  if(VERSOR_WITH_OIIO)
    versor_add_plugin_loader(versor_image_plugin_loader 1)
  else()
    versor_add_plugin_loader(versor_image_plugin_loader 0)
  endif()
  if(VERSOR_BUILD_TESTS)
    versor_add_plugin_loader(versor_image_without_plugin_loader 0)
  endif()
endif()
