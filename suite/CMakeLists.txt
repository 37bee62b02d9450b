# versor::suite — a suite check from scene files to report: what `versor check`
# and the Python module's versor.check both run, so that they cannot differ.
versor_add_library(suite
  SOURCES
    src/suite_check.cpp
  PUBLIC versor::regression versor::pictures versor::io versor::render versor::sequence versor::image versor::scene versor::base)
