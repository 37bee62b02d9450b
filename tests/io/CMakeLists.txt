add_executable(io_tests
  example_scenes_test.cpp
  frame_label_test.cpp
  gltf_export_test.cpp
  gltf_reader_test.cpp
  gltf_scene_test.cpp
  key_file_test.cpp
  loader_errors_test.cpp
  mesh_budget_test.cpp
  mesh_file_test.cpp
  obj_reader_test.cpp
  off_reader_test.cpp
  ply_reader_test.cpp
  scene_table_test.cpp
  stl_reader_test.cpp)
# toml++ for the tables scene_table_test builds.
find_package(tomlplusplus REQUIRED)
target_link_libraries(io_tests PRIVATE versor::io tomlplusplus::tomlplusplus versor_test_main versor::compile_options)
target_compile_definitions(io_tests PRIVATE
  VERSOR_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
  VERSOR_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  VERSOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  # Files the mesh tests write (each test in a folder of its own), in the build tree.
  VERSOR_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
doctest_discover_tests(io_tests TEST_PREFIX "io/")
