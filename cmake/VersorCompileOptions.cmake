# Compile options shared by every versor target.
#
# Reproducibility: renders and goldens must not depend on the machine that built
# versor, so floating-point contraction (FMA) is off and neither -ffast-math nor
# -march=native is ever used.
option(VERSOR_WERROR "Treat compiler warnings as errors" OFF)
option(VERSOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VERSOR_FUZZ "Build only the libraries and the libFuzzer targets of tests/fuzz, with ASan and UBSan (clang)" OFF)

add_library(versor_compile_options INTERFACE)
add_library(versor::compile_options ALIAS versor_compile_options)
target_compile_features(versor_compile_options INTERFACE cxx_std_20)
target_compile_options(versor_compile_options INTERFACE
  -ffp-contract=off
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-qual -Wformat=2
  -Wimplicit-fallthrough -Wmissing-declarations
  # g++ 12 reports -Wrestrict inside std::string's operator+ at -O2 (GCC bug
  # 105329, a false positive fixed in g++ 13); it would fail -Werror builds.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${VERSOR_WERROR}>:-Werror>)
if(VERSOR_SANITIZE)
  target_compile_options(versor_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(versor_compile_options INTERFACE -fsanitize=address,undefined)
  # Programs are linked at a fixed address in this build. A sanitized PIE
  # carries about two million relative relocations (the sanitizers' records of
  # every global and check site) that the loader applies in every process
  # before main(): 0.13 s of CPU for each of the thousands of versor processes
  # the tests start, about a third of what `versor --version` costs here.
  # Nothing the sanitizers check depends on where the program is loaded.
  target_link_options(versor_compile_options INTERFACE $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:-no-pie>)
endif()
if(VERSOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VERSOR_FUZZ needs clang's libFuzzer: configure a fresh build folder with CC=clang-15 CXX=clang++-15")
  endif()
  # Every library gets libFuzzer's coverage instrumentation but not its main();
  # the targets in tests/fuzz link -fsanitize=fuzzer themselves.
  target_compile_options(versor_compile_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # libFuzzer's convention for code that must behave differently when fuzzed.
  target_compile_definitions(versor_compile_options INTERFACE FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  target_link_options(versor_compile_options INTERFACE -fsanitize=address,undefined)
endif()
