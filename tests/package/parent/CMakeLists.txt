# A project that builds versor inside its own tree (add_subdirectory, as
# FetchContent does). versor must leave the parent's choices alone: no
# build type forced, no tests, benchmarks or install rules of its own.
cmake_minimum_required(VERSION 3.25)
project(versor_parent LANGUAGES CXX)
enable_testing()
add_subdirectory(${VERSOR_SOURCE} versor)
if(CMAKE_BUILD_TYPE)
  message(FATAL_ERROR "versor set the parent's build type to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(target versor_test_main quat_tests startup_bench)
  if(TARGET ${target})
    message(FATAL_ERROR "versor added its ${target} to the parent project")
  endif()
endforeach()
if(NOT TARGET versor::quat OR NOT TARGET versor::render)
  message(FATAL_ERROR "versor's libraries are missing from the parent project")
endif()
