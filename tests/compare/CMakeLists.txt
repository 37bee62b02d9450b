# Comparison checked against other programs' (docs/regression-testing.md):
# the anti-aliasing rule against npm's pixelmatch, SSIM against Debian's
# scikit-image, on the same image pairs.
add_executable(versor_comparison_pairs comparison_pairs.cpp)
target_link_libraries(versor_comparison_pairs PRIVATE versor::regression versor::image versor::oiio versor::compile_options)

add_test(NAME compare/antialiasing-flags-what-pixelmatch-flags
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/pixelmatch-agrees $<TARGET_FILE:versor> $<TARGET_FILE:versor_comparison_pairs>
          ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/pixelmatch)
set_tests_properties(compare/antialiasing-flags-what-pixelmatch-flags PROPERTIES TIMEOUT 300)

add_test(NAME compare/ssim-matches-scikit-image
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/ssim_matches_skimage.py $<TARGET_FILE:versor>
          $<TARGET_FILE:versor_comparison_pairs> ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_BINARY_DIR}/ssim)
set_tests_properties(compare/ssim-matches-scikit-image PROPERTIES TIMEOUT 300 ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
