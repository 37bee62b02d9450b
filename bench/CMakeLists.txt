find_package(benchmark REQUIRED)
add_executable(quat_bench quat_bench.cpp)
target_link_libraries(quat_bench PRIVATE versor::quat benchmark::benchmark versor::compile_options)
