# VirtualGripper: vacuum, magnet and parallel-jaw grippers acting on the simulated cell's parts.
add_library(pdk_gripper_virtual_core STATIC virtual_gripper.cpp)
target_link_libraries(pdk_gripper_virtual_core PUBLIC pdk_engine)
set_target_properties(pdk_gripper_virtual_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_gripper_virtual_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_gripper_virtual SOURCES plugin.cpp LIBRARIES pdk_gripper_virtual_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_gripper_virtual test/virtual_gripper_test.cpp)
  target_link_libraries(test_gripper_virtual PRIVATE pdk_gripper_virtual_core GTest::gtest_main)
  target_compile_definitions(test_gripper_virtual PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_GRIPPER_VIRTUAL_PLUGIN="$<TARGET_FILE:pdk_gripper_virtual>")
  add_dependencies(test_gripper_virtual pdk_gripper_virtual)
  gtest_discover_tests(test_gripper_virtual DISCOVERY_TIMEOUT 60)
endif()
