# versor::regression — image comparison, goldens, and check reports.
find_package(simdjson REQUIRED)  # report.json is read with it
versor_add_library(regression
  SOURCES
    src/antialiasing.cpp
    src/golden_check.cpp
    src/golden_manifest.cpp
    src/golden_root.cpp
    src/image_compare.cpp
    src/pixel_partition.cpp
    src/report.cpp
    src/report_record.cpp
    src/ssim.cpp
    src/suite.cpp
  PUBLIC versor::render versor::io versor::sequence versor::image versor::scene versor::base
  PRIVATE simdjson::simdjson)
