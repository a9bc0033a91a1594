# The demo cell with its robot and gripper on the PLC emulator (plc_emulator.py, pymodbus) instead
# of the virtual ones: PlcRobotControl and ModbusGripper run a whole cycle of the runner.
include(GoogleTest)
add_executable(test_demo_cell_on_plc demo_cell_on_plc_test.cpp)
target_link_libraries(test_demo_cell_on_plc PRIVATE pdk_engine pdk_modbus_common GTest::gtest_main)
target_include_directories(test_demo_cell_on_plc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_demo_cell_on_plc PRIVATE
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
  PDK_PLC_EMULATOR="${CMAKE_CURRENT_SOURCE_DIR}/plc_emulator.py"
  PDK_PYTHON3="/usr/bin/python3")
add_dependencies(test_demo_cell_on_plc pdk_capture_virtual pdk_localization_ppf pdk_grasping_gripper
  pdk_planning_ompl pdk_robot_plc pdk_gripper_modbus)
gtest_discover_tests(test_demo_cell_on_plc DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)

# The hybrid cell: the demo cell's perception with SocketRobotControl against `pdk robot-sim` and
# ModbusGripper against the PLC emulator, run until the bin is empty.
add_executable(test_hybrid_cell hybrid_cell_test.cpp)
target_link_libraries(test_hybrid_cell PRIVATE pdk_engine pdk_modbus_common pdk_robot_socket_core
  GTest::gtest_main)
target_include_directories(test_hybrid_cell PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_hybrid_cell PRIVATE
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
  PDK_CLI="$<TARGET_FILE:pdk>"
  PDK_PLC_EMULATOR="${CMAKE_CURRENT_SOURCE_DIR}/plc_emulator.py"
  PDK_PYTHON3="/usr/bin/python3")
add_dependencies(test_hybrid_cell pdk pdk_capture_virtual pdk_localization_ppf pdk_grasping_gripper
  pdk_planning_ompl pdk_robot_socket pdk_robot_virtual pdk_gripper_modbus)
gtest_discover_tests(test_hybrid_cell DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
