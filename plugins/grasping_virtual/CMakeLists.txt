# VirtualGrasping: grasps from the grasp points the integrator placed on the part, checked
# against the bin walls and the scene cloud, ordered by a selectable pick strategy.
add_library(pdk_grasping_virtual_core STATIC grasp_point_grasping.cpp)
target_link_libraries(pdk_grasping_virtual_core PUBLIC pdk_engine)
set_target_properties(pdk_grasping_virtual_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

pdk_add_plugin(pdk_grasping_virtual SOURCES plugin.cpp LIBRARIES pdk_grasping_virtual_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_grasping_virtual test/grasp_point_grasping_test.cpp)
  target_link_libraries(test_grasping_virtual PRIVATE pdk_grasping_virtual_core GTest::gtest_main)
  gtest_discover_tests(test_grasping_virtual)
endif()
