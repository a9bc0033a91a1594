# End-to-end tests of recording and datasets through the `pdk` tool.

# `pdk dataset`: renders a small BOP dataset from the demo cell archive and checks it against
# frames rendered directly by the VirtualCapture plugin.
add_executable(test_dataset_cli dataset_cli_test.cpp)
target_link_libraries(test_dataset_cli PRIVATE pdk_io GTest::gtest_main)
target_compile_definitions(test_dataset_cli PRIVATE
  PDK_CLI="$<TARGET_FILE:pdk>"
  PDK_DEMO_ARCHIVE="${PDK_DEMO_ARCHIVE}"
  PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
add_dependencies(test_dataset_cli pdk pdk_demo_archive)
if(TARGET pdk_capture_virtual)
  add_dependencies(test_dataset_cli pdk_capture_virtual)
endif()
include(GoogleTest)
gtest_discover_tests(test_dataset_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# `pdk run --record` and ReplayCapture: a recorded run packed into an archive replays exactly.
add_executable(test_record_replay_cli record_replay_test.cpp)
target_link_libraries(test_record_replay_cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_record_replay_cli PRIVATE
  PDK_CLI="$<TARGET_FILE:pdk>"
  PDK_DEMO_ARCHIVE="${PDK_DEMO_ARCHIVE}"
  PDK_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_record_replay_cli pdk pdk_demo_archive pdk_capture_replay)
foreach(plugin pdk_capture_virtual pdk_localization_virtual pdk_grasping_virtual
               pdk_planning_interpolation pdk_robot_virtual pdk_gripper_virtual)
  if(TARGET ${plugin})
    add_dependencies(test_record_replay_cli ${plugin})
  endif()
endforeach()
gtest_discover_tests(test_record_replay_cli DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
