add_executable(render_tests render_test.cpp render_job_test.cpp lighting_test.cpp frame_files_test.cpp png_structure_test.cpp render_stamp_test.cpp manifest_test.cpp)
target_link_libraries(render_tests PRIVATE versor::render versor::scene PkgConfig::OIIO versor_test_main versor::compile_options)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(render_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
doctest_discover_tests(render_tests TEST_PREFIX "render/")
