# versor::overlays — the helpers a scene asks for beside its objects (axes,
# rotation arcs, trails, ghosts), built as scene objects when a scene loads.
versor_add_library(overlays
  SOURCES
    src/overlay_geometry.cpp
    src/overlays.cpp
  PUBLIC versor::scene)
target_include_directories(versor_overlays PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
