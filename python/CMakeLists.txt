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
target_link_libraries(versor_python PRIVATE versor::regression versor::pictures versor::render versor::io versor::sequence versor::image versor::scene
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
