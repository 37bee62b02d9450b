# versor::scene — scene files (TOML), meshes, and the evaluation of animation.
find_package(tomlplusplus REQUIRED)
find_package(simdjson REQUIRED)
# Mesh files: Debian builds both readers as shared libraries from their single
# headers, so versor links them and never defines TINYOBJLOADER_IMPLEMENTATION
# or TINYGLTF_IMPLEMENTATION. The double-precision tinyobjloader: its
# imported target also defines TINYOBJLOADER_USE_DOUBLE, which the header's
# callback types must agree on with the library.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)

versor_add_library(scene
  SOURCES
    src/animation.cpp
    src/builtin_meshes.cpp
    src/diagnostics.cpp
    src/easing.cpp
    src/file_access.cpp
    src/frames.cpp
    src/gltf_reader.cpp
    src/key_file.cpp
    src/loader.cpp
    src/mesh_file.cpp
    src/mesh_text.cpp
    src/obj_reader.cpp
    src/ply_reader.cpp
    src/rotation_forms.cpp
    src/stl_reader.cpp
    src/toml_nesting.cpp
    src/toml_reader.cpp
  PUBLIC versor::quat glm::glm
  PRIVATE tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF simdjson::simdjson)
