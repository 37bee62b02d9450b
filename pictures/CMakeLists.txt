# versor::pictures — pictures made from a scene for people to look at: plots
# of its rotations (SVG, or PNG drawn through the image table of versor::image), contact sheets, and
# animated previews of a render (GIF, WebP, APNG, MP4, WebM).
# Plots need no GL; contact sheets of a scene draw its frames through
# versor::render.
# Animated WebP previews: libwebp's WebPAnimEncoder (libwebpmux and libwebp,
# two small libraries the versor command loads at start).
pkg_check_modules(WEBPMUX REQUIRED IMPORTED_TARGET libwebpmux libwebp)
versor_add_library(pictures
  SOURCES
    src/check_sheet.cpp
    src/contact_sheet.cpp
    src/ffmpeg_program.cpp
    src/preview_format.cpp
    src/preview_sinks.cpp
    src/raster.cpp
    src/rotation_plot.cpp
    src/rotation_series.cpp
    src/sheet_frames.cpp
    src/svg_writer.cpp
  PUBLIC versor::render versor::sequence versor::image versor::scene versor::base
  PRIVATE PkgConfig::WEBPMUX)
