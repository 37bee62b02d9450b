# versor::scene — scene files (TOML), meshes, and the evaluation of animation.
find_package(tomlplusplus REQUIRED)
find_package(assimp REQUIRED)
find_package(simdjson REQUIRED)

versor_add_library(scene
  SOURCES
    src/animation.cpp
    src/builtin_meshes.cpp
    src/diagnostics.cpp
    src/easing.cpp
    src/file_access.cpp
    src/frames.cpp
    src/key_file.cpp
    src/loader.cpp
    src/mesh_file.cpp
    src/rotation_forms.cpp
    src/toml_nesting.cpp
    src/toml_reader.cpp
  PUBLIC versor::quat glm::glm
  PRIVATE tomlplusplus::tomlplusplus assimp::assimp simdjson::simdjson)
