# OMPLPlanner: OMPL sampling-based planning in joint space, checked with the engine's FCL
# collision world (engine/collision), timed by engine/motion.
find_package(ompl REQUIRED)
add_library(pdk_planning_ompl_core STATIC
  motion_checker.cpp
  joint_space_search.cpp
  ompl_planner.cpp)
target_include_directories(pdk_planning_ompl_core SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pdk_planning_ompl_core PUBLIC pdk_engine PRIVATE ${OMPL_LIBRARIES})
set_target_properties(pdk_planning_ompl_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(pdk_planning_ompl_core PRIVATE -Wall -Wextra)

pdk_add_plugin(pdk_planning_ompl SOURCES plugin.cpp LIBRARIES pdk_planning_ompl_core)

if(PDK_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_planning_ompl test/ompl_planner_test.cpp test/conformance_test.cpp)
  # KDL first: Debian's libompl exports Eigen's JacobiSVD<MatrixXd>::allocate built with another
  # layout, and a binary that links libompl before KDL makes KDL's IK solver bind to it (an
  # Eigen assertion in ChainIkSolverPos_LMA). Plugins are dlopened RTLD_LOCAL and are safe.
  find_package(orocos_kdl REQUIRED)
  target_link_libraries(test_planning_ompl PRIVATE -Wl,--no-as-needed ${orocos_kdl_LIBRARIES}
    -Wl,--as-needed pdk_planning_ompl_core
    GTest::gtest_main)
  target_compile_definitions(test_planning_ompl PRIVATE
    PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PDK_PLANNING_OMPL_PLUGIN="$<TARGET_FILE:pdk_planning_ompl>"
    PDK_PLANNING_INTERPOLATION_PLUGIN="$<TARGET_FILE:pdk_planning_interpolation>")
  add_dependencies(test_planning_ompl pdk_planning_ompl pdk_planning_interpolation)
  gtest_discover_tests(test_planning_ompl DISCOVERY_TIMEOUT 60)
endif()
