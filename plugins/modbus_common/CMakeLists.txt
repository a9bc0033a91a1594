# pdk_modbus_common: the Modbus TCP link the device plugins share (libmodbus with connect and
# response time-outs, typed errors naming the device, one reconnect after a lost link), the link
# parameters of their schemas, and fixed-point joint values in register pairs. A static library
# linked into gripper_modbus and robot_plc.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
add_library(pdk_modbus_common STATIC modbus_link.cpp link_settings.cpp fixed_point.cpp)
target_link_libraries(pdk_modbus_common PUBLIC pdk_engine PkgConfig::MODBUS)
target_compile_options(pdk_modbus_common PRIVATE -Wall -Wextra)
set_target_properties(pdk_modbus_common PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_modbus_common test/modbus_common_test.cpp)
  target_link_libraries(test_modbus_common PRIVATE pdk_modbus_common GTest::gtest_main)
  target_include_directories(test_modbus_common PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_modbus_common PRIVATE
    PDK_PLC_EMULATOR="${PROJECT_SOURCE_DIR}/tests/devices/plc_emulator.py"
    PDK_PYTHON3="/usr/bin/python3")
  gtest_discover_tests(test_modbus_common DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endif()
