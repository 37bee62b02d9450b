add_executable(render_tests render_test.cpp gltf_render_test.cpp framing_test.cpp overlay_test.cpp render_job_test.cpp lighting_test.cpp
  frame_files_test.cpp gl_failure_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/heap_peak.cpp
  frame_sink_test.cpp rotation_overlays_test.cpp)
target_link_libraries(render_tests PRIVATE versor::render versor::io PkgConfig::OIIO versor_test_main versor::compile_options)
# renderer/src, the one private folder a test sees (docs/architecture.md):
# gl_failure_test injects GL failures through the context's table of entry
# points, and frame_sink_test drives the frame pipeline.
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
target_compile_definitions(render_tests PRIVATE VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  VERSOR_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden")
# Every render test on each GL backend (tests/CMakeLists.txt): render/egl/...,
# render/egl-device/..., render/osmesa/...
foreach(backend ${VERSOR_TEST_GL_BACKENDS})
  if(backend STREQUAL "egl-device")
    doctest_discover_tests(render_tests TEST_PREFIX "render/${backend}/" EXTRA_ARGS --versor-backend=${backend}
      PROPERTIES ENVIRONMENT ${VERSOR_TEST_DEVICE_ENVIRONMENT})
  else()
    doctest_discover_tests(render_tests TEST_PREFIX "render/${backend}/" EXTRA_ARGS --versor-backend=${backend})
  endif()
endforeach()
