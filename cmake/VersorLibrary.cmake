# versor_add_library(NAME SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
# A component library: target versor_NAME with alias versor::NAME, public
# headers in NAME's include/ folder, and versor's compile options (private:
# they never reach a project that links versor).
function(versor_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  add_library(versor_${name} STATIC ${arg_SOURCES})
  add_library(versor::${name} ALIAS versor_${name})
  target_include_directories(versor_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(versor_${name} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:versor::compile_options>)
  target_compile_features(versor_${name} PUBLIC cxx_std_20)
  # Position-independent, so a project may link the installed libraries into
  # a shared library of its own; exported as versor::NAME.
  set_target_properties(versor_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
endfunction()
