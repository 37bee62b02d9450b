# versor::io — the file formats versor reads and writes scenes in, one folder
# each: toml/ (scene files and check policies), gltf/ (import and export),
# keys/ (attitude logs) and one for each other mesh format, behind one table
# of mesh formats (src/mesh_formats.cpp). Every reader fills the model of scene/.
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

versor_add_library(io
  SOURCES
    src/mesh_formats.cpp
    src/mesh_text.cpp
    gltf/gltf_document.cpp
    gltf/gltf_export.cpp
    gltf/gltf_reader.cpp
    gltf/gltf_scene.cpp
    keys/key_file.cpp
    keys/row_filter.cpp
    obj/obj_reader.cpp
    off/off_reader.cpp
    ply/ply_reader.cpp
    stl/stl_reader.cpp
    toml/check_policy.cpp
    toml/rotation_forms.cpp
    toml/scene_loader.cpp
    toml/toml_nesting.cpp
    toml/toml_reader.cpp
  PUBLIC versor::scene versor::base
  PRIVATE versor::sequence versor::overlays ${toml} tinyobjloader::tinyobjloader_double TinyGLTF::TinyGLTF simdjson::simdjson)
# Each format's folder includes the shared parts as "src/...", "toml/...".
target_include_directories(versor_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
