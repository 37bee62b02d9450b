find_package(CLI11 REQUIRED)
add_executable(versor
  main.cpp
  scene_input.cpp
  sample_command.cpp
  validate_command.cpp)
target_link_libraries(versor PRIVATE versor::scene versor::quat CLI11::CLI11 versor::compile_options)
target_compile_definitions(versor PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
