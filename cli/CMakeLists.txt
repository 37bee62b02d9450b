find_package(CLI11 REQUIRED)

# The demo scene is compiled in from scenes/demo.toml.
set(demo_source ${PROJECT_SOURCE_DIR}/scenes/demo.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${demo_source})
file(READ ${demo_source} VERSOR_DEMO_SCENE)
configure_file(demo_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp @ONLY)

add_executable(versor
  backend_option.cpp
  check_command.cpp
  diff_command.cpp
  export_command.cpp
  main.cpp
  output_file.cpp
  plot_command.cpp
  progress_printer.cpp
  render_command.cpp
  report_sheet.cpp
  sample_command.cpp
  sheet_command.cpp
  scene_input.cpp
  usable_cores.cpp
  validate_command.cpp
  verify_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp)
target_include_directories(versor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(versor PRIVATE versor::pictures versor::regression versor::render versor::io versor::sequence
  versor::image versor::scene versor::base versor::quat versor_image_plugin_loader CLI11::CLI11 versor::compile_options)
# The command links neither OpenImageIO nor a GL library, so `--version`,
# `validate`, `sample` and `export` start in milliseconds: image functions
# come from versor-imaging.so (plugins/oiio/), GL from libEGL or libOSMesa opened
# when a context is made (renderer/src/gl_library.hpp).
if(VERSOR_SANITIZE)
  target_sources(versor PRIVATE sanitizer_defaults.cpp)
endif()
add_dependencies(versor versor_imaging_plugin)
target_compile_definitions(versor PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
