find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
add_executable(quat_bench quat_bench.cpp)
target_link_libraries(quat_bench PRIVATE versor::quat benchmark::benchmark versor::compile_options)

# The render benchmark runs the versor binary as a whole process.
find_package(CLI11 REQUIRED)
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE versor::render versor::oiio CLI11::CLI11 PkgConfig::OIIO Threads::Threads versor::compile_options)

# Loading attitude logs through the scene loader.
add_executable(key_file_bench key_file_bench.cpp)
target_link_libraries(key_file_bench PRIVATE versor::io versor::compile_options)

# glTF assets as scenes: import and sampling.
add_executable(gltf_bench gltf_bench.cpp)
target_link_libraries(gltf_bench PRIVATE versor::io versor::compile_options)

# Start-up: each command as a whole process, and dlopen of the heavy libraries alone.
add_executable(startup_bench startup_bench.cpp)
target_link_libraries(startup_bench PRIVATE CLI11::CLI11 Threads::Threads ${CMAKE_DL_LIBS} versor::compile_options)
file(RELATIVE_PATH plugin_from_bindir /${CMAKE_INSTALL_BINDIR} /${VERSOR_IMAGE_PLUGIN_DIR}/versor-imaging.so)
target_compile_definitions(startup_bench PRIVATE VERSOR_IMAGE_PLUGIN_FROM_BINDIR="${plugin_from_bindir}")

# PNG encoders and decoders side by side (docs/performance.md, "PNG encoding").
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_executable(png_bench png_bench.cpp)
target_link_libraries(png_bench PRIVATE versor::image versor::oiio CLI11::CLI11 PkgConfig::SPNG PkgConfig::LIBPNG versor::compile_options)
