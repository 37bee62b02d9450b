# Every public header compiles on its own: one translation unit per header
# that includes it and nothing else, built with only the usage requirements
# of its library (what a project linking versor::<name> gets). A header that
# leans on something its includer happened to include first fails the build,
# and the CTest test below, which builds the same target. Compiled with the
# rest of the build (and cached by ccache when nothing changed), so the check
# costs CI no run time of its own.
set(header_libraries quat base scene image sequence overlays io render regression pictures suite)
set(header_folders quat base scene image sequence overlays io renderer regression pictures suite)
add_custom_target(versor_self_contained_headers ALL)
foreach(library folder IN ZIP_LISTS header_libraries header_folders)
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/include/versor/${library}/*.hpp)
  set(units "")
  foreach(header ${headers})
    get_filename_component(name ${header} NAME_WE)
    set(unit ${CMAKE_CURRENT_BINARY_DIR}/self-contained/${library}/${name}.cpp)
    file(CONFIGURE OUTPUT ${unit} CONTENT "#include \"versor/${library}/${name}.hpp\"\n")
    list(APPEND units ${unit})
  endforeach()
  add_library(versor_headers_${library} OBJECT ${units})
  target_link_libraries(versor_headers_${library} PRIVATE versor::${library} versor::compile_options)
  add_dependencies(versor_self_contained_headers versor_headers_${library})
endforeach()
add_test(NAME layering/public-headers-stand-alone
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target versor_self_contained_headers)
