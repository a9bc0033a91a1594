# The virtual services against the conformance suites of engine/test_suite, in the demo cell.
include(GoogleTest)
add_executable(test_conformance virtual_services_conformance_test.cpp)
target_link_libraries(test_conformance PRIVATE pdk_engine pdk_io GTest::gtest_main)
target_compile_definitions(test_conformance PRIVATE
  PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDK_BUILD_PLUGIN_DIR="${PDK_BUILD_PLUGIN_DIR}")
add_dependencies(test_conformance pdk_capture_virtual pdk_capture_replay pdk_localization_virtual
  pdk_grasping_virtual pdk_robot_virtual pdk_gripper_virtual pdk_localization_ppf
  pdk_grasping_gripper)
gtest_discover_tests(test_conformance DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
