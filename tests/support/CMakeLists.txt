add_library(versor_test_main STATIC test_main.cpp)
target_link_libraries(versor_test_main PUBLIC doctest::doctest PRIVATE versor::compile_options)
target_include_directories(versor_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The same main with a filter on doctest's suite "without-gl", for the two
# render test programs (tests/render/CMakeLists.txt).
foreach(variant drawing without_gl)
  add_library(versor_test_main_${variant} STATIC test_main.cpp)
  target_link_libraries(versor_test_main_${variant} PUBLIC doctest::doctest PRIVATE versor::compile_options)
  target_include_directories(versor_test_main_${variant} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_compile_definitions(versor_test_main_drawing PRIVATE VERSOR_TEST_SUITE_FILTER="test-suite-exclude")
target_compile_definitions(versor_test_main_without_gl PRIVATE VERSOR_TEST_SUITE_FILTER="test-suite")
