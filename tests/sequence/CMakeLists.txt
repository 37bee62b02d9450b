add_executable(sequence_tests frame_pattern_test.cpp frames_test.cpp manifest_test.cpp render_stamp_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/heap_peak.cpp)
target_link_libraries(sequence_tests PRIVATE versor::sequence versor::io versor::oiio versor_test_main versor::compile_options)
target_compile_definitions(sequence_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
doctest_discover_tests(sequence_tests TEST_PREFIX "sequence/")
