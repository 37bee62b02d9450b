find_package(CLI11 REQUIRED)

# The demo scene is compiled in from scenes/demo.toml.
set(demo_source ${PROJECT_SOURCE_DIR}/scenes/demo.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${demo_source})
file(READ ${demo_source} VERSOR_DEMO_SCENE)
configure_file(demo_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp @ONLY)

# The command's objects, linked twice when the tests are built: into versor,
# and into versor_without_image_plugin, the command as VERSOR_WITH_OIIO=OFF
# builds it (the loader that says it has no plugin), which the tests run.
add_library(versor_command OBJECT
  accept_command.cpp
  backend_option.cpp
  check_command.cpp
  diff_command.cpp
  export_command.cpp
  main.cpp
  output_file.cpp
  plot_command.cpp
  progress_printer.cpp
  render_command.cpp
  report_command.cpp
  sample_command.cpp
  sheet_command.cpp
  scene_input.cpp
  usable_cores.cpp
  validate_command.cpp
  verify_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/demo_scene.cpp)
target_include_directories(versor_command PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(command_libraries versor::suite versor::pictures versor::regression versor::render versor::io versor::sequence
  versor::image versor::scene versor::base versor::quat CLI11::CLI11)
target_link_libraries(versor_command PRIVATE ${command_libraries} versor::compile_options)
target_compile_definitions(versor_command PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
if(VERSOR_PRECOMPILE_HEADERS)
  # Every command's file includes CLI11 (commands.hpp), a single header that
  # is most of their compile time (13 of backend_option.cpp's 13 s).
  target_precompile_headers(versor_command PRIVATE <CLI/CLI.hpp>)
endif()
add_executable(versor $<TARGET_OBJECTS:versor_command>)
target_link_libraries(versor PRIVATE ${command_libraries} versor_image_plugin_loader versor::compile_options)
if(VERSOR_BUILD_TESTS)
  add_executable(versor_without_image_plugin $<TARGET_OBJECTS:versor_command>)
  target_link_libraries(versor_without_image_plugin PRIVATE ${command_libraries} versor_image_without_plugin_loader
    versor::compile_options)
endif()
# The command links neither OpenImageIO nor a GL library, so `--version`,
# `validate`, `sample` and `export` start in milliseconds: image functions
# come from versor-imaging.so (plugins/oiio/), GL from libEGL or libOSMesa opened
# when a context is made (renderer/src/gl_library.hpp).
if(VERSOR_SANITIZE)
  target_sources(versor_command PRIVATE sanitizer_defaults.cpp)
endif()
if(VERSOR_WITH_OIIO)
  add_dependencies(versor versor_imaging_plugin)
endif()
