find_package(doctest REQUIRED)
include(doctest)

# doctest_discover_tests splits a test name at ';' and cannot quote '[' or
# ']': such a case would silently run as several empty CTest tests.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${test_sources})
  file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"[^\"]*[][;]")
  if(bad_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name has ';', '[' or ']', which CTest cannot run: ${bad_names}")
  endif()
endforeach()

# One executable per component; every TEST_CASE becomes its own CTest test.
add_subdirectory(support)
add_subdirectory(quat)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(regression)
add_subdirectory(pictures)

# versor's own golden tests: every example scene against its goldens in
# tests/golden/<scene>/, through `versor check`, the path users take.
# `make update-goldens` rewrites the goldens that changed.
file(GLOB example_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
# Each on every GL backend the build has: golden/egl/<scene>, golden/osmesa/<scene>.
foreach(backend ${VERSOR_GL_BACKENDS})
  foreach(scene ${example_scenes})
    get_filename_component(name ${scene} NAME_WE)
    add_test(NAME golden/${backend}/${name}
      COMMAND versor check ${scene} --backend ${backend} --golden ${PROJECT_SOURCE_DIR}/tests/golden/${name}
              --report ${CMAKE_CURRENT_BINARY_DIR}/golden-reports/${backend}/${name})
  endforeach()
endforeach()

# `versor export` writes glTF every viewer accepts: each example scene's
# export, binary and JSON, passes the Khronos glTF validator with no error.
add_test(NAME gltf/exports-pass-the-khronos-validator
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate-exports $<TARGET_FILE:versor> ${PROJECT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator)
set_tests_properties(gltf/exports-pass-the-khronos-validator PROPERTIES TIMEOUT 300)
