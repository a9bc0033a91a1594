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
  script_run.cpp
  cmd_dataset.cpp
  cmd_eval.cpp
  cmd_localize.cpp
  localize/scene_units.cpp
  localize/scene_view.cpp
  cmd_reach.cpp
  cmd_sweep.cpp
  cmd_robot_sim.cpp
  progress.cpp
)
target_include_directories(pdk PRIVATE ${CLI11_INCLUDE_DIR})
# The studies (dataset, eval, sweep, reach) live in engine/studies; the commands parse and print.
target_link_libraries(pdk PRIVATE pdk_engine pdk_io pdk_studies pdk_robot_link)
# Installed, pdk finds the engine beside it in <prefix>/lib.
set_target_properties(pdk PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS pdk RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

if(PDK_BUILD_TESTS AND TARGET pdk_localization_ppf)
  include(GoogleTest)
  add_executable(test_localize_cli localize/test/localize_cli_test.cpp)
  target_link_libraries(test_localize_cli PRIVATE pdk_engine pdk_io GTest::gtest_main)
  target_compile_definitions(test_localize_cli PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PDK_CLI="$<TARGET_FILE:pdk>" PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
  add_dependencies(test_localize_cli pdk pdk_localization_ppf)
  gtest_discover_tests(test_localize_cli PROPERTIES TIMEOUT 600)
  # Synthetic frames of the demo re-expressed in other frames, units and layouts.
  add_executable(test_localize_frames_cli localize/test/localize_frames_cli_test.cpp)
  target_link_libraries(test_localize_frames_cli PRIVATE pdk_io GTest::gtest_main)
  target_compile_definitions(test_localize_frames_cli PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_CLI="$<TARGET_FILE:pdk>" PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
    PDK_DEMO_ARCHIVE="${CMAKE_BINARY_DIR}/resources/cells/demo.pdk")
  # `pdk dataset` renders its frames with the VirtualCapture plugin (built with the tree).
  add_dependencies(test_localize_frames_cli pdk pdk_localization_ppf pdk_demo_archive)
  gtest_discover_tests(test_localize_frames_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()
