# VirtualRobotControl: a simulated robot controller over the cell's robot model.
add_library(pdk_robot_virtual_core STATIC trajectory_check.cpp virtual_robot_control.cpp)
target_link_libraries(pdk_robot_virtual_core PUBLIC pdk_engine)
set_target_properties(pdk_robot_virtual_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_robot_virtual_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_robot_virtual SOURCES plugin.cpp LIBRARIES pdk_robot_virtual_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_robot_virtual test/virtual_robot_test.cpp)
  target_link_libraries(test_robot_virtual PRIVATE pdk_robot_virtual_core GTest::gtest_main)
  target_compile_definitions(test_robot_virtual PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_ROBOT_VIRTUAL_PLUGIN="$<TARGET_FILE:pdk_robot_virtual>")
  add_dependencies(test_robot_virtual pdk_robot_virtual)
  gtest_discover_tests(test_robot_virtual DISCOVERY_TIMEOUT 60)
endif()
