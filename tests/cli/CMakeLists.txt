add_executable(cli_tests cli_test.cpp gltf_cli_test.cpp check_suite_test.cpp green_means_checked_test.cpp output_files_test.cpp render_cli_test.cpp
  input_confinement_test.cpp data_keys_cli_test.cpp backend_cli_test.cpp plot_cli_test.cpp sheet_cli_test.cpp
  report_sheet_test.cpp shard_cli_test.cpp resume_stamp_test.cpp verify_cli_test.cpp startup_libraries_test.cpp
  preview_cli_test.cpp usable_cores_test.cpp golden_root_cli_test.cpp report_browser_test.cpp check_metrics_cli_test.cpp without_image_plugin_test.cpp
  accept_merge_test.cpp ${PROJECT_SOURCE_DIR}/cli/usable_cores.cpp)
pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux)  # reading WebP previews back
target_link_libraries(cli_tests PRIVATE versor::regression versor::render versor::io versor::oiio PkgConfig::OIIO PkgConfig::WEBPDEMUX versor_test_main versor::compile_options)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/cli)
add_dependencies(cli_tests versor versor_without_image_plugin)
target_compile_definitions(cli_tests PRIVATE
  VERSOR_BINARY="$<TARGET_FILE:versor>"
  VERSOR_BINARY_WITHOUT_PLUGIN="$<TARGET_FILE:versor_without_image_plugin>"
  VERSOR_IMAGE_PLUGIN="$<TARGET_FILE:versor_imaging_plugin>"
  VERSOR_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
# Which GL backends the versor under test has (renderer/CMakeLists.txt).
set(have_egl 0)
set(have_osmesa 0)
if("egl" IN_LIST VERSOR_GL_BACKENDS)
  set(have_egl 1)
endif()
if("osmesa" IN_LIST VERSOR_GL_BACKENDS)
  set(have_osmesa 1)
endif()
target_compile_definitions(cli_tests PRIVATE VERSOR_TEST_HAVE_EGL=${have_egl} VERSOR_TEST_HAVE_OSMESA=${have_osmesa})
# The backends compared pixel for pixel: EGL's two platforms, and OSMesa
# against EGL when the build has both.
if(have_egl)
  target_sources(cli_tests PRIVATE backends_agree_test.cpp)
endif()
doctest_discover_tests(cli_tests TEST_PREFIX "cli/")
