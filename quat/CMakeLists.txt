# versor::quat — the quaternion core. No GL, no file I/O, no global state;
# usable on its own by other projects.
versor_add_library(quat
  SOURCES src/euler_sequence.cpp
  PUBLIC glm::glm)
