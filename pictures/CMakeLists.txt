# versor::pictures — pictures made from a scene for people to look at: plots
# of its rotations (SVG, or PNG drawn through versor::imaging) and contact sheets.
# Plots need no GL; contact sheets of a scene draw its frames through
# versor::render.
versor_add_library(pictures
  SOURCES
    src/contact_sheet.cpp
    src/font.cpp
    src/raster_drawing.cpp
    src/rotation_plot.cpp
    src/rotation_series.cpp
    src/sheet_frames.cpp
    src/svg_writer.cpp
  PUBLIC versor::render versor::scene)
