add_executable(base_tests base_test.cpp number_parsing_test.cpp result_test.cpp safe_files_test.cpp text_escaping_test.cpp)
find_package(nlohmann_json REQUIRED)  # a parser that reads jsonEscaped's text back
target_link_libraries(base_tests PRIVATE versor::base versor_test_main versor::compile_options nlohmann_json::nlohmann_json)
target_compile_definitions(base_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
doctest_discover_tests(base_tests TEST_PREFIX "base/")
