add_library(versor_test_main STATIC test_main.cpp)
target_link_libraries(versor_test_main PUBLIC doctest::doctest PRIVATE versor::compile_options)
target_include_directories(versor_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
