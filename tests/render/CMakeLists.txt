# The render tests, compiled once and linked twice: render_tests runs the
# cases that draw, once on each GL backend (tests/CMakeLists.txt):
# render/egl/..., render/egl-device/..., render/osmesa/...; render_tests_without_gl
# runs the cases in the doctest suite "without-gl" (the framing, the frame
# pipeline, errors found while loading), which draw nothing, once: render/...
add_library(render_test_cases OBJECT render_test.cpp gltf_render_test.cpp framing_test.cpp overlay_test.cpp
  render_job_test.cpp lighting_test.cpp frame_files_test.cpp gl_failure_test.cpp frame_label_render_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/heap_peak.cpp frame_sink_test.cpp rotation_overlays_test.cpp)
target_link_libraries(render_test_cases PUBLIC versor::render versor::io PkgConfig::OIIO doctest::doctest
  PRIVATE versor::compile_options)
target_include_directories(render_test_cases PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
# renderer/src, the one private folder a test sees (docs/architecture.md):
# gl_failure_test injects GL failures through the context's table of entry
# points, and frame_sink_test drives the frame pipeline.
target_include_directories(render_test_cases PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
target_compile_definitions(render_test_cases PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")

add_executable(render_tests $<TARGET_OBJECTS:render_test_cases>)
target_link_libraries(render_tests PRIVATE render_test_cases versor::oiio versor_test_main_drawing versor::compile_options)
add_executable(render_tests_without_gl $<TARGET_OBJECTS:render_test_cases>)
target_link_libraries(render_tests_without_gl PRIVATE render_test_cases versor::oiio versor_test_main_without_gl versor::compile_options)

foreach(backend ${VERSOR_TEST_GL_BACKENDS})
  if(backend STREQUAL "egl-device")
    doctest_discover_tests(render_tests TEST_PREFIX "render/${backend}/" EXTRA_ARGS --versor-backend=${backend}
      PROPERTIES ENVIRONMENT ${VERSOR_TEST_DEVICE_ENVIRONMENT})
  else()
    doctest_discover_tests(render_tests TEST_PREFIX "render/${backend}/" EXTRA_ARGS --versor-backend=${backend})
  endif()
endforeach()
doctest_discover_tests(render_tests_without_gl TEST_PREFIX "render/")
