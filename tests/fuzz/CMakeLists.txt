# libFuzzer targets (VERSOR_FUZZ=ON; docs/fuzzing.md). Each target is one
# source file and reads hostile bytes the way versor reads a pull request's
# files. corpus/<target>/ holds its seeds, regressions/<target>/ the inputs
# that once failed, each run once by CTest; <target>.options its libFuzzer
# options (max_len, dict), read by scripts/fuzz.

# versor_add_fuzzer(NAME SOURCE LIBRARIES...): the target fuzz_NAME, and a
# CTest test fuzz/NAME/FILE for every file in regressions/NAME/.
function(versor_add_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} versor::compile_options)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  foreach(input ${inputs})
    get_filename_component(file ${input} NAME)
    add_test(NAME fuzz/${name}/${file} COMMAND fuzz_${name} -rss_limit_mb=2048 -timeout=10 ${input})
    set_tests_properties(fuzz/${name}/${file} PROPERTIES TIMEOUT 120 ENVIRONMENT "${VERSOR_FUZZ_ENVIRONMENT}")
  endforeach()
endfunction()

# The sanitizers' settings for the regression tests, the same scripts/fuzz uses.
set(VERSOR_FUZZ_ENVIRONMENT
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
  "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/scripts/lsan-suppressions.txt:print_suppressions=0")

versor_add_fuzzer(scene_loader scene_loader.cpp versor::scene versor::render)
versor_add_fuzzer(golden_image golden_image.cpp versor::regression)
