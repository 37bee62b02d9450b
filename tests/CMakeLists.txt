find_package(doctest REQUIRED)
include(doctest)

# doctest_discover_tests splits a test name at ';' and cannot quote '[' or
# ']': such a case would silently run as several empty CTest tests.
file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${test_sources})
  file(STRINGS ${source} bad_names REGEX "TEST_CASE\\(\"[^\"]*[][;]")
  if(bad_names)
    message(FATAL_ERROR "${source}: a TEST_CASE name has ';', '[' or ']', which CTest cannot run: ${bad_names}")
  endif()
endforeach()

# The GL backends the render and golden tests run on: each the build has,
# and with EGL its device platform too, on Mesa's software device where
# there is no GPU (VERSOR_EGL_SOFTWARE_DEVICE=1, renderer/.../gl_context.hpp),
# so the device path's own code is drawn with on every run.
set(VERSOR_TEST_GL_BACKENDS ${VERSOR_GL_BACKENDS})
if("egl" IN_LIST VERSOR_GL_BACKENDS)
  list(APPEND VERSOR_TEST_GL_BACKENDS egl-device)
endif()
set(VERSOR_TEST_DEVICE_ENVIRONMENT VERSOR_EGL_SOFTWARE_DEVICE=1)

# One executable per component; every TEST_CASE becomes its own CTest test.
# One executable per library, in the order of docs/architecture.md; only the
# ones that draw run once per GL backend.
add_subdirectory(support)
add_subdirectory(quat)
add_subdirectory(base)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(image)
add_subdirectory(sequence)
add_subdirectory(render)
add_subdirectory(regression)
add_subdirectory(pictures)
add_subdirectory(cli)
if(VERSOR_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# The layering of the libraries against the table in docs/architecture.md,
# and the check's own proof that it catches each kind of fault.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layering/includes-point-down
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py ${PROJECT_SOURCE_DIR})
add_test(NAME layering/the-check-catches-each-fault
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.py --self-test)
# Frame conventions (frame, body) and following cameras, recomputed with numpy
# from `versor sample`'s world matrices and camera poses (docs/conventions.md).
add_test(NAME frames/world-matrices-and-camera-poses-match-numpy
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/frames/frames_test.py $<TARGET_FILE:versor>
          ${CMAKE_CURRENT_BINARY_DIR}/frames)
# Every public header compiles on its own (tests/layering/CMakeLists.txt).
add_subdirectory(layering)
# The anti-aliasing rule and SSIM against pixelmatch's and scikit-image's.
add_subdirectory(compare)

