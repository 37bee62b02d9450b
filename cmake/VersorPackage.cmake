# CPack: `make deb` builds versor_<version>_amd64.deb, everything cmake
# --install puts in place under /usr. Its Depends come from the shared
# libraries the versor binary really links (dpkg-shlibdeps), not from a list
# kept by hand; a project building against the headers and libraries needs
# the -dev packages of scripts/deps/build.txt as well.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME versor)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VENDOR "versor")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "versor maintainers <versor@localhost>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The GL backends' libraries are opened with dlopen (renderer/src/gl_library.hpp),
# so dpkg-shlibdeps cannot see them: each backend this build has is named here.
set(gl_depends "")
if("egl" IN_LIST VERSOR_GL_BACKENDS)
  list(APPEND gl_depends "libegl1" "libegl-mesa0" "libgl1-mesa-dri")
endif()
if("osmesa" IN_LIST VERSOR_GL_BACKENDS)
  list(APPEND gl_depends "libosmesa6")
endif()
list(JOIN gl_depends ", " CPACK_DEBIAN_PACKAGE_DEPENDS)
# The Python module (usr/lib/python3/dist-packages/versor) is built for one
# Python: recommended, not required, since the command needs no Python.
if(VERSOR_BUILD_PYTHON)
  math(EXPR python_next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${python_next_minor}), python3-numpy")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
# CPack (and `make install`) would otherwise build the whole tree first, the
# .deb test included: run beside the other tests of a tree that is out of
# date, that relinks bin/versor while they execute it (exit 126, "text file
# busy"). Installing and packaging take what was built; build first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE)
include(CPack)
