# ModbusGripper: a vacuum or magnet gripper on a Modbus TCP bus coupler or PLC (libmodbus).
add_library(pdk_gripper_modbus_core STATIC tool_map.cpp modbus_gripper.cpp)
target_link_libraries(pdk_gripper_modbus_core PUBLIC pdk_engine pdk_modbus_common)
set_target_properties(pdk_gripper_modbus_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_gripper_modbus_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_gripper_modbus SOURCES plugin.cpp LIBRARIES pdk_gripper_modbus_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  # Integration tests against tests/devices/plc_emulator.py (pymodbus) on loopback: the grip
  # check, loss while carrying, supply fault, lost link, halt; and the GripperControl
  # conformance suite.
  add_executable(test_gripper_modbus test/modbus_gripper_test.cpp)
  target_link_libraries(test_gripper_modbus PRIVATE pdk_gripper_modbus_core GTest::gtest_main)
  target_include_directories(test_gripper_modbus PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_gripper_modbus PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}"
    PDK_PLC_EMULATOR="${PROJECT_SOURCE_DIR}/tests/devices/plc_emulator.py"
    PDK_PYTHON3="/usr/bin/python3")
  add_dependencies(test_gripper_modbus pdk_gripper_modbus)
  gtest_discover_tests(test_gripper_modbus DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endif()
