# versor::quat — the quaternion core. No GL, no file I/O, no global state: a
# header-only library other projects use on its own.
add_library(versor_quat INTERFACE)
add_library(versor::quat ALIAS versor_quat)
set_target_properties(versor_quat PROPERTIES EXPORT_NAME quat)
target_include_directories(versor_quat INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(versor_quat INTERFACE glm::glm)
target_compile_features(versor_quat INTERFACE cxx_std_20)
