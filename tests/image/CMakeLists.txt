add_executable(image_tests png_structure_test.cpp png_codec_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/heap_peak.cpp)
# versor::oiio: OpenImageIO's reader and writer, which versor's PNG codec is compared with.
target_link_libraries(image_tests PRIVATE versor::image versor::sequence versor::oiio versor_test_main versor::compile_options)
target_compile_definitions(image_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
doctest_discover_tests(image_tests TEST_PREFIX "image/")
