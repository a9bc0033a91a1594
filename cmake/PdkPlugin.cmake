# pdk_add_plugin(<name> SOURCES <files...> [LIBRARIES <targets...>] [OUTPUT_DIR <dir>] [NO_INSTALL])
#
# Builds a PickingDK plugin: a shared library linked against the engine SDK, written to the
# plugin folder the engine searches, and installed beside the engine. Used inside this tree and,
# through PickingDKConfig.cmake, by plugins built out of tree.
function(pdk_add_plugin name)
  cmake_parse_arguments(ARG "NO_INSTALL" "OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "pdk_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET pdk_engine)
    target_link_libraries(${name} PRIVATE pdk_engine)
  else()
    target_link_libraries(${name} PRIVATE PickingDK::engine)
  endif()
  if(ARG_LIBRARIES)
    target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES})
  endif()
  if(NOT ARG_OUTPUT_DIR)
    if(DEFINED PDK_BUILD_PLUGIN_DIR)
      set(ARG_OUTPUT_DIR ${PDK_BUILD_PLUGIN_DIR})
    else()
      set(ARG_OUTPUT_DIR ${CMAKE_BINARY_DIR}/plugins)
    endif()
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIR})
  if(NOT ARG_NO_INSTALL AND DEFINED PDK_PLUGIN_INSTALL_DIR)
    # Installed in <libdir>/pickingdk/plugins, a plugin finds the SDK libraries two folders up.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION ${PDK_PLUGIN_INSTALL_DIR})
  endif()
endfunction()
