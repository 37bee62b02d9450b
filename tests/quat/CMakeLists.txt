add_executable(quat_tests
  algebra_test.cpp
  essay_examples_test.cpp
  rotation_test.cpp
  euler_test.cpp
  interpolation_test.cpp
  glm_crosscheck_test.cpp)
target_link_libraries(quat_tests PRIVATE versor::quat versor_test_main versor::compile_options)
doctest_discover_tests(quat_tests TEST_PREFIX "quat/")
