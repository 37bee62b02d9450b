add_executable(regression_tests check_metrics_test.cpp comparison_modes_test.cpp golden_files_test.cpp golden_manifest_test.cpp
  golden_root_test.cpp regression_test.cpp report_size_test.cpp report_record_test.cpp)
target_link_libraries(regression_tests PRIVATE versor::regression versor::render versor::io versor::oiio PkgConfig::OIIO versor_test_main versor::compile_options)
target_compile_definitions(regression_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs" VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
doctest_discover_tests(regression_tests TEST_PREFIX "regression/")
