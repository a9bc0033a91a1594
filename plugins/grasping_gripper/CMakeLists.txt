# PassiveGripperGrasping (vacuum, magnet) and ActiveGripperGrasping (parallel jaw): grasps fitted
# to the part's CAD model, checked with FCL against the bin and the scene cloud and with the
# robot model for reachability, in a selectable pick order.
find_package(fcl REQUIRED)
add_library(pdk_grasping_gripper_core STATIC
  gripper_grasping.cpp
  passive_gripper_grasping.cpp
  active_gripper_grasping.cpp
  tool_collision.cpp)
target_link_libraries(pdk_grasping_gripper_core PUBLIC pdk_engine PRIVATE fcl)
set_target_properties(pdk_grasping_gripper_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_grasping_gripper_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_grasping_gripper SOURCES plugin.cpp LIBRARIES pdk_grasping_gripper_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_grasping_gripper test/gripper_grasping_test.cpp)
  target_link_libraries(test_grasping_gripper PRIVATE pdk_grasping_gripper_core GTest::gtest_main)
  target_compile_definitions(test_grasping_gripper PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_grasping_gripper DISCOVERY_TIMEOUT 60)
endif()
