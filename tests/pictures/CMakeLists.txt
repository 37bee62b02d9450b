add_executable(pictures_tests rotation_series_test.cpp svg_writer_test.cpp)
target_link_libraries(pictures_tests PRIVATE versor::pictures versor::scene versor_test_main versor::compile_options)
target_include_directories(pictures_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/scene)
doctest_discover_tests(pictures_tests TEST_PREFIX "pictures/")
