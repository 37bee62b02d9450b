add_executable(scene_tests
  animation_test.cpp
  example_scenes_test.cpp
  frames_test.cpp
  gltf_reader_test.cpp
  gltf_export_test.cpp
  gltf_scene_test.cpp
  loader_errors_test.cpp
  key_file_test.cpp
  mesh_budget_test.cpp
  mesh_file_test.cpp
  mesh_test.cpp
  obj_reader_test.cpp
  ply_reader_test.cpp
  stl_reader_test.cpp)
target_link_libraries(scene_tests PRIVATE versor::scene versor_test_main versor::compile_options)
target_include_directories(scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(scene_tests PRIVATE
  VERSOR_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  VERSOR_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  # Files the mesh tests write (each test in a folder of its own), in the build tree.
  VERSOR_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
doctest_discover_tests(scene_tests TEST_PREFIX "scene/")
