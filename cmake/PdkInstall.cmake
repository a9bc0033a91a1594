# Install rules of the SDK: the engine library with an exported CMake package, its public
# headers and the `pdk` tool, so out-of-tree plugins can
#   find_package(PickingDK 0.1 REQUIRED)
#   pdk_add_plugin(my_plugin SOURCES my_plugin.cpp)
#
# Components: "sdk" (engine library, headers, CMake package), "cli" (set in app/cli).
# Plugins are installed by pdk_add_plugin() without a component.
include(CMakePackageConfigHelpers)

set(PDK_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/pickingdk)
set(PDK_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/PickingDK)

# The engine's private dependencies (libzip, OpenSSL, libdl) stay out of the exported link
# interface: a shared library's PRIVATE links are not exported, so consumers do not need them.
install(TARGETS pdk_engine EXPORT PickingDKTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT sdk)

# Public headers keep their layout: #include "engine/core/pose.hpp" works installed too.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/
  DESTINATION ${PDK_INSTALL_INCLUDEDIR}/engine COMPONENT sdk
  FILES_MATCHING PATTERN "*.hpp"
  PATTERN "test" EXCLUDE)
install(FILES ${CMAKE_BINARY_DIR}/generated/engine/version.hpp
  DESTINATION ${PDK_INSTALL_INCLUDEDIR}/engine COMPONENT sdk)
install(FILES ${CMAKE_BINARY_DIR}/generated/engine/plugin/plugin_dirs_config.hpp
  DESTINATION ${PDK_INSTALL_INCLUDEDIR}/engine/plugin COMPONENT sdk)

install(EXPORT PickingDKTargets
  NAMESPACE PickingDK::
  FILE PickingDKTargets.cmake
  DESTINATION ${PDK_INSTALL_CMAKEDIR} COMPONENT sdk)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/PickingDKConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/cmake/PickingDKConfig.cmake
  INSTALL_DESTINATION ${PDK_INSTALL_CMAKEDIR}
  PATH_VARS PDK_INSTALL_INCLUDEDIR PDK_PLUGIN_INSTALL_DIR)
# The plugin ABI changes with minor versions before 1.0, so only the same minor version fits.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/cmake/PickingDKConfigVersion.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_BINARY_DIR}/generated/cmake/PickingDKConfig.cmake
  ${CMAKE_BINARY_DIR}/generated/cmake/PickingDKConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/PdkPlugin.cmake
  DESTINATION ${PDK_INSTALL_CMAKEDIR} COMPONENT sdk)
