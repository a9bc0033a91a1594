# PlcRobotControl: a robot arm driven through its cell PLC over Modbus TCP (libmodbus).
add_library(pdk_robot_plc_core STATIC plc_register_map.cpp waypoints.cpp plc_robot_control.cpp)
target_link_libraries(pdk_robot_plc_core PUBLIC pdk_engine pdk_modbus_common)
set_target_properties(pdk_robot_plc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_robot_plc_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_robot_plc SOURCES plugin.cpp LIBRARIES pdk_robot_plc_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  # Integration tests against tests/devices/plc_emulator.py (pymodbus) on loopback: faults, e-stop,
  # lost link, outputs; and the RobotControl conformance suite.
  add_executable(test_robot_plc test/plc_robot_test.cpp)
  target_link_libraries(test_robot_plc PRIVATE pdk_robot_plc_core GTest::gtest_main)
  target_include_directories(test_robot_plc PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_robot_plc PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
    PDK_PLC_EMULATOR="${PROJECT_SOURCE_DIR}/tests/devices/plc_emulator.py"
    PDK_PYTHON3="/usr/bin/python3")
  add_dependencies(test_robot_plc pdk_robot_plc)
  gtest_discover_tests(test_robot_plc DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endif()
