cmake_minimum_required(VERSION 3.25)
project(versor VERSION 0.1.0 DESCRIPTION "Headless renderer for rotation animations" LANGUAGES CXX)

# C++20: std::numbers, std::span, designated initialisers and concepts keep the
# quaternion core and the scene model short and explicit; g++ 12 supports it fully.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# As a subproject (add_subdirectory, FetchContent) versor leaves the build
# type, tests, benchmarks and install rules to the project that includes it.
set(VERSOR_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
if(VERSOR_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The command and its plugin in bin/ and lib/versor/ of versor's own build
# folder, as installed, so the command finds the plugin the same way in a
# build tree, a subproject's and an install (a directory-scoped setting: the
# parent's targets are not moved).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# OFF builds the command without its image plugin (plugins/oiio) and needs no
# OpenImageIO, whose Debian package brings GDAL, DCMTK, OpenVDB and ffmpeg's
# libraries: PNG frames, check, verify and resume work as before, and what
# needs the plugin (other formats, text in plots and sheets, GIF previews)
# fails naming it. make demo builds so; the tests, benchmarks and the install
# (whose package config finds OpenImageIO) need the plugin.
option(VERSOR_WITH_OIIO "Build the image plugin, OpenImageIO's formats and text drawing" ON)
set(versor_full_build OFF)
if(VERSOR_TOP_LEVEL AND VERSOR_WITH_OIIO)
  set(versor_full_build ON)
endif()
# A faster build from scratch (make demo, which builds once and without
# ccache): CLI11, which every file of the command includes, compiled once
# rather than once a file (cli/CMakeLists.txt; docs/performance.md, "Setting
# up"). Off by default: ccache does not cache a compile that uses a
# precompiled header unless its sloppiness allows it, so a developer's
# rebuilds would all miss.
option(VERSOR_PRECOMPILE_HEADERS "Precompile CLI11 for the command, for a build from scratch" OFF)
option(VERSOR_BUILD_TESTS "Build versor's tests" ${versor_full_build})
option(VERSOR_BUILD_BENCH "Build versor's benchmarks" ${versor_full_build})
option(VERSOR_INSTALL "Add versor's install and package rules" ${versor_full_build})
# The Python module (python/, docs/python.md) is part of every build with
# tests, whose pytest suite runs it; a sanitizer build leaves it out, since
# python3 itself is not built with the sanitizers its module would need.
if(VERSOR_BUILD_TESTS AND NOT VERSOR_SANITIZE)
  set(python_default ON)
else()
  set(python_default OFF)
endif()
option(VERSOR_BUILD_PYTHON "Build the Python module, import versor (needs pybind11 and Python 3's headers)" ${python_default})

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)  # the plugin folder is the same in the build tree as installed
include(VersorCompileOptions)
include(VersorLibrary)
if(NOT VERSOR_WITH_OIIO)
  foreach(needs_oiio VERSOR_BUILD_TESTS VERSOR_BUILD_BENCH VERSOR_INSTALL VERSOR_FUZZ)
    if(${needs_oiio})
      message(FATAL_ERROR "${needs_oiio}=ON needs the image plugin (OpenImageIO), and VERSOR_WITH_OIIO is OFF: "
        "configure with -D${needs_oiio}=OFF, or with -DVERSOR_WITH_OIIO=ON and libopenimageio-dev installed")
    endif()
  endforeach()
endif()

find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake package for it names
# OpenCV include paths and tool binaries that its -dev package does not bring.
find_package(PkgConfig REQUIRED)
if(VERSOR_WITH_OIIO)
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
endif()
# PNG, read and written by versor::image itself (image/png_codec.hpp).
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET GLOBAL spng)
pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET GLOBAL libdeflate)

# The libraries, each above the ones it needs (docs/architecture.md has the
# table, and tests/layering checks every #include against it).
add_subdirectory(quat)
add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(overlays)
add_subdirectory(io)
add_subdirectory(image)
if(VERSOR_WITH_OIIO)
  add_subdirectory(plugins/oiio)
endif()
add_subdirectory(sequence)
add_subdirectory(renderer)
add_subdirectory(regression)

# A fuzzing build (VERSOR_FUZZ, docs/fuzzing.md) builds the libraries and the
# fuzz targets only; the command line, the doctest suites and the benchmarks
# belong to the ordinary builds.
if(VERSOR_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

# Pictures for people (plots, contact sheets) serve the command line and the
# Python module (the contact sheet of a check's report).
add_subdirectory(pictures)
# One suite check for the command line and the Python module.
add_subdirectory(suite)
add_subdirectory(cli)
# Debian's python3, whose python3-numpy, python3-skimage and python3-pytest
# the tests use, before any other on PATH (a pyenv shim), in every build
# (the sanitizer build too, which has no module): -DPython3_EXECUTABLE= picks another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for and tested with")
endif()
if(VERSOR_BUILD_PYTHON)
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "VERSOR_BUILD_PYTHON needs Python 3's headers and pybind11 (Debian: python3-dev pybind11-dev; "
                        "scripts/install-deps tests), or configure with -DVERSOR_BUILD_PYTHON=OFF")
  endif()
  add_subdirectory(python)
endif()
if(VERSOR_INSTALL)
  include(VersorInstall)
  include(VersorPackage)
endif()
if(VERSOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERSOR_BUILD_BENCH)
  add_subdirectory(bench)
endif()
