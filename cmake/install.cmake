# cmake --install: the libraries and their headers, the torshear executable
# (apps/CMakeLists.txt), the plotting scripts (found at run time beside the
# executable, or through TORSHEAR_SCRIPTS: apps/script_directory.h) and the
# package configuration for find_package(torshear).
include(CMakePackageConfigHelpers)
get_property(_libraries GLOBAL PROPERTY TORSHEAR_LIBRARIES)
install(TARGETS ${_libraries} EXPORT torshearTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(_dir common dem fem coupling)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir}
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/torshear
    FILES_MATCHING PATTERN "*.h")
endforeach()
# the example cases (without the packed specimen states) and the lab data
# they read (../data from the examples): 'torshear prm-template COMMAND'
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/torshear/examples
  PATTERN "state" EXCLUDE)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/torshear/data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/
  DESTINATION ${TORSHEAR_INSTALL_SCRIPTDIR}
  FILES_MATCHING PATTERN "plot_*.py" PATTERN "paraview_screenshot.py")
set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/torshear)
install(EXPORT torshearTargets NAMESPACE torshear:: DESTINATION ${_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/torshearConfig.cmake.in
  ${PROJECT_BINARY_DIR}/torshearConfig.cmake
  INSTALL_DESTINATION ${_cmake_dir}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR TORSHEAR_INSTALL_SCRIPTDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/torshearConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/torshearConfig.cmake
  ${PROJECT_BINARY_DIR}/torshearConfigVersion.cmake DESTINATION ${_cmake_dir})
