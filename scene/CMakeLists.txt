# versor::scene — the model: objects, meshes, materials, lights, camera, the
# timeline, and the evaluation of animation (a pose at any time). It reads
# no file: io/ fills it.
versor_add_library(scene
  SOURCES
    src/animation.cpp
    src/builtin_meshes.cpp
    src/easing.cpp
    src/frame_label.cpp
    src/frames.cpp
  PUBLIC versor::quat versor::base glm::glm)
