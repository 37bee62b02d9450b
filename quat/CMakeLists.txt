# versor::quat — the quaternion core. No GL, no file I/O, no global state;
# usable on its own by other projects.
add_library(versor_quat STATIC
  src/euler_sequence.cpp)
add_library(versor::quat ALIAS versor_quat)
target_include_directories(versor_quat PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(versor_quat PUBLIC glm::glm PRIVATE versor::compile_options)
target_compile_features(versor_quat PUBLIC cxx_std_20)
