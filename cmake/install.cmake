# Installs the libraries ocmb::core and ocmb::io, the public headers, the executable
# and the CMake config another project finds with find_package(ocmb) (tests/install).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS ocmb_core ocmb_io EXPORT ocmbTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ocmb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/ocmb/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ocmb)
if(OCMB_BUILD_CLI)
  install(TARGETS ocmb RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT ocmbTargets NAMESPACE ocmb:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ocmbConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ocmbConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ocmbConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ocmb)