# versor's own golden tests: every example scene against its goldens in
# tests/golden/<scene>/, through `versor check`, the path users take.
# `make update-goldens` rewrites the goldens that changed.
file(GLOB example_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
# Each on every GL backend: golden/egl/<scene>, golden/egl-device/<scene>, golden/osmesa/<scene>.
foreach(backend ${VERSOR_TEST_GL_BACKENDS})
  foreach(scene ${example_scenes})
    get_filename_component(name ${scene} NAME_WE)
    add_test(NAME golden/${backend}/${name}
      COMMAND versor check ${scene} --backend ${backend} --golden ${PROJECT_SOURCE_DIR}/tests/golden/${name}
              --report ${CMAKE_CURRENT_BINARY_DIR}/golden-reports/${backend}/${name})
    if(backend STREQUAL "egl-device")
      set_tests_properties(golden/${backend}/${name} PROPERTIES ENVIRONMENT ${VERSOR_TEST_DEVICE_ENVIRONMENT})
    endif()
  endforeach()
endforeach()

# `versor export` writes glTF every viewer accepts: each example scene's
# export, binary and JSON, passes the Khronos glTF validator with no error.
add_test(NAME gltf/exports-pass-the-khronos-validator
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gltf/validate-exports $<TARGET_FILE:versor> ${PROJECT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/gltf-validator)
set_tests_properties(gltf/exports-pass-the-khronos-validator PROPERTIES TIMEOUT 300)

# Slurm, for real: a one-node cluster in a scratch folder runs an array job of
# four shards, then versor verify and a comparison with a one-process render
# (tests/slurm/slurm_array_test.sh). It needs root and installs Slurm when it
# is missing; when it cannot, it fails and says why rather than skip.
add_test(NAME slurm/array-job-of-four-shards
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array_test.sh $<TARGET_FILE:versor>
          ${PROJECT_SOURCE_DIR}/scenes/two-turns.toml ${PROJECT_SOURCE_DIR}/deploy/slurm/versor-render.sbatch
          ${CMAKE_CURRENT_BINARY_DIR}/slurm-scratch)
set_tests_properties(slurm/array-job-of-four-shards PROPERTIES LABELS slurm TIMEOUT 300)

# Kubernetes, without a cluster: the Indexed Job's command read from
# deploy/kubernetes/versor-render-job.yaml and run for every index, then verified.
add_test(NAME kubernetes/indexed-job-command-per-index
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes/indexed_job_test.py $<TARGET_FILE:versor>
          ${PROJECT_SOURCE_DIR}/deploy/kubernetes/versor-render-job.yaml ${PROJECT_SOURCE_DIR}/scenes/two-turns.toml
          ${CMAKE_CURRENT_BINARY_DIR}/kubernetes-scratch)
set_tests_properties(kubernetes/indexed-job-command-per-index PROPERTIES LABELS kubernetes TIMEOUT 120)
# The container image: the Containerfile's COPY lines assembled into a folder
# from this build, what they load checked against the packages its runtime
# stage installs, and frames rendered from that folder alone.
add_test(NAME kubernetes/image-files-render-alone
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/kubernetes/image_files_test.py
          ${PROJECT_SOURCE_DIR}/deploy/kubernetes/Containerfile ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/image-scratch)
set_tests_properties(kubernetes/image-files-render-alone PROPERTIES LABELS kubernetes TIMEOUT 120)

# The GitHub Action (action.yml), without GitHub: its steps read from the
# YAML and run as a runner runs a composite action, in a repository of scenes.
add_test(NAME action/composite-steps-against-a-repository-of-scenes
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/action/action_test.py ${PROJECT_SOURCE_DIR}/action.yml
          $<TARGET_FILE:versor> ${CMAKE_CURRENT_BINARY_DIR}/action-scratch)
set_tests_properties(action/composite-steps-against-a-repository-of-scenes PROPERTIES LABELS action TIMEOUT 120)

# The module's tests run it with the python3 it was built for; "" without it.
set(versor_python_for_tests "")
if(VERSOR_BUILD_PYTHON)
  set(versor_python_for_tests "${Python3_EXECUTABLE}")
endif()
# The installed package: cmake --install into a scratch prefix, then a project
# of its own finds versor there with find_package(versor) and links every library.
# Libraries built with the sanitizers need them in the program that links them.
set(downstream_flags "")
if(VERSOR_SANITIZE)
  set(downstream_flags "-fsanitize=address,undefined")
endif()
add_test(NAME package/find-package-from-a-staged-install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/find_package_test.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/package/downstream ${CMAKE_CURRENT_BINARY_DIR}/package-scratch "${downstream_flags}"
          "${versor_python_for_tests}")
set_tests_properties(package/find-package-from-a-staged-install PROPERTIES LABELS package TIMEOUT 300)

# The .deb: CPack builds it, its Depends come from the real shared libraries,
# and the package unpacked into a scratch root runs.
add_test(NAME package/deb-unpacked-into-a-scratch-root-runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/deb_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_VERSION}
          ${CMAKE_CURRENT_BINARY_DIR}/deb-scratch "${VERSOR_GL_BACKENDS}" "${versor_python_for_tests}")
set_tests_properties(package/deb-unpacked-into-a-scratch-root-runs PROPERTIES LABELS package TIMEOUT 300)

# pip install . from a copy of the source tree, offline (Debian's setuptools,
# --no-build-isolation), then the module it installed renders. Its CMake build
# has this build's options and compiler launcher, so with ccache it compiles
# little; label pip, to run or leave out alone (ctest -L pip, -LE pip).
if(VERSOR_BUILD_PYTHON)
  set(pip_cmake_args "-DVERSOR_WERROR=${VERSOR_WERROR} -DVERSOR_WITH_EGL=${VERSOR_WITH_EGL} -DVERSOR_WITH_OSMESA=${VERSOR_WITH_OSMESA}")
  foreach(launcher CMAKE_CXX_COMPILER_LAUNCHER CMAKE_C_COMPILER_LAUNCHER)
    if(${launcher})
      string(APPEND pip_cmake_args " -D${launcher}=${${launcher}}")
    endif()
  endforeach()
  add_test(NAME package/pip-install-from-a-source-tree
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/pip_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip-scratch
            ${Python3_EXECUTABLE} $<TARGET_FILE:versor> "${pip_cmake_args}")
  set_tests_properties(package/pip-install-from-a-source-tree PROPERTIES LABELS "package;pip" TIMEOUT 900)
endif()

# make demo on a fresh machine: it installs scripts/deps/build.txt alone, and
# its build configures with OpenImageIO (images.txt) and the test, fuzzing and
# benchmark packages out of reach; the full build without OpenImageIO does not.
add_test(NAME deps/demo-needs-the-build-list-alone
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deps/demo_deps_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deps-scratch)
set_tests_properties(deps/demo-needs-the-build-list-alone PROPERTIES LABELS deps TIMEOUT 120)
