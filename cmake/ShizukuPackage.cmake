# Installs the CMake package so plugins can do find_package(Shizuku) and link Shizuku::core etc.
include(CMakePackageConfigHelpers)
install(EXPORT ShizukuTargets NAMESPACE Shizuku:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shizuku)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ShizukuConfig.cmake.in
  ${CMAKE_BINARY_DIR}/ShizukuConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shizuku)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ShizukuConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
configure_file(${PROJECT_SOURCE_DIR}/cmake/ShizukuLinkFeature.cmake ${CMAKE_BINARY_DIR}/ShizukuLinkFeature.cmake COPYONLY)
install(FILES ${CMAKE_BINARY_DIR}/ShizukuConfig.cmake ${CMAKE_BINARY_DIR}/ShizukuConfigVersion.cmake
  ${CMAKE_BINARY_DIR}/ShizukuLinkFeature.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Shizuku)
# The same targets for the build tree, so that a plugin also builds against an uninstalled build
# (CMAKE_PREFIX_PATH=<build dir>, as the tutorials' Allrun derives it from a build/bin/sphSolve).
export(EXPORT ShizukuTargets NAMESPACE Shizuku:: FILE ${CMAKE_BINARY_DIR}/ShizukuTargets.cmake)
