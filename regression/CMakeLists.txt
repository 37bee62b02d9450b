# versor::regression — image comparison, goldens, and check reports.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

add_library(versor_regression STATIC
  src/golden_check.cpp
  src/image_compare.cpp
  src/report.cpp)
add_library(versor::regression ALIAS versor_regression)
target_include_directories(versor_regression PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(versor_regression
  PUBLIC versor::render versor::scene
  PRIVATE PkgConfig::OIIO versor::compile_options)
