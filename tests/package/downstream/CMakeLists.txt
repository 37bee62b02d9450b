# A project that uses an installed versor: find_package(versor), its
# libraries, and versor::oiio to fill the image table with OpenImageIO. tests/package/find_package_test.sh builds it against a staged install.
cmake_minimum_required(VERSION 3.25)
project(versor_downstream LANGUAGES CXX)
find_package(versor 0.1 REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE versor::quat versor::io versor::render versor::regression versor::oiio)
