# Packaging: singc::solver (what generated solvers link: singc::runtime, and mimalloc),
# singc::runtime, singc::compiler and
# singc_add_solver(), usable from the build tree (SINGC_BUILD_PACKAGE_DIR) and once installed.
include(CMakePackageConfigHelpers)


install(TARGETS singc_runtime singc_solver singc EXPORT singcTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(SINGC_MPI)
  # The MPI plugin, found beside the runtime library; no target of the package.
  install(TARGETS singc_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
install(DIRECTORY runtime/include/singc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT singcTargets NAMESPACE singc:: DESTINATION ${SINGC_INSTALL_PACKAGE_RELDIR})

configure_package_config_file(cmake/singcConfig.cmake.in
  "${SINGC_BUILD_PACKAGE_DIR}/singcConfig.cmake"
  INSTALL_DESTINATION ${SINGC_INSTALL_PACKAGE_RELDIR})
write_basic_package_version_file("${SINGC_BUILD_PACKAGE_DIR}/singcConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
configure_file(cmake/singcSolver.cmake "${SINGC_BUILD_PACKAGE_DIR}/singcSolver.cmake" COPYONLY)
export(EXPORT singcTargets NAMESPACE singc:: FILE "${SINGC_BUILD_PACKAGE_DIR}/singcTargets.cmake")

install(FILES
  "${SINGC_BUILD_PACKAGE_DIR}/singcConfig.cmake"
  "${SINGC_BUILD_PACKAGE_DIR}/singcConfigVersion.cmake"
  cmake/singcSolver.cmake
  DESTINATION ${SINGC_INSTALL_PACKAGE_RELDIR})
