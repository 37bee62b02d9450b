add_executable(scene_tests animation_test.cpp frames_test.cpp mesh_test.cpp names_test.cpp)
target_link_libraries(scene_tests PRIVATE versor::scene versor::io versor::sequence versor_test_main versor::compile_options)
target_compile_definitions(scene_tests PRIVATE VERSOR_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
doctest_discover_tests(scene_tests TEST_PREFIX "scene/")
