# libFuzzer targets (VERSOR_FUZZ=ON; docs/fuzzing.md). Each target is one
# source file and reads hostile bytes the way versor reads a pull request's
# files. corpus/<target>/ holds its seeds, regressions/<target>/ the inputs
# that once failed, each run once by CTest; <target>.options its libFuzzer
# options (max_len, dict), read by scripts/fuzz.

# The sanitizers' settings, compiled into every target: stack traces with
# source lines (llvm-symbolizer), and the leak suppressions of `make sanitize`.
find_program(VERSOR_LLVM_SYMBOLIZER NAMES llvm-symbolizer-15 llvm-symbolizer)
set(VERSOR_ASAN_OPTIONS "")
if(VERSOR_LLVM_SYMBOLIZER)
  set(VERSOR_ASAN_OPTIONS "external_symbolizer_path=${VERSOR_LLVM_SYMBOLIZER}")
endif()
set(suppressions ${PROJECT_SOURCE_DIR}/scripts/lsan-suppressions.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${suppressions})
file(READ ${suppressions} VERSOR_LSAN_SUPPRESSIONS)
configure_file(sanitizer_options.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_options.cpp @ONLY)
add_library(versor_fuzz_sanitizer_options OBJECT ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_options.cpp)
target_link_libraries(versor_fuzz_sanitizer_options PRIVATE versor::compile_options)

# versor_add_fuzzer(NAME SOURCE LIBRARIES...): the target fuzz_NAME, and a
# CTest test fuzz/NAME/FILE for every file in regressions/NAME/.
function(versor_add_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} versor_fuzz_sanitizer_options versor::compile_options)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  foreach(input ${inputs})
    get_filename_component(file ${input} NAME)
    add_test(NAME fuzz/${name}/${file} COMMAND fuzz_${name} -rss_limit_mb=2048 -timeout=10 ${input})
    set_tests_properties(fuzz/${name}/${file} PROPERTIES TIMEOUT 120)
  endforeach()
endfunction()

versor_add_fuzzer(scene_loader scene_loader.cpp versor::io versor::render)
versor_add_fuzzer(golden_image golden_image.cpp versor::regression versor::image versor::oiio)
versor_add_fuzzer(png_reader png_reader.cpp versor::image versor::oiio)
versor_add_fuzzer(key_file key_file.cpp versor::io)
versor_add_fuzzer(mesh_obj mesh_obj.cpp versor::io)
versor_add_fuzzer(mesh_stl mesh_stl.cpp versor::io)
versor_add_fuzzer(mesh_ply mesh_ply.cpp versor::io)
versor_add_fuzzer(mesh_off mesh_off.cpp versor::io)
versor_add_fuzzer(mesh_gltf mesh_gltf.cpp versor::io)
versor_add_fuzzer(mesh_glb mesh_glb.cpp versor::io)
versor_add_fuzzer(gltf_scene gltf_scene.cpp versor::io)
# loadGltfScene is the loader's own, declared in its sources.
target_include_directories(fuzz_gltf_scene PRIVATE ${PROJECT_SOURCE_DIR}/io)
# parseKeyText is the loader's own, declared beside it.
target_include_directories(fuzz_key_file PRIVATE ${PROJECT_SOURCE_DIR}/io)
versor_add_fuzzer(manifest manifest.cpp versor::sequence)
versor_add_fuzzer(golden_manifest golden_manifest.cpp versor::regression)
versor_add_fuzzer(frame_list frame_list.cpp versor::sequence)
versor_add_fuzzer(report_record report_record.cpp versor::regression)
