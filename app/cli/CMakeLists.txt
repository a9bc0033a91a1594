# The headless `pdk` command-line tool. One file per sub-command.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_executable(pdk
  main.cpp
  cli_common.cpp
  cmd_plugins.cpp
  cmd_validate.cpp
  cmd_pack.cpp
  cmd_unpack.cpp
  cmd_run.cpp
  cmd_dataset.cpp
  progress.cpp
)
target_include_directories(pdk PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(pdk PRIVATE pdk_engine pdk_io)
# Installed, pdk finds the engine beside it in <prefix>/lib.
set_target_properties(pdk PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS pdk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)
