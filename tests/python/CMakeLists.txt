# The Python module's pytest suite (docs/python.md): each test file its own
# CTest test, run by Debian's python3-pytest against the module in the build
# folder, with the versor command beside it to compare with. pytest's
# temporary folders go under this build folder, its cache nowhere.
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python/${name}
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${VERSOR_PYTHON_PATH} VERSOR_CLI=$<TARGET_FILE:versor>
            VERSOR_SOURCE_DIR=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
            ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_CURRENT_BINARY_DIR}/${name}
            --rootdir=${CMAKE_CURRENT_SOURCE_DIR} ${test_file})
  set_tests_properties(python/${name} PROPERTIES LABELS python TIMEOUT 300)
endforeach()
