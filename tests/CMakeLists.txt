find_package(doctest REQUIRED)
include(doctest)

# One executable per component; every TEST_CASE becomes its own CTest test.
add_subdirectory(support)
add_subdirectory(quat)
add_subdirectory(scene)
add_subdirectory(cli)
add_subdirectory(render)
add_subdirectory(regression)
