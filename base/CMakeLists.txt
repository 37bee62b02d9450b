# versor::base — what every library stands on: the bounds of hostile input
# (limits.hpp), messages with file:line:col (diagnostics.hpp), confined and
# bounded reading (file_access.hpp), atomic writing (safe_files.hpp), content
# hashes, the two exceptions of failure, number text, and escaping for
# HTML, XML and JSON (text_escaping.hpp). No GL, no image
# library, no scene.
# xxHash for content hashes (content_hash.hpp says why this hash).
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
versor_add_library(base
  SOURCES
    src/content_hash.cpp
    src/diagnostics.cpp
    src/file_access.cpp
    src/safe_files.cpp
    src/text_escaping.cpp
  PRIVATE PkgConfig::XXHASH)
