# versor::sequence — frame sequences on disk: frame lists and shards, file
# name patterns, render stamps, manifests, and what is on disk under a
# frame's name. No GL: `verify` and `--resume` decide from this alone.
find_package(nlohmann_json REQUIRED)  # writing and reading manifests
versor_add_library(sequence
  SOURCES
    src/frame_inspection.cpp
    src/frame_pattern.cpp
    src/frames.cpp
    src/manifest.cpp
    src/render_stamp.cpp
  PUBLIC versor::image versor::scene versor::base
  PRIVATE nlohmann_json::nlohmann_json)
