# A project that wants the quaternion core alone: find_package(versor
# COMPONENTS quat) must need GLM and nothing else, so the test configures it
# with every other package versor's libraries use made unfindable.
cmake_minimum_required(VERSION 3.25)
project(versor_downstream_quat LANGUAGES CXX)
find_package(versor 0.1 REQUIRED COMPONENTS quat)
if(TARGET versor::scene)
  message(FATAL_ERROR "COMPONENTS quat brought the compiled libraries too")
endif()
add_executable(downstream_quat main.cpp)
target_link_libraries(downstream_quat PRIVATE versor::quat)
