# versor's Python module: the package python/versor/ with its compiled part,
# versor._versor, built into ${PROJECT_BINARY_DIR}/python/versor/, so
# PYTHONPATH=<build>/python makes `import versor` work from a build tree.
# pybind11's and Python's headers come through imported targets, so they are
# SYSTEM includes and their warnings do not fail a -Werror build.
# toml++ for the table a scene built in code becomes (io/scene_table.hpp).
find_package(tomlplusplus REQUIRED)
pybind11_add_module(versor_python MODULE NO_EXTRAS src/module.cpp)
# OpenImageIO linked in (versor::oiio), not opened as the command's plugin:
# the plugin is found beside the program, and the program here is python3.
target_link_libraries(versor_python PRIVATE versor::suite versor::regression versor::pictures versor::render versor::io versor::sequence versor::image versor::scene
  versor::base versor::oiio tomlplusplus::tomlplusplus versor::compile_options)
target_compile_definitions(versor_python PRIVATE VERSOR_VERSION="${PROJECT_VERSION}")
set(versor_python_dir ${PROJECT_BINARY_DIR}/python/versor)
set_target_properties(versor_python PROPERTIES OUTPUT_NAME _versor LIBRARY_OUTPUT_DIRECTORY ${versor_python_dir}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The package's pure-Python files and stubs, copied beside the module.
foreach(file __init__.py __init__.pyi py.typed checking.py pytest.py)
  configure_file(versor/${file} ${versor_python_dir}/${file} COPYONLY)
endforeach()
set(VERSOR_PYTHON_PATH ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)

# Installed where Debian's python3 looks (/usr/lib/python3/dist-packages in
# the .deb, whose prefix is /usr); from another prefix, PYTHONPATH names
# <prefix>/lib/python3/dist-packages (docs/packaging.md). The extension is
# for this build's Python alone (its file name says cpython-3XY).
if(VERSOR_INSTALL)
  set(VERSOR_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING
      "Where cmake --install puts the Python package versor, relative to the prefix")
  install(TARGETS versor_python LIBRARY DESTINATION ${VERSOR_INSTALL_PYTHONDIR}/versor)
  # Every module and stub of the package, the pytest plugin among them.
  install(DIRECTORY versor/ DESTINATION ${VERSOR_INSTALL_PYTHONDIR}/versor
    FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
  # The distribution's metadata, as a Debian python3 package ships it, so
  # importlib.metadata knows versor and pytest finds the plugin's pytest11
  # entry point (pyproject.toml declares the same for pip).
  set(dist_info ${CMAKE_CURRENT_BINARY_DIR}/versor-${PROJECT_VERSION}.dist-info)
  file(WRITE ${dist_info}/METADATA "Metadata-Version: 2.1\nName: versor\nVersion: ${PROJECT_VERSION}\n"
       "Summary: ${PROJECT_DESCRIPTION}\nRequires-Dist: numpy\n")
  file(WRITE ${dist_info}/top_level.txt "versor\n")
  file(WRITE ${dist_info}/INSTALLER "cmake\n")
  # Configured again when a module is added to the package (the plugin among them).
  file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/versor/*.py)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/versor/pytest.py)
    file(WRITE ${dist_info}/entry_points.txt "[pytest11]\nversor.pytest = versor.pytest\n")
  else()
    file(REMOVE ${dist_info}/entry_points.txt)
  endif()
  install(DIRECTORY ${dist_info} DESTINATION ${VERSOR_INSTALL_PYTHONDIR})
endif()
