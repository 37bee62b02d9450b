# cmake --install: the versor command with its image plugin, the libraries
# with their headers, and a CMake package so another project can
# find_package(versor) and link versor::quat (header-only) or any of the
# compiled libraries (docs/architecture.md lists them; versor::oiio comes
# with versor::image). The libraries are static and position-independent;
# versorConfig.cmake finds the Debian packages they link.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(VERSOR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/versor)
install(TARGETS versor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Where the command looks for it: ../${CMAKE_INSTALL_LIBDIR}/versor/ from its own folder.
install(TARGETS versor_imaging_plugin LIBRARY DESTINATION ${VERSOR_IMAGE_PLUGIN_DIR})
# Two export sets, so that find_package(versor COMPONENTS quat) needs GLM and
# nothing else: the header-only quaternion core, and the compiled libraries.
install(TARGETS versor_quat EXPORT versorQuatTargets INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS versor_base versor_scene versor_overlays versor_io versor_image versor_oiio versor_sequence
                versor_render versor_regression EXPORT versorTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  OBJECTS DESTINATION ${CMAKE_INSTALL_LIBDIR}/versor/oiio
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(component quat base scene overlays io image sequence renderer regression)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${component}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT versorQuatTargets NAMESPACE versor:: DESTINATION ${VERSOR_CMAKE_DIR})
install(EXPORT versorTargets NAMESPACE versor:: DESTINATION ${VERSOR_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/versorConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/versorConfig.cmake INSTALL_DESTINATION ${VERSOR_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/versorConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/versorConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/versorConfigVersion.cmake
  DESTINATION ${VERSOR_CMAKE_DIR})
# The recipes for running versor elsewhere, for a site to copy from
# share/versor/: the Slurm array job, the Kubernetes Job and its image, and the
# GitHub Action (docs/scale-out.md, docs/packaging.md).
install(PROGRAMS ${PROJECT_SOURCE_DIR}/deploy/slurm/versor-render.sbatch DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/slurm)
install(FILES ${PROJECT_SOURCE_DIR}/deploy/kubernetes/Containerfile ${PROJECT_SOURCE_DIR}/deploy/kubernetes/versor-render-job.yaml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/kubernetes)
install(FILES ${PROJECT_SOURCE_DIR}/action.yml DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/github-action)
