# versor::regression — image comparison, goldens, and check reports.
versor_add_library(regression
  SOURCES
    src/antialiasing.cpp
    src/golden_check.cpp
    src/golden_manifest.cpp
    src/image_compare.cpp
    src/pixel_partition.cpp
    src/report.cpp
    src/ssim.cpp
  PUBLIC versor::render versor::io versor::sequence versor::image versor::scene versor::base)
