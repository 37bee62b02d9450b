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

set(toml tomlplusplus::tomlplusplus)
if(VERSOR_FUZZ)
  # Debian's toml++ is a compiled shared library, which the fuzzer cannot see
  # into. The fuzzing build compiles the same release from its headers into a
  # library of its own, instrumented, so the parser's branches guide the
  # fuzzer and ASan watches its memory.
  get_target_property(toml_include tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/toml_implementation.cpp
       CONTENT "#define TOML_IMPLEMENTATION\n#include <toml++/toml.h>\n")
  add_library(versor_toml STATIC ${CMAKE_CURRENT_BINARY_DIR}/toml_implementation.cpp)
  target_include_directories(versor_toml SYSTEM PUBLIC ${toml_include})
  target_compile_definitions(versor_toml PUBLIC TOML_HEADER_ONLY=0)
  target_link_libraries(versor_toml PRIVATE versor::compile_options)
  set(toml versor_toml)
endif()

versor_add_library(scene
  SOURCES
    src/animation.cpp
    src/builtin_meshes.cpp
    src/check_policy.cpp
    src/diagnostics.cpp
    src/easing.cpp
    src/file_access.cpp
    src/frames.cpp
    src/gltf_document.cpp
    src/gltf_export.cpp
    src/gltf_reader.cpp
    src/gltf_scene.cpp
    src/key_file.cpp
    src/loader.cpp
    src/mesh_file.cpp
    src/mesh_text.cpp
    src/obj_reader.cpp
    src/overlay_geometry.cpp
    src/overlays.cpp
    src/ply_reader.cpp
    src/rotation_forms.cpp
    src/stl_reader.cpp
    src/toml_nesting.cpp
    src/toml_reader.cpp
  PUBLIC versor::quat glm::glm
  PRIVATE ${toml} tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF simdjson::simdjson)
