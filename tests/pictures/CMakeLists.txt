add_executable(pictures_tests rotation_series_test.cpp svg_writer_test.cpp)
target_link_libraries(pictures_tests PRIVATE versor::pictures versor::io versor::oiio versor_test_main versor::compile_options)
doctest_discover_tests(pictures_tests TEST_PREFIX "pictures/")
