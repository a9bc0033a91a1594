# JointInterpolationPlanner: straight joint and TCP-line motions, collision-checked with FCL,
# timed with a synchronised trapezoidal profile. The simple planner until a sampling one lands.
# Collision checking and timing come from the engine (engine/collision, engine/motion).
add_library(pdk_planning_interpolation_core STATIC
  joint_interpolation_planner.cpp)
target_link_libraries(pdk_planning_interpolation_core PUBLIC pdk_engine)
set_target_properties(pdk_planning_interpolation_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_planning_interpolation_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_planning_interpolation SOURCES plugin.cpp LIBRARIES pdk_planning_interpolation_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_planning_interpolation test/joint_interpolation_planner_test.cpp)
  target_link_libraries(test_planning_interpolation PRIVATE pdk_planning_interpolation_core
    GTest::gtest_main)
  target_compile_definitions(test_planning_interpolation PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_PLANNING_INTERPOLATION_PLUGIN="$<TARGET_FILE:pdk_planning_interpolation>")
  add_dependencies(test_planning_interpolation pdk_planning_interpolation)
  gtest_discover_tests(test_planning_interpolation DISCOVERY_TIMEOUT 60)
endif()
