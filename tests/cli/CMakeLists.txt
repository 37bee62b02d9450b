add_executable(cli_tests cli_test.cpp check_suite_test.cpp output_files_test.cpp render_cli_test.cpp input_confinement_test.cpp data_keys_cli_test.cpp shard_cli_test.cpp resume_stamp_test.cpp verify_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE versor::render PkgConfig::OIIO versor_test_main versor::compile_options)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(cli_tests versor)
target_compile_definitions(cli_tests PRIVATE
  VERSOR_BINARY="$<TARGET_FILE:versor>"
  VERSOR_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
doctest_discover_tests(cli_tests TEST_PREFIX "cli/")
