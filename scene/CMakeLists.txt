# versor::scene — scene files (TOML), meshes, and the evaluation of animation.
find_package(tomlplusplus REQUIRED)
find_package(assimp REQUIRED)

add_library(versor_scene STATIC
  src/animation.cpp
  src/builtin_meshes.cpp
  src/diagnostics.cpp
  src/easing.cpp
  src/frames.cpp
  src/loader.cpp
  src/mesh_file.cpp
  src/rotation_forms.cpp
  src/toml_reader.cpp)
add_library(versor::scene ALIAS versor_scene)
target_include_directories(versor_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(versor_scene
  PUBLIC versor::quat glm::glm
  PRIVATE tomlplusplus::tomlplusplus assimp::assimp versor::compile_options)
