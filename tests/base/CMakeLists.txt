add_executable(base_tests base_test.cpp number_parsing_test.cpp result_test.cpp safe_files_test.cpp)
target_link_libraries(base_tests PRIVATE versor::base versor_test_main versor::compile_options)
target_compile_definitions(base_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
doctest_discover_tests(base_tests TEST_PREFIX "base/")
