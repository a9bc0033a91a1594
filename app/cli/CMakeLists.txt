# The headless `pdk` command-line tool. One file per sub-command.
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
add_executable(pdk
  main.cpp
  cli_common.cpp
  cmd_plugins.cpp
)
target_include_directories(pdk PRIVATE ${CLI11_INCLUDE_DIR})
target_link_libraries(pdk PRIVATE pdk_engine)
install(TARGETS pdk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
